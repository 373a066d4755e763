// Ensemble statistics over realizations: hand values, and the separation of within-run
// error and placement spread on simulated campaigns with known components.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <suspension/analysis/ensemble.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;
namespace st = suspension::analysis::testing;

TEST(Ensemble, HandValues) {
  const std::vector<double> v{1, 2, 3, 4}, e{0.5, 0.5, 1.0, 1.0};
  const sa::EnsembleStatistics s = sa::ensemble_statistics(v, e);
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.standard_error, std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_DOUBLE_EQ(s.within_run_rms, std::sqrt(2.5 / 4.0));
  EXPECT_DOUBLE_EQ(s.within_run_error, std::sqrt(2.5) / 4.0);
  EXPECT_DOUBLE_EQ(s.placement_spread, std::sqrt(5.0 / 3.0 - 2.5 / 4.0));
  // Inverse-variance weights 4, 4, 1, 1: mean (4 + 8 + 3 + 4)/10 = 1.9, error 1/sqrt(10).
  const sa::EnsembleStatistics w =
      sa::ensemble_statistics(v, e, sa::EnsembleWeighting::inverse_variance);
  EXPECT_DOUBLE_EQ(w.weighted_mean, 1.9);
  EXPECT_DOUBLE_EQ(w.weighted_standard_error, 1.0 / std::sqrt(10.0));
  // Q = 4 (0.81 + 0.01) + (1.21 + 4.41) = 8.9 with 3 dof.
  EXPECT_NEAR(w.heterogeneity_chi_squared, 8.9, 1e-12);
  // DerSimonian-Laird: tau^2 = (8.9 - 3) / (10 - 34/10) = 5.9 / 6.6.
  EXPECT_NEAR(w.random_effects_variance, 5.9 / 6.6, 1e-12);
}

TEST(Ensemble, SingleRunAndNoErrors) {
  const sa::EnsembleStatistics one = sa::ensemble_statistics(std::vector<double>{2.0});
  EXPECT_EQ(one.count, 1u);
  EXPECT_EQ(one.mean, 2.0);
  EXPECT_TRUE(std::isnan(one.standard_deviation));
  EXPECT_TRUE(std::isnan(one.within_run_error));
  const sa::EnsembleStatistics plain = sa::ensemble_statistics(std::vector<double>{1.0, 3.0});
  EXPECT_DOUBLE_EQ(plain.standard_deviation, std::sqrt(2.0));
  EXPECT_TRUE(std::isnan(plain.placement_spread));
  EXPECT_THROW(sa::ensemble_statistics(std::vector<double>{1.0, 3.0}, {},
                                       sa::EnsembleWeighting::random_effects),
               suspension::Error);
  EXPECT_THROW(sa::ensemble_statistics(std::vector<double>{}), suspension::Error);
  EXPECT_THROW(sa::ensemble_statistics(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0}),
               suspension::Error);
}

namespace {

// A simulated campaign point: `runs` realizations, value = truth + placement + noise with
// placement ~ N(0, sigma_p^2) and noise ~ N(0, se_i^2), se_i known to the estimator.
struct Campaign {
  std::vector<double> values, errors;
};
Campaign simulate(std::size_t runs, double truth, double sigma_p, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.5, 1.5);
  Campaign c;
  for (std::size_t i = 0; i < runs; ++i) {
    const double se = 0.1 * uniform(rng);
    c.values.push_back(truth + sigma_p * normal(rng) + se * normal(rng));
    c.errors.push_back(se);
  }
  return c;
}

}  // namespace

