// The scene keys of the channel that PD and SPH share (same names, ranges and meanings;
// each method's defaults are its Parameters' defaults), read once for both, at the edge
// (YAML in, a plain parameter struct out; the physics never sees YAML). Tables of keys:
// src/pd/README.md, src/sph/README.md. Also shared: the checks that need several keys
// and the factory registered with the channel driver.
#pragma once

#include <suspension/channel/simulation.hpp>
#include <suspension/common/error.hpp>
#include <suspension/common/yaml_reader.hpp>
#include <suspension/rigid/disc_shape.hpp>
#include <suspension/rigid/placement.hpp>

#include <memory>
#include <string>

namespace suspension::engine {

// fluid_particles, concentration, radius_over_length, density_ratio, placement,
// lattice_spacing, random_velocity, body_force, initial_flow, skin, disc_gap,
// wall_clearance, ring_offset, reference.{particles, mass, distance, force}; and the seed
// and threads of the driver. P: pd::Parameters or sph::Parameters.
template <class P>
void read_channel_keys(yaml::Reader& scene, const channel::CommonOptions& options, P& p) {
  p.seed = options.seed;
  p.threads = options.threads;
  p.fluid_particles = scene.integer("fluid_particles", p.fluid_particles, 100, 100'000'000);
  p.concentration = scene.number("concentration", p.concentration, yaml::closed(0.0, 0.7));
  p.radius_over_length = scene.number("radius_over_length", p.radius_over_length, {0.0, 0.25, true, false});
  p.density_ratio = scene.number("density_ratio", p.density_ratio, yaml::positive());
  p.placement = rigid::placement_from_name(scene.choice("placement", "auto", {"random", "lattice", "auto", "packed"}));
  p.lattice_ratio = scene.number("lattice_spacing", p.lattice_ratio, {0.8, 1.2, false, false});
  p.random_velocity = scene.number("random_velocity", p.random_velocity, yaml::non_negative());
  p.body_force = scene.number("body_force", p.body_force, yaml::non_negative());
  p.initial_flow = scene.choice("initial_flow", "poiseuille", {"poiseuille", "rest"}) == "poiseuille";
  p.skin = scene.number("skin", p.skin, {0.0, 2.0, true, false});
  p.disc_gap = scene.number("disc_gap", p.disc_gap, yaml::non_negative());
  p.wall_clearance = scene.number("wall_clearance", p.wall_clearance, yaml::non_negative());
  p.ring_offset = scene.number("ring_offset", p.ring_offset, yaml::closed(-1e3, 2.0));
  auto ref = scene.child("reference");
  p.reference_particles = static_cast<double>(ref.integer("particles", 40000, 100, 100'000'000));
  p.mass = ref.number("mass", p.mass, yaml::positive());
  p.distance = ref.number("distance", p.distance, yaml::positive());
  p.force = ref.number("force", p.force, yaml::positive());
  ref.finish();
}

// derive(p) (eq. 8), its error turned into an InputError on fluid_particles.
template <class P, class Derive>
auto derive_from_scene(const yaml::Reader& scene, const P& p, Derive&& derive) {
  try {
    return derive(p);
  } catch (const Error& e) {
    throw InputError(scene.file(), scene.key_of("fluid_particles"), std::to_string(p.fluid_particles),
                     ">= 9 (3 x 3 lattice)", e.what());
  }
}

// R > 2a and R + ring_offset a > 2a when the scene builds discs (rigid::check_disc_geometry).
template <class P, class D>
void check_disc_keys(const yaml::Reader& scene, const P& p, const D& d) {
  if (d.discs > 0) {
    rigid::check_disc_geometry(scene.file(), scene.key_of("radius_over_length"), p.radius_over_length,
                               scene.key_of("ring_offset"), p.ring_offset, d.radius, d.ring_radius, d.distance,
                               d.length);
  }
}

// channel::register_method(name, ...) with a factory that reads the scene with `read`
// and builds a Simulation from the parameters; a construction failure that depends on the
// scene alone (disc placement) becomes an InputError on concentration.
template <class Simulation, class Read>
void register_channel_method(const std::string& name, Read read) {
  channel::register_method(name, [read](yaml::Reader& scene, const channel::CommonOptions& options)
                                     -> std::unique_ptr<channel::Simulation> {
    const auto p = read(scene, options);
    try {
      return std::make_unique<Simulation>(p);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(scene.file(), scene.key_of("concentration"), std::to_string(p.concentration),
                       "a concentration whose discs can be placed (see the message)", e.what());
    }
  });
}

}  // namespace suspension::engine
