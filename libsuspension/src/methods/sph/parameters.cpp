// Scaling relations (8) and the derived quantities of an SPH channel (see parameters.hpp).
#include <suspension/core/error.hpp>
#include <suspension/methods/sph/parameters.hpp>

#include <cmath>
#include <numbers>

namespace suspension::sph {

Derived derive(const Parameters& p) {
  Derived d;
  static_cast<engine::ChannelScale&>(d) = engine::scale_channel(engine::ChannelScaleInputs::of(p), "SPH");
  d.eos_coefficient = p.stiffness * d.fluid_density * d.sound_speed * d.sound_speed;
  d.bulk_modulus = p.gamma * d.eos_coefficient;
  d.kinematic_viscosity = (p.alpha / 8.0 + p.beta) * d.cutoff * d.sound_speed;
  d.core_force = p.core_force * d.force;
  d.core_cutoff = p.core_cutoff * d.distance;
  d.acoustic_time = d.length / d.sound_speed;
  return d;
}

}  // namespace suspension::sph
