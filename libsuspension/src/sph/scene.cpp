// The SPH scene keys (read at the edge into sph::Parameters) and the factory registered as
// "sph" with the channel driver. Every key, its default and its units: README.md.
#include <suspension/common/error.hpp>
#include <suspension/rigid/disc_shape.hpp>
#include <suspension/sph/register.hpp>
#include <suspension/sph/sph_simulation.hpp>

#include <cmath>
#include <sstream>

namespace suspension::sph {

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
  p.time_step = scene.number("time_step", p.time_step, {0.0, 0.5, true, false});
  p.cutoff_ratio = scene.number("cutoff", p.cutoff_ratio, {1.5, 5.0, false, false});
  {
    auto coupling = scene.child("disc_fluid");
    p.disc_fluid_cutoff = coupling.number("cutoff", p.cutoff_ratio, yaml::closed(1.0, p.cutoff_ratio));
    if (p.disc_fluid_cutoff > 1.0 && p.disc_fluid_cutoff <= 1.12) {
      throw InputError(scene.file(), coupling.key_of("cutoff"), std::to_string(p.disc_fluid_cutoff),
                       "1 (repulsive branch only) or (1.12, cutoff]",
                       "the spline of (6) starts at b = (13/7)^(1/6) a = 1.109 a");
    }
    coupling.finish();
  }
  p.lattice_ratio = scene.number("lattice_spacing", p.lattice_ratio, {0.8, 1.2, false, false});
  p.random_velocity = scene.number("random_velocity", p.random_velocity, yaml::non_negative());
  p.body_force = scene.number("body_force", p.body_force, yaml::non_negative());
  p.alpha = scene.number("alpha", p.alpha, {0.0, 10.0, true, false});
  p.beta = scene.number("beta", p.beta, yaml::closed(0.0, 10.0));
  p.epsilon = scene.number("epsilon", p.epsilon, {0.0, 1.0, false, false});
  p.stiffness = scene.number("stiffness", p.stiffness, {0.0, 10.0, true, false});
  p.gamma = static_cast<int>(scene.integer("gamma", p.gamma, 1, 15));
  p.initial_flow = scene.choice("initial_flow", "poiseuille", {"poiseuille", "rest"}) == "poiseuille";
  p.extrapolate_velocity =
      scene.choice("viscous_velocity", "half_step", {"half_step", "extrapolated"}) == "extrapolated";
  p.skin = scene.number("skin", p.skin, {0.0, 2.0, true, false});
  p.disc_gap = scene.number("disc_gap", p.disc_gap, yaml::non_negative());
  p.wall_clearance = scene.number("wall_clearance", p.wall_clearance, yaml::non_negative());
  p.ring_offset = scene.number("ring_offset", p.ring_offset, yaml::closed(-1e3, 2.0));
  p.fluid_exclusion = scene.number("fluid_exclusion", p.fluid_exclusion, {0.5, 3.0, false, false});
  p.fill_voids = scene.boolean("fill_voids", p.fill_voids);
  {
    auto ref = scene.child("reference");
    p.reference_particles = static_cast<double>(ref.integer("particles", 40000, 100, 100'000'000));
    p.mass = ref.number("mass", p.mass, yaml::positive());
    p.distance = ref.number("distance", p.distance, yaml::positive());
    p.force = ref.number("force", p.force, yaml::positive());
    ref.finish();
  }
  {
    auto core = scene.child("core");
    p.core_force = core.number("force", p.core_force, yaml::non_negative());
    p.core_cutoff = core.number("cutoff", p.core_cutoff, {0.0, 2.5, true, false});
    core.finish();
  }
  {
    auto walls = scene.child("walls");
    p.wall_velocity = walls.choice("velocity", "mirror", {"mirror", "rest"}) == "mirror" ? WallVelocity::mirror
                                                                                       : WallVelocity::rest;
    p.mirror_limit = walls.number("mirror_limit", p.mirror_limit, {1.0, 100.0, false, false});
    walls.finish();
  }
  {
    auto eq = scene.child("equilibration");
    p.equilibrate = eq.boolean("enabled", true);
    p.compression = eq.number("compression", p.compression, {0.5, 1.0, false, false});
    p.target_pressure = eq.number("target_pressure", p.target_pressure, {0.0, 0.5, true, false});
    p.hold = eq.number("hold", p.hold, yaml::non_negative());
    p.ramp = eq.number("ramp", p.ramp, yaml::positive());
    p.settle = eq.number("settle", p.settle, yaml::non_negative());
    eq.finish();
  }
  // Checks that need several keys: name the key that is best changed.
  Derived d;
  try {
    d = derive(p);
  } catch (const Error& e) {
    throw InputError(scene.file(), scene.key_of("fluid_particles"), std::to_string(p.fluid_particles),
                     ">= 9 (3 x 3 lattice)", e.what());
  }
  if (d.length < 3.0 * (d.cutoff + p.skin * d.distance)) {
    std::ostringstream allowed;
    allowed << ">= " << static_cast<long>(std::ceil(3.0 * (p.cutoff_ratio + p.skin) / p.lattice_ratio)) << "^2";
    throw InputError(scene.file(), scene.key_of("fluid_particles"), std::to_string(p.fluid_particles),
                     allowed.str(), "gives a channel narrower than 3 interaction ranges");
  }
  if (d.discs > 0) {
    rigid::check_disc_geometry(scene.file(), scene.key_of("radius_over_length"), p.radius_over_length,
                               scene.key_of("ring_offset"), p.ring_offset, d.radius, d.ring_radius, d.distance,
                               d.length);
  }
  return p;
}

void register_method() {
  channel::register_method("sph", [](yaml::Reader& scene, const channel::CommonOptions& options)
                                       -> std::unique_ptr<channel::Simulation> {
    const Parameters p = parameters_from_scene(scene, options);
    try {
      return std::make_unique<SphSimulation>(p);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      // The only construction failure that depends on the scene alone: disc placement.
      throw InputError(scene.file(), scene.key_of("concentration"), std::to_string(p.concentration),
                       "a concentration whose discs can be placed (see the message)", e.what());
    }
  });
}

}  // namespace suspension::sph
