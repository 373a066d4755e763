// Flyvbjerg-Petersen blocking: exact small cases, white noise, and coverage of the error
// bars over many AR(1) realizations with known variance of the mean.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <suspension/analysis/blocking.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;
namespace st = suspension::analysis::testing;

TEST(Blocking, LevelsOfASmallSeriesByHand) {
  // 1..8: level 1 = {1.5, 3.5, 5.5, 7.5}, level 2 = {2.5, 6.5}.
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8};
  const sa::BlockingResult r = sa::blocking_analysis(x);
  ASSERT_EQ(r.levels.size(), 3u);
  EXPECT_DOUBLE_EQ(r.estimate.mean, 4.5);
  EXPECT_DOUBLE_EQ(r.estimate.variance, 6.0);  // sum (i - 4.5)^2 / 7 = 42/7
  // level 0: c0 = 42/8, se = sqrt(c0/7); gamma = sum_{i<7} d_i d_{i+1} / 8 with
  // d = -3.5..3.5: (8.75 + 3.75 + 0.75 - 0.25 + 0.75 + 3.75 + 8.75)/8 = 26.25/8.
  EXPECT_DOUBLE_EQ(r.levels[0].variance, 42.0 / 8.0);
  EXPECT_DOUBLE_EQ(r.levels[0].lag1_autocovariance, 26.25 / 8.0);
  EXPECT_DOUBLE_EQ(r.levels[0].standard_error, std::sqrt(42.0 / 8.0 / 7.0));
  EXPECT_DOUBLE_EQ(r.levels[0].standard_error_uncertainty,
                   std::sqrt(42.0 / 8.0 / 7.0) / std::sqrt(14.0));
  // level 1: deviations -3, -1, 1, 3: c0 = 20/4 = 5, gamma = (3 - 1 + 3)/4 = 5/4.
  EXPECT_EQ(r.levels[1].block_size, 2u);
  EXPECT_EQ(r.levels[1].blocks, 4u);
  EXPECT_DOUBLE_EQ(r.levels[1].variance, 5.0);
  EXPECT_DOUBLE_EQ(r.levels[1].lag1_autocovariance, 5.0 / 4.0);
  // level 2: {2.5, 6.5}: c0 = 4, se = sqrt(4/1) = 2.
  EXPECT_EQ(r.levels[2].blocks, 2u);
  EXPECT_DOUBLE_EQ(r.levels[2].standard_error, 2.0);
}

TEST(Blocking, OddLengthsDropOneSamplePerLevel) {
  // 7 samples: level 1 pairs (1,2),(3,4),(5,6) and drops 7; level 2 has 1 block -> stops.
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7};
  const sa::BlockingResult r = sa::blocking_analysis(x);
  ASSERT_EQ(r.levels.size(), 2u);
  EXPECT_EQ(r.levels[1].blocks, 3u);
  EXPECT_DOUBLE_EQ(r.levels[1].variance, 8.0 / 3.0);  // {1.5, 3.5, 5.5}
  EXPECT_DOUBLE_EQ(r.estimate.mean, 4.0);             // the mean uses every sample
}

TEST(Blocking, ConstantSeriesHasZeroError) {
  const std::vector<double> x(1000, 3.25);
  const sa::MeanEstimate e = sa::blocking_analysis(x).estimate;
  EXPECT_DOUBLE_EQ(e.mean, 3.25);
  EXPECT_EQ(e.standard_error, 0.0);
  EXPECT_EQ(e.tau_int, 0.5);
  EXPECT_EQ(e.effective_samples, 1000.0);
}

TEST(Blocking, BadInputThrows) {
  EXPECT_THROW(sa::blocking_analysis(std::vector<double>{1.0}), suspension::Error);
  EXPECT_THROW(sa::blocking_analysis(std::vector<double>{1.0, std::nan(""), 2.0}),
               suspension::Error);
  sa::BlockingOptions bad;
  bad.significance = 1.5;
  EXPECT_THROW(sa::blocking_analysis(std::vector<double>{1, 2, 3}, bad), suspension::Error);
}

