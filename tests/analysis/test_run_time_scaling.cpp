// Error against run time: the power law of the standard error with averaging time.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <suspension/analysis/run_time_scaling.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;
namespace st = suspension::analysis::testing;

TEST(PowerLaw, ExactLawIsRecovered) {
  std::vector<double> t, e, s;
  for (double x : {1.0, 4.0, 16.0, 64.0}) {
    t.push_back(x);
    e.push_back(0.3 * std::pow(x, -0.7));
    s.push_back(0.1);
  }
  const sa::PowerLawFit fit = sa::fit_power_law(t, e, s);
  EXPECT_NEAR(fit.exponent, 0.7, 1e-12);
  EXPECT_NEAR(fit.prefactor, 0.3, 1e-12);
  EXPECT_NEAR(fit.reduced_chi_squared, 0.0, 1e-12);
  // Two equally weighted points each sigma 0.1 over 4 decades of e-folds... exact formula:
  // var(slope) = sum w / det.
  EXPECT_GT(fit.exponent_stderr, 0.0);
  EXPECT_NEAR(fit.time_for_error(0.3 * std::pow(10.0, -0.7)), 10.0, 1e-9);
  EXPECT_THROW(sa::fit_power_law(std::vector<double>{1.0}, std::vector<double>{1.0},
                                 std::vector<double>{0.1}),
               suspension::Error);
}

TEST(RunTime, TableColumns) {
  std::mt19937_64 rng(81);
  const std::vector<double> x = st::ar1_series(1 << 14, 0.5, 1.0, rng, 2.0);
  const sa::RunTimeTable table = sa::error_against_run_time(x, 0.25, 1e-3);
  ASSERT_EQ(table.rows.size(), 5u);
  const double fractions[] = {1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 1.0};
  for (std::size_t i = 0; i < 5; ++i) {
    const sa::RunTimeRow& row = table.rows[i];
    EXPECT_DOUBLE_EQ(row.fraction, fractions[i]);
    EXPECT_EQ(row.samples, static_cast<std::size_t>(fractions[i] * (1 << 14)));
    EXPECT_DOUBLE_EQ(row.simulated_time, 0.25 * static_cast<double>(row.samples));
    EXPECT_DOUBLE_EQ(row.wall_seconds, 1e-3 * static_cast<double>(row.samples));
    EXPECT_EQ(row.estimate.samples, row.samples);
    EXPECT_DOUBLE_EQ(row.relative_error, row.estimate.standard_error / std::abs(row.estimate.mean));
  }
  EXPECT_EQ(table.fit.points, 5u);
  const double custom[] = {0.5, 1.0};
  EXPECT_EQ(sa::error_against_run_time(x, 1.0, 1.0, custom).rows.size(), 2u);
  const double bad[] = {0.5, 0.25};
  EXPECT_THROW(sa::error_against_run_time(x, 1.0, 1.0, bad), suspension::Error);
  EXPECT_THROW(sa::error_against_run_time(x, 1.0, 0.0), suspension::Error);
}

TEST(RunTime, ErrorFallsAsInverseSquareRoot) {
  // 60 stationary AR(1) series (tau_int = 9.5, n = 2^16): the mean fitted exponent is 1/2
  // within 0.05 (measured scatter of one fit ~0.08, so the mean's error is ~0.01, and the
  // blocking bias of the shortest prefix tilts p by < 0.02); the reported exponent_stderr
  // is the right order (between 0.5x and 2x the scatter: nested prefixes are correlated,
  // which the fit ignores).
  std::mt19937_64 rng(82);
  const int trials = 60;
  double sum = 0.0, squares = 0.0, reported = 0.0;
  for (int t = 0; t < trials; ++t) {
    const std::vector<double> x = st::ar1_series(1 << 16, 0.9, 1.0, rng);
    const sa::RunTimeTable table = sa::error_against_run_time(x, 1.0, 2e-3);
    sum += table.fit.exponent;
    squares += table.fit.exponent * table.fit.exponent;
    reported += table.fit.exponent_stderr;
  }
  const double mean = sum / trials;
  const double scatter = std::sqrt(squares / trials - mean * mean);
  std::printf("[ run time ] exponent %.3f (scatter %.3f, reported %.3f)\n", mean, scatter,
              reported / trials);
  EXPECT_NEAR(mean, 0.5, 0.05);
  EXPECT_GT(reported / trials, 0.5 * scatter);
  EXPECT_LT(reported / trials, 2.0 * scatter);
}
