// Eq. (5): viscosity from the mean channel velocity, with error and ratio bias
// (viscosity.hpp).
#include <suspension/analysis/viscosity.hpp>

#include <cmath>
#include <string>

#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {

double mixture_density(double fluid_mass, std::size_t fluid_particles, double proppant_mass,
                       std::size_t proppant_particles, double width) {
  detail::require(fluid_mass >= 0.0 && proppant_mass >= 0.0 && width > 0.0, "mixture_density",
                  "masses must be >= 0 and the width > 0");
  return (fluid_mass * static_cast<double>(fluid_particles) +
          proppant_mass * static_cast<double>(proppant_particles)) /
         (width * width);
}

ValueWithError viscosity_from_mean_velocity(double density, double body_force, double width,
                                            double mean_velocity, double velocity_stderr) {
  constexpr const char* who = "viscosity_from_mean_velocity (eq. 5)";
  detail::require(density > 0.0 && std::isfinite(density), who,
                  "density must be > 0, got " + std::to_string(density));
  detail::require(body_force > 0.0 && std::isfinite(body_force), who,
                  "body force must be > 0, got " + std::to_string(body_force));
  detail::require(width > 0.0 && std::isfinite(width), who,
                  "width must be > 0, got " + std::to_string(width));
  detail::require(mean_velocity > 0.0 && std::isfinite(mean_velocity), who,
                  "mean velocity v_av must be > 0 (along the body force), got " +
                      std::to_string(mean_velocity));
  detail::require(velocity_stderr >= 0.0 && std::isfinite(velocity_stderr), who,
                  "velocity standard error must be >= 0, got " + std::to_string(velocity_stderr));
  ValueWithError mu;
  mu.value = density * body_force * width * width / (12.0 * mean_velocity);
  const double relative = velocity_stderr / mean_velocity;
  mu.standard_error = mu.value * relative;
  mu.bias = mu.value * relative * relative;
  return mu;
}

ValueWithError viscosity_from_mean_velocity(double density, double body_force, double width,
                                            const MeanEstimate& mean_velocity) {
  return viscosity_from_mean_velocity(density, body_force, width, mean_velocity.mean,
                                      mean_velocity.standard_error);
}

ValueWithError ratio(const ValueWithError& numerator, const ValueWithError& denominator) {
  detail::require(denominator.value != 0.0 && std::isfinite(denominator.value), "ratio",
                  "the denominator must be finite and non-zero");
  ValueWithError r;
  r.value = numerator.value / denominator.value;
  const double rb = denominator.standard_error / denominator.value;
  if (numerator.value != 0.0) {
    const double ra = numerator.standard_error / numerator.value;
    r.standard_error = std::abs(r.value) * std::sqrt(ra * ra + rb * rb);
    r.bias = r.value * (numerator.bias / numerator.value - denominator.bias / denominator.value +
                        rb * rb);
  } else {
    // a = 0: the first-order term is se_a / |b| alone.
    r.standard_error = numerator.standard_error / std::abs(denominator.value);
    r.bias = numerator.bias / denominator.value;
  }
  return r;
}

ValueWithError relative_viscosity(const ValueWithError& suspension, const ValueWithError& fluid) {
  return ratio(suspension, fluid);
}

CorrelationFloor flux_mode_correlation_floor(double density, double width, double viscosity, double estimate) {
  CorrelationFloor out;
  out.time = estimate;
  const bool computable = std::isfinite(density) && density > 0 && std::isfinite(width) && width > 0 &&
                          std::isfinite(viscosity) && viscosity > 0;
  if (!computable) return out;
  out.floor = density * width * width / (12.0 * viscosity);
  if (!(std::isfinite(estimate) && estimate > 0) || estimate >= out.floor) return out;
  out.time = out.floor;
  out.error_scale = std::sqrt(out.floor / estimate);
  return out;
}

}  // namespace suspension::analysis
