// Synthetic series with known statistics for the analysis tests.
//
// AR(1): x_t = phi x_{t-1} + sqrt(1 - phi^2) sigma e_t, e_t ~ N(0, 1), started from the
// stationary distribution, so x is stationary with variance sigma^2 and
// rho(t) = phi^|t|.  Then
//   tau_int = 1/2 + sum_{t>=1} phi^t = (1 + phi) / (2 (1 - phi)),
//   var(xbar_n) = (sigma^2 / n) [1 + 2 sum_{t=1}^{n-1} (1 - t/n) phi^t]   (exact).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace suspension::analysis::testing {

std::vector<double> ar1_series(std::size_t n, double phi, double sigma, std::mt19937_64& rng,
                               double mean = 0.0);

double ar1_tau_int(double phi);

// Exact variance of the mean of n samples of the AR(1) process above.
double ar1_variance_of_mean(std::size_t n, double phi, double sigma);

// Fraction of trials with |x| <= k sigma for a standard normal: the nominal coverage.
double normal_coverage(double k);

// Binomial standard deviation of a fraction over `trials` for probability p.
double binomial_sigma(double p, std::size_t trials);

}  // namespace suspension::analysis::testing

#include <functional>
#include <span>

#include <suspension/analysis/estimate.hpp>

namespace suspension::analysis::testing {

// Coverage study: `trials` AR(1) realizations of length n, each estimated with
// `estimator`; the true mean is 0 and the true standard error sqrt(ar1_variance_of_mean).
struct CoverageStudy {
  std::size_t trials = 0;
  double within_one_sigma = 0.0;   // fraction with |xbar| <= se
  double within_two_sigma = 0.0;   // fraction with |xbar| <= 2 se
  double true_standard_error = 0.0;
  double mean_variance_ratio = 0.0;  // mean(se^2) / var(xbar): 1 if unbiased
  double mean_standard_error = 0.0;
  double spread_standard_error = 0.0;       // empirical sd of se over trials
  double mean_reported_uncertainty = 0.0;   // mean of standard_error_uncertainty
  double mean_tau_int = 0.0;
  double spread_tau_int = 0.0;
  double reliable_fraction = 0.0;
};
CoverageStudy coverage_study(std::size_t trials, std::size_t n, double phi, std::uint64_t seed,
                             const std::function<MeanEstimate(std::span<const double>)>& estimator);

}  // namespace suspension::analysis::testing
