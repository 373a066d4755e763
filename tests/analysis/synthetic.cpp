#include "synthetic.hpp"

#include <algorithm>
#include <cmath>

namespace suspension::analysis::testing {

std::vector<double> ar1_series(std::size_t n, double phi, double sigma, std::mt19937_64& rng,
                               double mean) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x(n);
  double state = sigma * normal(rng);  // stationary start
  const double innovation = sigma * std::sqrt(1.0 - phi * phi);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) state = phi * state + innovation * normal(rng);
    x[i] = mean + state;
  }
  return x;
}

double ar1_tau_int(double phi) { return (1.0 + phi) / (2.0 * (1.0 - phi)); }

double ar1_variance_of_mean(std::size_t n, double phi, double sigma) {
  const double nd = static_cast<double>(n);
  double sum = 0.0, power = 1.0;
  for (std::size_t t = 1; t < n; ++t) {
    power *= phi;
    if (power < 1e-300) break;
    sum += (1.0 - static_cast<double>(t) / nd) * power;
  }
  return sigma * sigma / nd * (1.0 + 2.0 * sum);
}

double normal_coverage(double k) { return std::erf(k / std::sqrt(2.0)); }

double binomial_sigma(double p, std::size_t trials) {
  return std::sqrt(p * (1.0 - p) / static_cast<double>(trials));
}

}  // namespace suspension::analysis::testing

namespace suspension::analysis::testing {

CoverageStudy coverage_study(std::size_t trials, std::size_t n, double phi, std::uint64_t seed,
                             const std::function<MeanEstimate(std::span<const double>)>& estimator) {
  std::mt19937_64 rng(seed);
  CoverageStudy s;
  s.trials = trials;
  s.true_standard_error = std::sqrt(ar1_variance_of_mean(n, phi, 1.0));
  double one = 0, two = 0, ratio = 0, se_sum = 0, se_squares = 0, unc = 0, tau = 0, tau2 = 0,
         reliable = 0;
  for (std::size_t t = 0; t < trials; ++t) {
    const std::vector<double> x = ar1_series(n, phi, 1.0, rng);
    const MeanEstimate e = estimator(x);
    if (std::abs(e.mean) <= e.standard_error) ++one;
    if (std::abs(e.mean) <= 2.0 * e.standard_error) ++two;
    ratio += e.standard_error * e.standard_error / (s.true_standard_error * s.true_standard_error);
    se_sum += e.standard_error;
    se_squares += e.standard_error * e.standard_error;
    unc += e.standard_error_uncertainty;
    tau += e.tau_int;
    tau2 += e.tau_int * e.tau_int;
    if (e.reliable) ++reliable;
  }
  const double r = static_cast<double>(trials);
  s.within_one_sigma = one / r;
  s.within_two_sigma = two / r;
  s.mean_variance_ratio = ratio / r;
  s.mean_standard_error = se_sum / r;
  s.spread_standard_error = std::sqrt(std::max(0.0, se_squares / r - (se_sum / r) * (se_sum / r)));
  s.mean_reported_uncertainty = unc / r;
  s.mean_tau_int = tau / r;
  s.spread_tau_int = std::sqrt(std::max(0.0, tau2 / r - (tau / r) * (tau / r)));
  s.reliable_fraction = reliable / r;
  return s;
}

}  // namespace suspension::analysis::testing
