// Online accumulators: the logarithmic blocking accumulator against the batch analysis,
// and the running series' cadence, steady-state handling and adaptive-stop criterion.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <suspension/analysis/blocking.hpp>
#include <suspension/analysis/running_estimate.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;
namespace st = suspension::analysis::testing;

TEST(LogBlocking, EqualsBatchBlockingOnEveryPrefixLength) {
  // Same levels (to rounding: the accumulator works on shifted running sums) and the same
  // chosen level for lengths of every parity pattern, offset mean 100 to test the shift.
  std::mt19937_64 rng(91);
  const std::vector<double> x = st::ar1_series(5000, 0.8, 0.01, rng, 100.0);
  sa::LogBlockingAccumulator accumulator;
  for (std::size_t i = 0; i < x.size(); ++i) {
    accumulator.add(x[i]);
    const std::size_t n = i + 1;
    if (n < 2 || (n % 97 != 0 && n != 4096 && n != 5000)) continue;
    const sa::BlockingResult online = accumulator.result();
    const sa::BlockingResult batch = sa::blocking_analysis(std::span<const double>(x).first(n));
    ASSERT_EQ(online.levels.size(), batch.levels.size()) << n;
    for (std::size_t k = 0; k < batch.levels.size(); ++k) {
      EXPECT_EQ(online.levels[k].blocks, batch.levels[k].blocks);
      EXPECT_NEAR(online.levels[k].variance, batch.levels[k].variance,
                  1e-8 * batch.levels[k].variance + 1e-18);
      EXPECT_NEAR(online.levels[k].lag1_autocovariance, batch.levels[k].lag1_autocovariance,
                  1e-8 * batch.levels[k].variance + 1e-18);
    }
    EXPECT_EQ(online.chosen_level, batch.chosen_level) << n;
    EXPECT_NEAR(online.estimate.mean, batch.estimate.mean, 1e-12);
    EXPECT_NEAR(online.estimate.standard_error, batch.estimate.standard_error,
                1e-7 * batch.estimate.standard_error);
  }
  EXPECT_EQ(accumulator.count(), 5000u);
  EXPECT_THROW(accumulator.add(std::nan("")), suspension::Error);
}

TEST(RunningSeries, RecomputesOnItsCadence) {
  sa::RunningOptions options;
  options.recompute_interval = 100;
  options.recompute_growth = 0.5;
  sa::RunningSeries running(options);
  std::mt19937_64 rng(92);
  const std::vector<double> x = st::ar1_series(2000, 0.5, 1.0, rng, 3.0);
  std::vector<std::size_t> analysed_at;
  for (double v : x) {
    running.add(v);
    if (running.analysis_due()) analysed_at.push_back(running.estimate().samples);
  }
  // First analysis at 32 samples, then at +max(100, 50% of the last size).
  const std::vector<std::size_t> expected{32, 132, 232, 348, 522, 783, 1174, 1761};
  EXPECT_EQ(analysed_at, expected);
  EXPECT_NEAR(running.running_mean(), sa::blocking_analysis(x).estimate.mean, 1e-12);
  EXPECT_EQ(running.last_estimate().samples, 1761u);
}

TEST(RunningSeries, DiscardsTheTransientAndStopsAtTheTarget) {
  // v(t) = 1 + 2 exp(-t/500) + AR(1) noise: the adaptive stop fires with the transient
  // discarded, the steady mean within 3 errors of the truth, and its relative error at
  // most the target.
  std::mt19937_64 rng(93);
  const std::size_t n = 60000;
  std::vector<double> x = st::ar1_series(n, 0.9, 0.05, rng, 1.0);
  for (std::size_t i = 0; i < n; ++i) x[i] += 2.0 * std::exp(-static_cast<double>(i) / 500.0);
  sa::RunningSeries running;
  const double target = 1e-3;
  std::size_t stopped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    running.add(x[i]);
    if (running.reached_relative_error(target)) {
      stopped = i + 1;
      break;
    }
  }
  ASSERT_GT(stopped, 0u) << "never reached the target";
  const sa::RunningEstimate& e = running.last_estimate();
  std::printf("[ running ] stopped at %zu samples, steady from %zu, mean %.5f +- %.5f\n", stopped,
              e.steady_start, e.steady.mean, e.steady.standard_error);
  // The transient left in the averaged part biases the mean by less than half its error
  // (the detector's bias guard aims at a quarter).
  double bias = 0.0;
  for (std::size_t i = e.steady_start; i < e.samples; ++i)
    bias += 2.0 * std::exp(-static_cast<double>(i) / 500.0);
  bias /= static_cast<double>(e.samples - e.steady_start);
  EXPECT_LT(bias, 0.5 * e.steady.standard_error);
  EXPECT_GT(e.steady_start, 3u * 500u);
  EXPECT_LE(e.relative_error, target);
  EXPECT_NEAR(e.steady.mean, 1.0, 3.0 * e.steady.standard_error);
  // The full-series analysis at the same length agrees with the cached one.
  const sa::RunningEstimate fresh = running.analyse();
  EXPECT_EQ(fresh.steady_start, e.steady_start);
  EXPECT_DOUBLE_EQ(fresh.steady.standard_error, e.steady.standard_error);
}

TEST(RunningSeries, ShortSeriesAndBadInput) {
  sa::RunningSeries running;
  EXPECT_FALSE(running.last_estimate().valid());
  for (int i = 0; i < 20; ++i) running.add(1.0 + 0.1 * i);
  EXPECT_FALSE(running.analysis_due());
  EXPECT_FALSE(running.reached_relative_error(0.5));
  EXPECT_THROW(running.add(INFINITY), suspension::Error);
  EXPECT_THROW(running.reached_relative_error(0.0), suspension::Error);
  sa::RunningOptions bad;
  bad.recompute_interval = 0;
  EXPECT_THROW(sa::RunningSeries{bad}, suspension::Error);
}
