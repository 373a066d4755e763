// Sokal's windowed integrated autocorrelation time: the FFT autocovariance against the
// direct sum, tau_int of AR(1) processes, and coverage of the resulting error bars.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <suspension/analysis/autocorrelation.hpp>
#include <suspension/analysis/blocking.hpp>
#include <suspension/analysis/estimate.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;
namespace st = suspension::analysis::testing;

TEST(Autocorrelation, FftEqualsDirectSum) {
  // Every length class of the packed real FFT (odd, even, power of two, 1..3).
  std::mt19937_64 rng(21);
  for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 17u, 64u, 255u, 1000u}) {
    const std::vector<double> x = st::ar1_series(n, 0.7, 1.0, rng, 3.0);
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(n);
    const std::vector<double> c = sa::autocovariance(x, n);
    ASSERT_EQ(c.size(), n);
    for (std::size_t t = 0; t < n; ++t) {
      double direct = 0.0;
      for (std::size_t i = 0; i + t < n; ++i) direct += (x[i] - mean) * (x[i + t] - mean);
      direct /= static_cast<double>(n);
      EXPECT_NEAR(c[t], direct, 1e-13) << "n = " << n << ", t = " << t;
    }
  }
}

TEST(Autocorrelation, NormalisedAndConstantSeries) {
  std::mt19937_64 rng(22);
  const std::vector<double> rho = sa::autocorrelation(st::ar1_series(500, 0.5, 1.0, rng), 10);
  EXPECT_DOUBLE_EQ(rho[0], 1.0);
  const std::vector<double> flat = sa::autocorrelation(std::vector<double>(50, 2.0), 5);
  EXPECT_EQ(flat[0], 1.0);
  EXPECT_EQ(flat[3], 0.0);
  const sa::MeanEstimate e = sa::autocorrelation_analysis(std::vector<double>(50, 2.0)).estimate;
  EXPECT_EQ(e.standard_error, 0.0);
  EXPECT_EQ(e.mean, 2.0);
}

TEST(Autocorrelation, Ar1AutocorrelationIsGeometric) {
  // rho(t) = phi^t; with n = 2^18 the estimate's noise is ~ sqrt((1+phi^2)/(1-phi^2) / n)
  // ~ 0.006 at phi = 0.8: tolerance 0.03 (5 sigma) for t <= 10.
  std::mt19937_64 rng(23);
  const std::vector<double> rho = sa::autocorrelation(st::ar1_series(1 << 18, 0.8, 1.0, rng), 10);
  for (std::size_t t = 0; t <= 10; ++t)
    EXPECT_NEAR(rho[t], std::pow(0.8, static_cast<double>(t)), 0.03) << t;
}

TEST(Autocorrelation, TauIntOfAr1WithinItsReportedError) {
  // tau_int = (1 + phi)/(2 (1 - phi)); the estimate within 3 of its reported sigma plus
  // the window's truncation bias (rho beyond M = 5 tau: phi^M/(1-phi), < 1% here).
  std::mt19937_64 rng(24);
  for (double phi : {0.0, 0.5, 0.9, 0.98}) {
    const sa::AutocorrelationResult r =
        sa::autocorrelation_analysis(st::ar1_series(1 << 17, phi, 1.0, rng));
    const double expected = st::ar1_tau_int(phi);
    EXPECT_NEAR(r.estimate.tau_int, expected, 3.0 * r.tau_int_uncertainty + 0.01 * expected)
        << "phi = " << phi;
    EXPECT_GE(static_cast<double>(r.window), 5.0 * r.estimate.tau_int);
    EXPECT_TRUE(r.estimate.reliable);
    EXPECT_NEAR(r.estimate.effective_samples, (1 << 17) / (2.0 * r.estimate.tau_int), 1e-6);
  }
}

