// Scaling relations (8) and the derived quantities of an SPH channel (see parameters.hpp).
#include <suspension/common/error.hpp>
#include <suspension/sph/parameters.hpp>

#include <cmath>
#include <numbers>

namespace suspension::sph {

Derived derive(const Parameters& p) {
  Derived d;
  d.columns = static_cast<int>(std::lround(std::sqrt(static_cast<double>(p.fluid_particles))));
  if (d.columns < 3) throw Error("SPH: fluid_particles gives fewer than 3 lattice columns");
  d.lattice_sites = static_cast<std::int64_t>(d.columns) * d.columns;
  d.scale = p.reference_particles / static_cast<double>(d.lattice_sites);
  const double root = std::sqrt(d.scale);
  d.distance = root * p.distance;  // eq. (8): a1 = sqrt(N0/N1) a0
  d.mass = d.scale * p.mass;       //          m1 = (N0/N1) m0
  d.force = root * p.force;        //          f1 = sqrt(N0/N1) f0
  d.spacing = p.lattice_ratio * d.distance;
  d.length = d.columns * d.spacing;
  // The sound speed of §3 (v_s = 2.45) is the PD one, sqrt(6 f a / m); both methods use it.
  d.sound_speed = std::sqrt(6.0 * d.force * d.distance / d.mass);
  d.time_unit = 2.0 * std::numbers::pi * std::sqrt(d.mass * d.distance / (6.0 * d.force));
  d.time_step = p.time_step * d.time_unit;
  d.cutoff = p.cutoff_ratio * d.distance;
  d.fluid_density = d.mass / (d.spacing * d.spacing);
  d.eos_coefficient = p.stiffness * d.fluid_density * d.sound_speed * d.sound_speed;
  d.bulk_modulus = p.gamma * d.eos_coefficient;
  d.kinematic_viscosity = (p.alpha / 8.0 + p.beta) * d.cutoff * d.sound_speed;
  // (mg/f) at N0 gives g0 = (mg/f) f0 / m0; eq. (8): g1 = (N0/N1) g0.
  d.reference_body_force = p.body_force_on ? d.scale * p.body_force * p.force / p.mass : 0.0;
  d.radius = p.radius_over_length * d.length;
  d.ring_radius = d.radius + p.ring_offset * d.distance;
  d.discs = static_cast<std::int64_t>(
      std::llround(p.concentration * d.length * d.length / (std::numbers::pi * d.radius * d.radius)));
  d.core_force = p.core_force * d.force;
  d.core_cutoff = p.core_cutoff * d.distance;
  d.acoustic_time = d.length / d.sound_speed;
  return d;
}

}  // namespace suspension::sph
