// Weighted least-squares fits of the binned velocity profile (profile_fit.hpp).
#include <suspension/analysis/profile_fit.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include <suspension/analysis/distributions.hpp>
#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {
namespace {

void check_profile(std::span<const double> y, std::span<const double> v,
                   std::span<const double> se, std::size_t min_bins, const char* who) {
  detail::require(y.size() == v.size() && y.size() == se.size(), who,
                  "y, velocity and standard_error must have the same length (got " +
                      std::to_string(y.size()) + ", " + std::to_string(v.size()) + ", " +
                      std::to_string(se.size()) + ")");
  detail::require(y.size() >= min_bins, who,
                  "need at least " + std::to_string(min_bins) + " bins, got " +
                      std::to_string(y.size()));
  for (std::size_t i = 0; i < y.size(); ++i) {
    detail::require(std::isfinite(y[i]) && std::isfinite(v[i]), who,
                    "bin " + std::to_string(i) + " has a non-finite position or velocity");
    detail::require(se[i] > 0.0 && std::isfinite(se[i]), who,
                    "bin " + std::to_string(i) + " has standard error " + std::to_string(se[i]) +
                        "; must be finite and > 0 (drop empty bins)");
  }
}

void check_physics(double density, double body_force, const char* who) {
  detail::require(density > 0.0 && std::isfinite(density), who,
                  "density must be > 0, got " + std::to_string(density));
  detail::require(body_force > 0.0 && std::isfinite(body_force), who,
                  "body force must be > 0, got " + std::to_string(body_force));
}

double birge_factor(double reduced_chi_squared, std::size_t dof) {
  return dof > 0 ? std::max(1.0, std::sqrt(reduced_chi_squared)) : 1.0;
}

}  // namespace

double QuadraticProfileFit::evaluate(double y) const {
  return coefficients[0] + y * (coefficients[1] + y * coefficients[2]);
}

double QuadraticProfileFit::derivative(double y) const {
  return coefficients[1] + 2.0 * coefficients[2] * y;
}

QuadraticProfileFit fit_quadratic_profile(std::span<const double> y, std::span<const double> velocity,
                                          std::span<const double> standard_error, double density,
                                          double body_force) {
  constexpr const char* who = "fit_quadratic_profile";
  check_profile(y, velocity, standard_error, 4, who);
  check_physics(density, body_force, who);
  const std::size_t n = y.size();
  // Centred, scaled coordinate u = (y - centre) / scale keeps the normal matrix O(1).
  const auto [lowest, highest] = std::minmax_element(y.begin(), y.end());
  const double centre = 0.5 * (*lowest + *highest);
  const double scale = 0.5 * (*highest - *lowest);
  detail::require(scale > 0.0, who, "all bins are at the same position");

  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (y[i] - centre) / scale;
    const double w = 1.0 / (standard_error[i] * standard_error[i]);
    const Eigen::Vector3d basis(1.0, u, u * u);
    normal += w * basis * basis.transpose();
    rhs += w * velocity[i] * basis;
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
  detail::require(solver.info() == Eigen::Success && solver.isPositive(), who,
                  "the fit is singular (fewer than 3 distinct bin positions?)");
  const Eigen::Vector3d a = solver.solve(rhs);
  const Eigen::Matrix3d covariance_a = solver.solve(Eigen::Matrix3d::Identity());

  // Back to y: v = a0 + a1 u + a2 u^2 with u = (y - centre)/scale, so c = T a.
  Eigen::Matrix3d transform;
  transform << 1.0, -centre / scale, centre * centre / (scale * scale),  //
      0.0, 1.0 / scale, -2.0 * centre / (scale * scale),                 //
      0.0, 0.0, 1.0 / (scale * scale);
  const Eigen::Vector3d c = transform * a;
  const Eigen::Matrix3d covariance = transform * covariance_a * transform.transpose();

  QuadraticProfileFit fit;
  for (int i = 0; i < 3; ++i) {
    fit.coefficients[i] = c(i);
    for (int j = 0; j < 3; ++j) fit.covariance[i][j] = covariance(i, j);
  }
  double chi2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (y[i] - centre) / scale;
    const double r = (velocity[i] - (a(0) + u * (a(1) + u * a(2)))) / standard_error[i];
    chi2 += r * r;
  }
  fit.chi_squared = chi2;
  fit.degrees_of_freedom = n - 3;
  const double dof = static_cast<double>(fit.degrees_of_freedom);
  fit.reduced_chi_squared = chi2 / dof;
  fit.p_value = chi_squared_survival(chi2, dof);

  // mu = -rho g / (2 c2); se(mu) = |mu| se(c2) / |c2|.  A convex or flat profile (c2 >= 0)
  // gives a negative or infinite viscosity: reported as such, the caller judges.
  const double c2 = c(2);
  const double se_c2 = std::sqrt(covariance(2, 2));
  fit.viscosity.value = -density * body_force / (2.0 * c2);
  const double relative = se_c2 / std::abs(c2);
  fit.viscosity.standard_error = std::abs(fit.viscosity.value) * relative;
  fit.viscosity.bias = fit.viscosity.value * relative * relative;
  fit.viscosity_stderr_scaled =
      fit.viscosity.standard_error * birge_factor(fit.reduced_chi_squared, fit.degrees_of_freedom);

  // Zero crossings, computed in u (well conditioned), stable quadratic formula.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.zero_crossings = {nan, nan};
  const double disc = a(1) * a(1) - 4.0 * a(2) * a(0);
  if (a(2) != 0.0 && disc >= 0.0) {
    const double q = -0.5 * (a(1) + std::copysign(std::sqrt(disc), a(1)));
    double u1 = q / a(2);
    double u2 = q != 0.0 ? a(0) / q : u1;
    if (u1 > u2) std::swap(u1, u2);
    fit.zero_crossings = {centre + scale * u1, centre + scale * u2};
  }
  return fit;
}