TEST(Autocorrelation, WhiteNoiseRecoversSigmaOverRootN) {
  std::mt19937_64 rng(25);
  const std::size_t n = 1 << 16;
  const sa::MeanEstimate e =
      sa::autocorrelation_analysis(st::ar1_series(n, 0.0, 3.0, rng, -1.0)).estimate;
  EXPECT_NEAR(e.standard_error, 3.0 / std::sqrt(static_cast<double>(n)),
              3.0 * e.standard_error_uncertainty);
  EXPECT_NEAR(e.tau_int, 0.5, 0.05);
}

TEST(Autocorrelation, TooShortForItsTauIsUnreliable) {
  // n = 1000 < 50 tau_int = 50 * 99.5.
  std::mt19937_64 rng(26);
  EXPECT_FALSE(sa::autocorrelation_analysis(st::ar1_series(1000, 0.99, 1.0, rng)).estimate.reliable);
}

TEST(Autocorrelation, BadInputThrows) {
  EXPECT_THROW(sa::autocorrelation_analysis(std::vector<double>{1.0}), suspension::Error);
  sa::AutocorrelationOptions bad;
  bad.window_factor = 0.0;
  EXPECT_THROW(sa::autocorrelation_analysis(std::vector<double>{1, 2, 3}, bad), suspension::Error);
  EXPECT_THROW(sa::autocovariance(std::vector<double>{}, 3), suspension::Error);
}

// Coverage over 1000 realizations, as for blocking (test_blocking.cpp for the tolerance
// reasoning).  Sokal's estimator has no systematic bias on AR(1) beyond the window
// truncation, so the variance ratio is held to 3%.
class SokalCoverage : public ::testing::TestWithParam<double> {};

TEST_P(SokalCoverage, ErrorBarsCoverTheTrueMean) {
  const double phi = GetParam();
  const std::size_t trials = 1000, n = 8192;
  const st::CoverageStudy s = st::coverage_study(
      trials, n, phi, 2000 + static_cast<std::uint64_t>(phi * 100),
      [](std::span<const double> x) { return sa::autocorrelation_analysis(x).estimate; });
  const double p1 = st::normal_coverage(1.0), p2 = st::normal_coverage(2.0);
  std::printf("[ sokal ] phi=%.2f n=%zu: coverage %.3f (1 sigma), %.3f (2 sigma); "
              "<se^2>/var = %.3f; se spread %.3g vs reported %.3g; tau %.2f +- %.2f (true %.2f)\n",
              phi, n, s.within_one_sigma, s.within_two_sigma, s.mean_variance_ratio,
              s.spread_standard_error, s.mean_reported_uncertainty, s.mean_tau_int,
              s.spread_tau_int, st::ar1_tau_int(phi));
  EXPECT_NEAR(s.within_one_sigma, p1, 3.0 * st::binomial_sigma(p1, trials));
  EXPECT_NEAR(s.within_two_sigma, p2, 3.0 * st::binomial_sigma(p2, trials));
  EXPECT_NEAR(s.mean_variance_ratio, 1.0, 0.03);
  EXPECT_NEAR(s.mean_tau_int / st::ar1_tau_int(phi), 1.0, 0.03);
  EXPECT_NEAR(s.mean_reported_uncertainty / s.spread_standard_error, 1.0, 0.25);
}

INSTANTIATE_TEST_SUITE_P(Ar1, SokalCoverage, ::testing::Values(0.0, 0.5, 0.9));

TEST(EstimateMean, DispatchesAndNamesMethods) {
  std::mt19937_64 rng(27);
  const std::vector<double> x = st::ar1_series(4096, 0.5, 1.0, rng);
  EXPECT_EQ(sa::estimate_mean(x, sa::ErrorMethod::blocking).standard_error,
            sa::blocking_analysis(x).estimate.standard_error);
  EXPECT_EQ(sa::estimate_mean(x, sa::ErrorMethod::autocorrelation).standard_error,
            sa::autocorrelation_analysis(x).estimate.standard_error);
  EXPECT_EQ(sa::error_method_from_string("autocorrelation"), sa::ErrorMethod::autocorrelation);
  EXPECT_STREQ(sa::to_string(sa::ErrorMethod::blocking), "blocking");
  EXPECT_THROW(sa::error_method_from_string("jackknife"), suspension::Error);
}
