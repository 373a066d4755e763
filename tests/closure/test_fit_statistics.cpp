// Statistical properties of the fit, by Monte Carlo (the heavy tests; label no-sanitize):
//   coverage      the reported 95 % bootstrap interval (and the +-1.96 stderr interval)
//                 covers the true c* = 0.77 of Maron-Pierce data in 95 % of 1000 trials,
//                 within 3 binomial standard deviations (+-2.1 %);
//   calibration   the reported stderr equals the trial-to-trial spread of c*;
//   misspecified  noise twice the stated sigma: unscaled intervals under-cover, intervals
//                 scaled by chi2/dof recover;
//   selection     data drawn from each model with 1 % noise are attributed to that model.
// Every trial has its own data seed and bootstrap seed, fixed: the test is deterministic.
#include <gtest/gtest.h>
#include <suspension/closure.hpp>
#include <suspension/fit.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "synthetic.hpp"

namespace {

using namespace suspension::closure;
using suspension::closure::testing::grid;
using suspension::closure::testing::synthetic;

constexpr double kTrueCStar = 0.77;

// 3 standard deviations of a binomial proportion: a correct 95 % interval fails this test
// with probability 0.27 % (and, the seeds being fixed, either always or never).
double binomial_tolerance(double p, int n) { return 3.0 * std::sqrt(p * (1 - p) / n); }

TEST(ClosureFitStatistics, CoverageOfTheReported95PercentInterval) {
  const int trials = 1000;
  const auto mp = make("maron-pierce", kTrueCStar, 2.0);
  const std::vector<double> c = grid(0.05, 0.6);  // the paper's concentrations, 12 points
  FitOptions options;
  options.bootstrap_samples = 500;
  int bootstrap_covers = 0, wald_covers = 0;
  double sum = 0, sum2 = 0, sum_se = 0;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 engine(1000 + t);
    const FitData data = synthetic(*mp, c, 0.04, engine);  // 4 % noise: paper-like error bars
    options.seed = 5000 + static_cast<std::uint64_t>(t);
    const ModelFit fit = fit_model("maron-pierce", data, options);
    ASSERT_TRUE(fit.converged) << t;
    const FitStatistics& s = fit.statistics;
    const double estimate = s.parameter_values[0], se = s.parameter_stderr[0];
    bootstrap_covers += s.ci_low[0] <= kTrueCStar && kTrueCStar <= s.ci_high[0];
    wald_covers += std::fabs(estimate - kTrueCStar) <= 1.959964 * se;
    sum += estimate;
    sum2 += estimate * estimate;
    sum_se += se;
  }
  const double bootstrap = static_cast<double>(bootstrap_covers) / trials;
  const double wald = static_cast<double>(wald_covers) / trials;
  const double mean = sum / trials;
  const double spread = std::sqrt((sum2 - trials * mean * mean) / (trials - 1));
  const double mean_se = sum_se / trials;
  const double tolerance = binomial_tolerance(0.95, trials);  // 0.0207 at n = 1000
  std::printf("[ coverage ] %d trials: bootstrap %.4f, +-1.96 stderr %.4f (0.95 +- %.4f); "
              "mean c* %.5f, spread %.5f, mean stderr %.5f\n",
              trials, bootstrap, wald, tolerance, mean, spread, mean_se);
  EXPECT_NEAR(bootstrap, 0.95, tolerance);
  EXPECT_NEAR(wald, 0.95, tolerance);
  // Calibration: the spread of 1000 estimates is known to 1/sqrt(2 x 999) = 2.2 %; allow
  // 3 of those. The bias must be small against the spread (3 standard errors of the mean).
  EXPECT_NEAR(mean_se / spread, 1.0, 0.067);
  EXPECT_NEAR(mean, kTrueCStar, 3 * spread / std::sqrt(trials));
}