namespace {

// b = v(y_w) / (n . grad v) with the inward normal n: +v'(y0) at the lower wall, -v'(y1)
// at the upper one; its gradient in c by the quotient rule.
struct WallSlip {
  double value = 0.0;
  std::array<double, 3> gradient{};
};

WallSlip wall_slip(const QuadraticProfileFit& fit, double yw, double inward) {
  const double v = fit.evaluate(yw);
  const double slope = inward * fit.derivative(yw);
  detail::require(slope != 0.0, "slip_lengths", "the fitted profile has zero slope at the wall y = " + std::to_string(yw));
  WallSlip w;
  w.value = v / slope;
  // dv/dc = (1, y, y^2); dslope/dc = inward * (0, 1, 2y).
  const std::array<double, 3> dv{1.0, yw, yw * yw};
  const std::array<double, 3> ds{0.0, inward, inward * 2.0 * yw};
  for (int i = 0; i < 3; ++i) w.gradient[i] = (dv[i] - w.value * ds[i]) / slope;
  return w;
}

ValueWithError with_error(const QuadraticProfileFit& fit, double value, const std::array<double, 3>& gradient) {
  double variance = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) variance += gradient[i] * fit.covariance[i][j] * gradient[j];
  ValueWithError result;
  result.value = value;
  result.standard_error = std::sqrt(std::max(0.0, variance));
  return result;
}

}  // namespace

SlipLengths slip_lengths(const QuadraticProfileFit& fit, double y_lower_wall, double y_upper_wall) {
  const auto lower = wall_slip(fit, y_lower_wall, +1.0), upper = wall_slip(fit, y_upper_wall, -1.0);
  SlipLengths s;
  s.lower = with_error(fit, lower.value, lower.gradient);
  s.upper = with_error(fit, upper.value, upper.gradient);
  return s;
}

