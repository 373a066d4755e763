// The SPH scene keys (read at the edge into sph::Parameters from their descriptions,
// parameter_table.cpp), the checks that need several keys, and the factory registered as
// "sph" with the channel driver.
#include <suspension/core/error.hpp>
#include <suspension/engine/scene_keys.hpp>
#include <suspension/methods/sph/parameter_table.hpp>
#include <suspension/methods/sph/register.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <cmath>
#include <sstream>

namespace suspension::sph {

Parameters parameters_from_scene(yaml::Reader& scene, const channel::CommonOptions& options) {
  const Parameters p = engine::parameters_from_table(scene, options, parameter_table());
  if (p.disc_fluid_cutoff > 1.0 && p.disc_fluid_cutoff <= 1.12) {
    throw InputError(scene.file(), scene.key_of("disc_fluid") + ".cutoff", std::to_string(p.disc_fluid_cutoff),
                     "1 (repulsive branch only) or (1.12, cutoff]",
                     "the spline of (6) starts at b = (13/7)^(1/6) a = 1.109 a");
  }
  if (p.fluid_start == FluidStart::random && p.concentration > 0.0) {
    throw InputError(scene.file(), scene.key_of("fluid_start"), "random", "lattice (with concentration > 0)",
                     "the random start is made for the pure fluid only (concentration 0; README \"Disordered start\")");
  }
  // Checks that need several keys: name the key that is best changed.
  const Derived d = engine::derive_from_scene(scene, p, [](const Parameters& q) { return derive(q); });
  if (d.length < 3.0 * (d.cutoff + p.skin * d.distance)) {
    std::ostringstream allowed;
    allowed << ">= " << static_cast<long>(std::ceil(3.0 * (p.cutoff_ratio + p.skin) / p.lattice_ratio)) << "^2";
    throw InputError(scene.file(), scene.key_of("fluid_particles"), std::to_string(p.fluid_particles),
                     allowed.str(), "gives a channel narrower than 3 interaction ranges");
  }
  engine::check_disc_keys(scene, p, d);
  return p;
}

void register_method() {
  engine::register_channel_method<SphSimulation>("sph", parameters_from_scene);
}

}  // namespace suspension::sph
