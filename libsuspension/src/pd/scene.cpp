// The PD scene keys (read at the edge into pd::Parameters) and the factory registered as
// "pd" with the channel driver. Every key, its default and its units are in README.md.
#include <suspension/common/error.hpp>
#include <suspension/rigid/disc_shape.hpp>
#include <suspension/pd/particle_dynamics.hpp>
#include <suspension/pd/register.hpp>

#include <sstream>

namespace suspension::pd {

Parameters parameters_from_scene(yaml::Reader& scene, const channel::CommonOptions& options) {
  using yaml::Range;
  Parameters p;
  p.seed = options.seed;
  p.threads = options.threads;
  p.fluid_particles = scene.integer("fluid_particles", p.fluid_particles, 100, 100'000'000);
  p.concentration = scene.number("concentration", p.concentration, yaml::closed(0.0, 0.7));
  p.radius_over_length = scene.number("radius_over_length", p.radius_over_length, {0.0, 0.25, true, false});
  p.density_ratio = scene.number("density_ratio", p.density_ratio, yaml::positive());
  p.placement = rigid::placement_from_name(scene.choice("placement", "auto", {"random", "lattice", "auto", "packed"}));
  p.time_step = scene.number("time_step", p.time_step, {0.0, 0.2, true, false});
  p.cutoff_ratio = scene.number("cutoff", p.cutoff_ratio, {1.2, 4.0, false, false});
  p.lattice_ratio = scene.number("lattice_spacing", p.lattice_ratio, {0.8, 1.2, false, false});
  p.random_velocity = scene.number("random_velocity", p.random_velocity, yaml::non_negative());
  p.body_force = scene.number("body_force", p.body_force, yaml::non_negative());
  p.initial_viscosity = scene.number("initial_viscosity", p.initial_viscosity, yaml::non_negative());
  p.initial_flow = scene.choice("initial_flow", "poiseuille", {"poiseuille", "rest"}) == "poiseuille";
  p.skin = scene.number("skin", p.skin, {0.0, 2.0, true, false});
  p.disc_gap = scene.number("disc_gap", p.disc_gap, yaml::non_negative());
  p.wall_clearance = scene.number("wall_clearance", p.wall_clearance, yaml::non_negative());
  p.ring_offset = scene.number("ring_offset", p.ring_offset, yaml::closed(-1e3, 2.0));
  p.fluid_exclusion = scene.number("fluid_exclusion", p.fluid_exclusion, {0.0, 2.0, false, false});
  {
    auto ref = scene.child("reference");
    p.reference_particles = static_cast<double>(ref.integer("particles", 40000, 100, 100'000'000));
    p.mass = ref.number("mass", p.mass, yaml::positive());
    p.distance = ref.number("distance", p.distance, yaml::positive());
    p.force = ref.number("force", p.force, yaml::positive());
    ref.finish();
  }
  {
    auto th = scene.child("thermostat");
    p.thermostat_on = th.boolean("enabled", true);
    p.strip_width = th.number("strip_width", p.strip_width, {0.0, 1e6, true, false});
    p.time_constant = th.number("time_constant", p.time_constant, yaml::positive());
    p.temperature = th.number("temperature", p.temperature, yaml::positive());
    th.finish();
  }
  // Checks that need several keys: name the key that is best changed.
  Derived d;
  try {
    d = derive(p);
  } catch (const Error& e) {
    throw InputError(scene.file(), scene.key_of("fluid_particles"), std::to_string(p.fluid_particles),
                     ">= 9 (3 x 3 lattice)", e.what());
  }
  if (p.thermostat_on && p.strip_width * d.distance >= d.length) {
    std::ostringstream allowed;
    allowed << "(0, " << d.length / d.distance << ") (the channel length in units of a)";
    throw InputError(scene.file(), scene.key_of("thermostat") + ".strip_width", std::to_string(p.strip_width),
                     allowed.str(), "is wider than the channel");
  }
  if (d.discs > 0) {
    rigid::check_disc_geometry(scene.file(), scene.key_of("radius_over_length"), p.radius_over_length,
                               scene.key_of("ring_offset"), p.ring_offset, d.radius, d.ring_radius, d.distance,
                               d.length);
  }
  return p;
}

void register_method() {
  channel::register_method("pd", [](yaml::Reader& scene, const channel::CommonOptions& options)
                                      -> std::unique_ptr<channel::Simulation> {
    const Parameters p = parameters_from_scene(scene, options);
    try {
      return std::make_unique<ParticleDynamics>(p);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      // The only construction failure that depends on the scene alone: disc placement.
      throw InputError(scene.file(), scene.key_of("concentration"), std::to_string(p.concentration),
                       "a concentration whose discs can be placed (see the message)", e.what());
    }
  });
}

}  // namespace suspension::pd