TEST(Blocking, WhiteNoiseRecoversSigmaOverRootN) {
  // One long realization: se = sigma/sqrt(n) within 3 of its own reported uncertainties,
  // tau_int = 1/2 within the same relative tolerance (se^2 ~ tau).
  std::mt19937_64 rng(11);
  const std::size_t n = 1 << 16;
  const double sigma = 2.0;
  const std::vector<double> x = st::ar1_series(n, 0.0, sigma, rng, 5.0);
  for (auto rule : {sa::BlockingRule::jonsson, sa::BlockingRule::optimal_block_size,
                    sa::BlockingRule::conservative}) {
    sa::BlockingOptions options;
    options.rule = rule;
    const sa::MeanEstimate e = sa::blocking_analysis(x, options).estimate;
    const double expected = sigma / std::sqrt(static_cast<double>(n));
    EXPECT_NEAR(e.standard_error, expected, 3.0 * e.standard_error_uncertainty);
    EXPECT_NEAR(e.tau_int, 0.5, 0.5 * 6.0 * e.standard_error_uncertainty / e.standard_error);
    EXPECT_NEAR(e.mean, 5.0, 4.0 * expected);
    EXPECT_TRUE(e.reliable);
  }
}

TEST(Blocking, WhiteNoiseJonssonStopsAtTheRawData) {
  // Jonsson's test at alpha = 0.01 keeps level 0 for uncorrelated data in ~99% of cases.
  std::mt19937_64 rng(12);
  int at_zero = 0;
  const int trials = 200;
  sa::BlockingOptions options;
  options.rule = sa::BlockingRule::jonsson;
  for (int t = 0; t < trials; ++t)
    if (sa::blocking_analysis(st::ar1_series(4096, 0.0, 1.0, rng), options).chosen_level == 0)
      ++at_zero;
  // Binomial(200, 0.99): P(<= 193) < 1e-3.
  EXPECT_GE(at_zero, 194);
}

// Coverage of x +- se and x +- 2 se over 1000 AR(1) realizations with the true mean 0.
// Tolerance: 3 binomial sigma (0.044 at 1 sigma, 0.020 at 2 sigma for 1000 trials) around
// the normal values 0.683 and 0.954.  The estimated se has ~5-10% noise and a known
// small downward bias of blocking (the remaining correlation between blocks), which costs
// ~0.01-0.02 of coverage; this fits inside the tolerance, an uncorrected error (se of
// uncorrelated samples: coverage 0.25 at phi = 0.9) does not.
struct CoverageCase {
  double phi;
  std::size_t n;
};
class BlockingCoverage : public ::testing::TestWithParam<CoverageCase> {};

TEST_P(BlockingCoverage, ErrorBarsCoverTheTrueMean) {
  const auto [phi, n] = GetParam();
  const std::size_t trials = 1000;
  const st::CoverageStudy s = st::coverage_study(
      trials, n, phi, 1000 + static_cast<std::uint64_t>(phi * 100),
      [](std::span<const double> x) { return sa::blocking_analysis(x).estimate; });
  const double p1 = st::normal_coverage(1.0), p2 = st::normal_coverage(2.0);
  std::printf("[ blocking ] phi=%.2f n=%zu: coverage %.3f (1 sigma), %.3f (2 sigma); "
              "<se^2>/var = %.3f; se spread %.3g vs reported %.3g; tau %.2f (true %.2f)\n",
              phi, n, s.within_one_sigma, s.within_two_sigma, s.mean_variance_ratio,
              s.spread_standard_error, s.mean_reported_uncertainty, s.mean_tau_int,
              st::ar1_tau_int(phi));
  EXPECT_NEAR(s.within_one_sigma, p1, 3.0 * st::binomial_sigma(p1, trials));
  EXPECT_NEAR(s.within_two_sigma, p2, 3.0 * st::binomial_sigma(p2, trials));
  // Mean of se^2 against the exact variance of the mean: blocking's residual bias is
  // below 6% at these lengths (measured 2-5%); the statistical error of the ratio is ~0.5%.
  EXPECT_NEAR(s.mean_variance_ratio, 1.0, 0.06);
  // The reported uncertainty of se matches the spread of se over realizations (25%).
  EXPECT_NEAR(s.mean_reported_uncertainty / s.spread_standard_error, 1.0, 0.25);
  EXPECT_GT(s.reliable_fraction, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Ar1, BlockingCoverage,
                         ::testing::Values(CoverageCase{0.0, 4096}, CoverageCase{0.5, 16384},
                                           CoverageCase{0.9, 16384}));

TEST(Blocking, ShortSeriesOfASlowProcessIsFlaggedUnreliable) {
  // tau_int = 99.5 with n = 2048: no plateau with >= 16 blocks of uncorrelated means.
  std::mt19937_64 rng(13);
  const sa::MeanEstimate e = sa::blocking_analysis(st::ar1_series(2048, 0.99, 1.0, rng)).estimate;
  EXPECT_FALSE(e.reliable);
}