TEST(Ensemble, ComponentsAreSeparated) {
  // 4000 campaigns of 5 runs with sigma_p = 0.3 >> se ~ 0.1: the mean of the
  // method-of-moments placement variance is sigma_p^2 (its sd per campaign is ~0.07, over
  // 4000 ~0.001; tolerance 0.005 allows the rare clamping at 0), the within-run rms is that
  // of se (0.1 * sqrt(13/12)), and the plain mean +- standard_error covers the truth with
  // the t(4) probability 0.626 (not 0.683: five runs), within 3 binomial sigma (0.023).
  std::mt19937_64 rng(71);
  const int trials = 4000;
  double placement_variance = 0.0, within = 0.0;
  int covered = 0, heterogeneous = 0;
  for (int t = 0; t < trials; ++t) {
    const Campaign c = simulate(5, 2.0, 0.3, rng);
    const sa::EnsembleStatistics s = sa::ensemble_statistics(c.values, c.errors);
    placement_variance += s.placement_spread * s.placement_spread;
    within += s.within_run_rms * s.within_run_rms;
    if (std::abs(s.mean - 2.0) <= s.standard_error) ++covered;
    if (s.heterogeneity_p_value < 0.01) ++heterogeneous;
  }
  const double coverage = covered / static_cast<double>(trials);
  std::printf("[ ensemble ] sigma_p = 0.3: <placement^2> = %.4f, <within^2> = %.5f, "
              "coverage %.3f (t4: 0.626), heterogeneity detected %d/%d\n",
              placement_variance / trials, within / trials, coverage, heterogeneous, trials);
  EXPECT_NEAR(placement_variance / trials, 0.09, 0.005);
  EXPECT_NEAR(within / trials, 0.01 * 13.0 / 12.0, 2e-4);
  EXPECT_NEAR(coverage, 0.626, 3.0 * st::binomial_sigma(0.626, trials));
  EXPECT_GT(heterogeneous, trials * 0.8);
}

TEST(Ensemble, WithoutPlacementSpreadTheWeightedMeanIsRight) {
  // sigma_p = 0: Cochran's Q ~ chi^2(4), so p < 0.05 in 5% of campaigns (3 binomial
  // sigma: 0.010); the inverse-variance mean +- its error covers the truth in 68.3% (0.022)
  // and is more precise than the plain mean; random effects falls back towards it.
  std::mt19937_64 rng(72);
  const int trials = 4000;
  int small_p = 0, covered = 0, covered_re = 0;
  double weighted_variance = 0.0, plain_variance = 0.0;
  for (int t = 0; t < trials; ++t) {
    const Campaign c = simulate(5, -1.0, 0.0, rng);
    const sa::EnsembleStatistics w =
        sa::ensemble_statistics(c.values, c.errors, sa::EnsembleWeighting::inverse_variance);
    const sa::EnsembleStatistics re =
        sa::ensemble_statistics(c.values, c.errors, sa::EnsembleWeighting::random_effects);
    if (w.heterogeneity_p_value < 0.05) ++small_p;
    if (std::abs(w.weighted_mean + 1.0) <= w.weighted_standard_error) ++covered;
    if (std::abs(re.weighted_mean + 1.0) <= re.weighted_standard_error) ++covered_re;
    weighted_variance += (w.weighted_mean + 1.0) * (w.weighted_mean + 1.0);
    plain_variance += (w.mean + 1.0) * (w.mean + 1.0);
  }
  const double r = trials;
  std::printf("[ ensemble ] sigma_p = 0: Q p<0.05 in %.3f, IV coverage %.3f, RE coverage %.3f\n",
              small_p / r, covered / r, covered_re / r);
  EXPECT_NEAR(small_p / r, 0.05, 3.0 * st::binomial_sigma(0.05, trials));
  EXPECT_NEAR(covered / r, 0.683, 3.0 * st::binomial_sigma(0.683, trials));
  EXPECT_GT(covered_re / r, 0.683 - 3.0 * st::binomial_sigma(0.683, trials));
  EXPECT_LT(weighted_variance, plain_variance);
}

TEST(Ensemble, ByConcentration) {
  const std::vector<double> c{0.3, 0.0, 0.3, 0.0, 0.15, 0.3 + 1e-12};
  const std::vector<double> v{2.0, 1.0, 2.2, 1.1, 1.5, 2.4};
  const std::vector<double> e{0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  const auto groups = sa::statistics_by_concentration(c, v, e);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].concentration, 0.0);
  EXPECT_EQ(groups[0].runs, (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(groups[1].statistics.count, 1u);
  EXPECT_EQ(groups[2].runs, (std::vector<std::size_t>{0, 2, 5}));
  EXPECT_NEAR(groups[2].statistics.mean, 2.2, 1e-15);
  EXPECT_THROW(sa::statistics_by_concentration(c, std::vector<double>{1.0}), suspension::Error);
  EXPECT_EQ(sa::ensemble_weighting_from_string("random_effects"),
            sa::EnsembleWeighting::random_effects);
  EXPECT_THROW(sa::ensemble_weighting_from_string("median"), suspension::Error);
}
