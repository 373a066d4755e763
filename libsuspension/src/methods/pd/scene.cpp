// The PD scene keys (read at the edge into pd::Parameters from their descriptions,
// parameter_table.cpp), the checks that need several keys, and the factory registered as
// "pd" with the channel driver.
#include <suspension/core/error.hpp>
#include <suspension/engine/scene_keys.hpp>
#include <suspension/methods/pd/parameter_table.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>
#include <suspension/methods/pd/register.hpp>

#include <sstream>

namespace suspension::pd {

Parameters parameters_from_scene(yaml::Reader& scene, const channel::CommonOptions& options) {
  const Parameters p = engine::parameters_from_table(scene, options, parameter_table());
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
