// Scaling relations (8) and the derived quantities of a PD channel (see parameters.hpp).
#include <suspension/core/error.hpp>
#include <suspension/methods/pd/parameters.hpp>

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
  static_cast<engine::ChannelScale&>(d) = engine::scale_channel(engine::ChannelScaleInputs::of(p), "PD");
  d.initial_viscosity = p.initial_viscosity > 0 ? p.initial_viscosity : estimated_viscosity(p);
  d.temperature = p.temperature * d.force * d.distance;
  return d;
}

}  // namespace suspension::pd
