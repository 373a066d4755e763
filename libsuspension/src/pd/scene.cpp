// The PD scene keys (read at the edge into pd::Parameters) and the factory registered as
// "pd" with the channel driver. Every key, its default and its units are in README.md.
#include <suspension/common/error.hpp>
#include <suspension/engine/scene_keys.hpp>
#include <suspension/pd/particle_dynamics.hpp>
#include <suspension/pd/register.hpp>

#include <sstream>

namespace suspension::pd {

Parameters parameters_from_scene(yaml::Reader& scene, const channel::CommonOptions& options) {
  Parameters p;
  engine::read_channel_keys(scene, options, p);  // the keys PD and SPH share
  p.time_step = scene.number("time_step", p.time_step, {0.0, 0.2, true, false});
  p.cutoff_ratio = scene.number("cutoff", p.cutoff_ratio, {1.2, 4.0, false, false});
  p.initial_viscosity = scene.number("initial_viscosity", p.initial_viscosity, yaml::non_negative());
  p.fluid_exclusion = scene.number("fluid_exclusion", p.fluid_exclusion, {0.0, 2.0, false, false});
  {
    auto th = scene.child("thermostat");
    p.thermostat_on = th.boolean("enabled", true);
    p.strip_width = th.number("strip_width", p.strip_width, {0.0, 1e6, true, false});
    p.time_constant = th.number("time_constant", p.time_constant, yaml::positive());
    p.temperature = th.number("temperature", p.temperature, yaml::positive());
    th.finish();
  }
  // Checks that need several keys: name the key that is best changed.
  const Derived d = engine::derive_from_scene(scene, p, [](const Parameters& q) { return derive(q); });
  if (p.thermostat_on && p.strip_width * d.distance >= d.length) {
    std::ostringstream allowed;
    allowed << "(0, " << d.length / d.distance << ") (the channel length in units of a)";
    throw InputError(scene.file(), scene.key_of("thermostat") + ".strip_width", std::to_string(p.strip_width),
                     allowed.str(), "is wider than the channel");
  }
  engine::check_disc_keys(scene, p, d);
  return p;
}

void register_method() {
  engine::register_channel_method<ParticleDynamics>("pd", parameters_from_scene);
}

}  // namespace suspension::pd