ValueWithError mean_slip_length(const QuadraticProfileFit& fit, double y_lower_wall, double y_upper_wall) {
  const auto lower = wall_slip(fit, y_lower_wall, +1.0), upper = wall_slip(fit, y_upper_wall, -1.0);
  std::array<double, 3> gradient{};
  for (int i = 0; i < 3; ++i) gradient[i] = 0.5 * (lower.gradient[i] + upper.gradient[i]);
  return with_error(fit, 0.5 * (lower.value + upper.value), gradient);
}

PoiseuilleProfileFit fit_poiseuille_profile(std::span<const double> y, std::span<const double> velocity,
                                            std::span<const double> standard_error, double density,
                                            double body_force, double y_lower_wall,
                                            double y_upper_wall) {
  constexpr const char* who = "fit_poiseuille_profile";
  check_profile(y, velocity, standard_error, 2, who);
  check_physics(density, body_force, who);
  detail::require(y_lower_wall < y_upper_wall, who,
                  "need y_lower_wall < y_upper_wall, got " + std::to_string(y_lower_wall) +
                      " and " + std::to_string(y_upper_wall));
  // v = alpha f(y), f = (y - y0)(y1 - y): alpha = sum w f v / sum w f^2.
  double sff = 0.0, sfv = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double f = (y[i] - y_lower_wall) * (y_upper_wall - y[i]);
    const double w = 1.0 / (standard_error[i] * standard_error[i]);
    sff += w * f * f;
    sfv += w * f * velocity[i];
  }
  detail::require(sff > 0.0, who, "all bins lie on the walls");
  PoiseuilleProfileFit fit;
  fit.amplitude = sfv / sff;
  fit.amplitude_stderr = 1.0 / std::sqrt(sff);
  double chi2 = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double f = (y[i] - y_lower_wall) * (y_upper_wall - y[i]);
    const double r = (velocity[i] - fit.amplitude * f) / standard_error[i];
    chi2 += r * r;
  }
  fit.chi_squared = chi2;
  fit.degrees_of_freedom = y.size() - 1;
  const double dof = static_cast<double>(fit.degrees_of_freedom);
  fit.reduced_chi_squared = chi2 / dof;
  fit.p_value = chi_squared_survival(chi2, dof);
  fit.viscosity.value = density * body_force / (2.0 * fit.amplitude);
  const double relative = fit.amplitude_stderr / std::abs(fit.amplitude);
  fit.viscosity.standard_error = std::abs(fit.viscosity.value) * relative;
  fit.viscosity.bias = fit.viscosity.value * relative * relative;
  fit.viscosity_stderr_scaled =
      fit.viscosity.standard_error * birge_factor(fit.reduced_chi_squared, fit.degrees_of_freedom);
  return fit;
}

BinnedProfileStatistics binned_profile_statistics(std::span<const double> samples, std::size_t bins,
                                                  ErrorMethod method) {
  constexpr const char* who = "binned_profile_statistics";
  detail::require(bins > 0 && samples.size() % bins == 0, who,
                  "samples.size() (" + std::to_string(samples.size()) +
                      ") must be a multiple of bins (" + std::to_string(bins) + ")");
  const std::size_t rows = samples.size() / bins;
  BinnedProfileStatistics s;
  s.mean.resize(bins);
  s.standard_error.resize(bins);
  s.effective_samples.resize(bins);
  s.reliable.resize(bins);
  std::vector<double> column(rows);
  for (std::size_t b = 0; b < bins; ++b) {
    for (std::size_t r = 0; r < rows; ++r) column[r] = samples[r * bins + b];
    const MeanEstimate e = estimate_mean(column, method);
    s.mean[b] = e.mean;
    s.standard_error[b] = e.standard_error;
    s.effective_samples[b] = e.effective_samples;
    s.reliable[b] = e.reliable;
  }
  return s;
}

double bin_standard_error(double variance, double count, double statistical_inefficiency) {
  detail::require(variance >= 0.0 && count > 0.0 && statistical_inefficiency > 0.0,
                  "bin_standard_error",
                  "need variance >= 0, count > 0 and statistical inefficiency > 0");
  return std::sqrt(variance * statistical_inefficiency / count);
}

}  // namespace suspension::analysis
