// Scaling relations (8) and the derived quantities of a PD channel (see parameters.hpp).
#include <suspension/common/error.hpp>
#include <suspension/pd/parameters.hpp>

#include <cmath>
#include <numbers>

namespace suspension::pd {

double estimated_viscosity(const Parameters& p) {
  // Measured once (README "Pure-fluid check"): at N = 1e4 with the default parameters,
  // mu = 0.687 from v_av by eq. (5) and 0.676 from the curvature of the steady profile;
  // by eq. (8) (mu1 = sqrt(N0/N1) mu0) that is 0.34 at N0 = 4e4. The Re ~ 30 of §3 would
  // give 0.229 instead (rho_f L sqrt(g0 L / (12 Re))). Only the initial profile uses it.
  constexpr double viscosity_at_reference = 0.34;
  const auto columns = std::lround(std::sqrt(static_cast<double>(p.fluid_particles)));
  const double sites = static_cast<double>(columns) * static_cast<double>(columns);
  return viscosity_at_reference * std::sqrt(p.reference_particles / sites);
}

Derived derive(const Parameters& p) {
  Derived d;
  d.columns = static_cast<int>(std::lround(std::sqrt(static_cast<double>(p.fluid_particles))));
  if (d.columns < 3) throw Error("PD: fluid_particles gives fewer than 3 lattice columns");
  d.lattice_sites = static_cast<std::int64_t>(d.columns) * d.columns;
  d.scale = p.reference_particles / static_cast<double>(d.lattice_sites);
  const double root = std::sqrt(d.scale);
  d.distance = root * p.distance;   // eq. (8): a1 = sqrt(N0/N1) a0
  d.mass = d.scale * p.mass;        //          m1 = (N0/N1) m0
  d.force = root * p.force;         //          f1 = sqrt(N0/N1) f0
  d.spacing = p.lattice_ratio * d.distance;
  d.length = d.columns * d.spacing;
  d.sound_speed = std::sqrt(6.0 * d.force * d.distance / d.mass);
  d.time_unit = 2.0 * std::numbers::pi * std::sqrt(d.mass * d.distance / (6.0 * d.force));
  d.time_step = p.time_step * d.time_unit;
  d.cutoff = p.cutoff_ratio * d.distance;
  d.fluid_density = d.mass / (d.spacing * d.spacing);
  // (mg/f) at N0 gives g0 = (mg/f) f0 / m0; eq. (8): g1 = (N0/N1) g0.
  d.reference_body_force = p.body_force_on ? d.scale * p.body_force * p.force / p.mass : 0.0;
  d.radius = p.radius_over_length * d.length;
  d.ring_radius = d.radius + p.ring_offset * d.distance;
  d.discs = static_cast<std::int64_t>(
      std::llround(p.concentration * d.length * d.length / (std::numbers::pi * d.radius * d.radius)));
  d.initial_viscosity = p.initial_viscosity > 0 ? p.initial_viscosity : estimated_viscosity(p);
  d.temperature = p.temperature * d.force * d.distance;
  return d;
}

}  // namespace suspension::pd