// The noise is twice the stated sigma. Unscaled, the interval is half as wide as it should
// be: coverage P(|z| < 1.96/2) = 0.67. Scaled by chi2/dof (an estimate of the factor with
// 11 dof) coverage is P(|t_11| < 1.96) = 0.924. 500 trials, 3 binomial sigma each.
TEST(ClosureFitStatistics, ScalingByChi2RepairsUnderstatedErrors) {
  const int trials = 500;
  const auto mp = make("maron-pierce", kTrueCStar, 2.0);
  const std::vector<double> c = grid(0.05, 0.6);
  FitOptions unscaled, scaled;
  unscaled.bootstrap_samples = scaled.bootstrap_samples = 200;
  scaled.scale_errors = true;
  int covers_unscaled = 0, covers_scaled = 0;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 engine(20000 + t);
    const FitData data = synthetic(*mp, c, 0.04, engine, 2.0);
    unscaled.seed = scaled.seed = 7000 + static_cast<std::uint64_t>(t);
    const FitStatistics a = fit_model("maron-pierce", data, unscaled).statistics;
    const FitStatistics b = fit_model("maron-pierce", data, scaled).statistics;
    covers_unscaled += a.ci_low[0] <= kTrueCStar && kTrueCStar <= a.ci_high[0];
    covers_scaled += b.ci_low[0] <= kTrueCStar && kTrueCStar <= b.ci_high[0];
  }
  const double p_unscaled = static_cast<double>(covers_unscaled) / trials;
  const double p_scaled = static_cast<double>(covers_scaled) / trials;
  std::printf("[ misspecified ] noise 2 sigma, %d trials: coverage unscaled %.3f (expect 0.67), "
              "scaled %.3f (expect 0.92)\n", trials, p_unscaled, p_scaled);
  EXPECT_NEAR(p_unscaled, 0.67, binomial_tolerance(0.67, trials));
  EXPECT_NEAR(p_scaled, 0.924, binomial_tolerance(0.924, trials));
}

// Model selection: the paper's c = 0.05 ... 0.6 with 1 % noise, 50 data sets per generating
// law (the paper's c* values; eilers at 0.7 so that its c* lies beyond the data), all five
// models fitted (A fixed at 2, 2D); AICc must name the generating law every time. Measured
// with 100 sets each: no miss, smallest AICc margin 86 (mooney over eilers). The models are
// told apart by the steep part near c = 0.6: stopping the data at c = 0.5 takes 0.5 % noise
// for the same result (margin 13 for krieger-dougherty).
TEST(ClosureFitStatistics, SelectsTheGeneratingModel) {
  struct Truth { std::string model; double c_star; };
  const std::vector<Truth> truths{{"einstein", 0.0},          {"mooney", 0.99}, {"maron-pierce", 0.77},
                                  {"krieger-dougherty", 0.67}, {"eilers", 0.7}};
  const std::vector<double> c = grid(0.05, 0.6);
  FitOptions options;
  options.bootstrap_samples = 0;
  for (const Truth& truth : truths) {
    const auto law = make(truth.model, truth.c_star, 2.0);
    int right = 0;
    double smallest_margin = 1e300;
    std::string worst_rival;
    for (int t = 0; t < 50; ++t) {
      std::mt19937_64 engine(30000 + t);
      const FitData data = synthetic(*law, c, 0.01, engine);
      const std::vector<ModelFit> fits = fit_models(data, options);
      right += fits.front().model() == truth.model;
      const double margin = fits[1].statistics.aicc - fits[0].statistics.aicc;
      if (fits.front().model() == truth.model && margin < smallest_margin) {
        smallest_margin = margin;
        worst_rival = fits[1].model();
      }
    }
    std::printf("[ selection ] %-18s chosen %d/50, smallest AICc margin %.1f (over %s)\n",
                truth.model.c_str(), right, smallest_margin, worst_rival.c_str());
    EXPECT_EQ(right, 50) << truth.model;
  }
}

}  // namespace
