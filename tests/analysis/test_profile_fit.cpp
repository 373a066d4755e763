// Profile-curvature viscosity: weighted fits of synthetic Poiseuille profiles with noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <suspension/analysis/distributions.hpp>
#include <suspension/analysis/profile_fit.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;

namespace {

// Bins across a channel [2, 12] (walls not at 0, to exercise the centring), a
// Poiseuille profile for mu, rho, g plus optional slip velocity, Gaussian noise of
// per-bin sigma that grows towards the centre (as thermal noise of a bin mean would not,
// but unequal weights are the point).
struct Profile {
  std::vector<double> y, v, se;
};
constexpr double lower_wall = 2.0, upper_wall = 12.0, rho = 1.2, g = 0.05, mu = 0.8;

Profile make_profile(std::size_t bins, double noise, double slip_velocity, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Profile p;
  for (std::size_t i = 0; i < bins; ++i) {
    const double y = lower_wall + (upper_wall - lower_wall) * (static_cast<double>(i) + 0.5) / static_cast<double>(bins);
    const double sigma = noise * (1.0 + static_cast<double>(i % 3));
    p.y.push_back(y);
    p.v.push_back(rho * g / (2.0 * mu) * (y - lower_wall) * (upper_wall - y) + slip_velocity + sigma * normal(rng));
    p.se.push_back(sigma);
  }
  return p;
}

}  // namespace

TEST(ProfileFit, ExactParabolaIsRecovered) {
  std::mt19937_64 rng(61);
  const Profile p = make_profile(20, 1e-9, 0.0, rng);
  const sa::QuadraticProfileFit fit = sa::fit_quadratic_profile(p.y, p.v, p.se, rho, g);
  EXPECT_NEAR(fit.viscosity.value, mu, 1e-7);
  EXPECT_NEAR(fit.coefficients[2], -rho * g / (2.0 * mu), 1e-10);
  EXPECT_NEAR(fit.zero_crossings[0], lower_wall, 1e-6);
  EXPECT_NEAR(fit.zero_crossings[1], upper_wall, 1e-6);
  const sa::SlipLengths slip = sa::slip_lengths(fit, lower_wall, upper_wall);
  EXPECT_NEAR(slip.lower.value, 0.0, 1e-6);
  EXPECT_NEAR(slip.upper.value, 0.0, 1e-6);
  const sa::PoiseuilleProfileFit noslip =
      sa::fit_poiseuille_profile(p.y, p.v, p.se, rho, g, lower_wall, upper_wall);
  EXPECT_NEAR(noslip.viscosity.value, mu, 1e-7);
}

TEST(ProfileFit, ErrorsAndChiSquaredAreCalibrated) {
  // 400 noisy profiles: the viscosity's pull (fit - true)/se has unit spread (within 10%:
  // the sd of a sample sd over 400 draws is 3.5%, plus the delta method's nonlinearity),
  // chi^2/dof averages to 1 (its spread per fit is sqrt(2/dof) = 0.27; over 400, 0.014 --
  // tolerance 0.05), and the p-values are uniform (fraction below 0.1 within 0.1 +- 0.045).
  std::mt19937_64 rng(62);
  const int trials = 400;
  const std::size_t bins = 30;
  double pull_sum = 0, pull_squares = 0, chi = 0, noslip_pull_squares = 0;
  int small_p = 0;
  for (int t = 0; t < trials; ++t) {
    const Profile p = make_profile(bins, 2e-3, 0.0, rng);
    const sa::QuadraticProfileFit fit = sa::fit_quadratic_profile(p.y, p.v, p.se, rho, g);
    const double pull = (fit.viscosity.value - mu) / fit.viscosity.standard_error;
    pull_sum += pull;
    pull_squares += pull * pull;
    chi += fit.reduced_chi_squared;
    if (fit.p_value < 0.1) ++small_p;
    EXPECT_EQ(fit.degrees_of_freedom, bins - 3);
    const sa::PoiseuilleProfileFit noslip =
        sa::fit_poiseuille_profile(p.y, p.v, p.se, rho, g, lower_wall, upper_wall);
    const double q = (noslip.viscosity.value - mu) / noslip.viscosity.standard_error;
    noslip_pull_squares += q * q;
  }
  const double pull_mean = pull_sum / trials;
  const double pull_sd = std::sqrt(pull_squares / trials - pull_mean * pull_mean);
  std::printf("[ profile ] pull mean %.3f sd %.3f; no-slip pull rms %.3f; <chi2/dof> %.3f; "
              "p<0.1 in %d/%d\n",
              pull_mean, pull_sd, std::sqrt(noslip_pull_squares / trials), chi / trials, small_p,
              trials);
  EXPECT_NEAR(pull_mean, 0.0, 0.2);
  EXPECT_NEAR(pull_sd, 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(noslip_pull_squares / trials), 1.0, 0.1);
  EXPECT_NEAR(chi / trials, 1.0, 0.05);
  EXPECT_NEAR(small_p / static_cast<double>(trials), 0.1,
              3.0 * suspension::analysis::testing::binomial_sigma(0.1, trials));
}

TEST(ProfileFit, SlipIsMeasuredAndTheNoSlipFitRejectsIt) {
  // A uniform slip velocity u_s adds to the parabola: slip length b = u_s / |v'(wall)| with
  // |v'(wall)| = rho g (upper_wall - lower_wall) / (2 mu).  The no-slip Poiseuille fit cannot follow it:
  // its chi^2/dof is far above 1 and its p-value tiny (the parabolicity test).
  std::mt19937_64 rng(63);
  const double slip_velocity = 0.01;
  const Profile p = make_profile(40, 2e-4, slip_velocity, rng);
  const sa::QuadraticProfileFit fit = sa::fit_quadratic_profile(p.y, p.v, p.se, rho, g);
  const double expected_b = slip_velocity / (rho * g * (upper_wall - lower_wall) / (2.0 * mu));
  const sa::SlipLengths slip = sa::slip_lengths(fit, lower_wall, upper_wall);
  EXPECT_NEAR(slip.lower.value, expected_b, 4.0 * slip.lower.standard_error);
  EXPECT_NEAR(slip.upper.value, expected_b, 4.0 * slip.upper.standard_error);
  EXPECT_GT(slip.lower.value, 0.0);
  EXPECT_LT(slip.lower.standard_error, 0.2 * expected_b);
  EXPECT_NEAR(fit.viscosity.value, mu, 4.0 * fit.viscosity.standard_error);
  EXPECT_LT(fit.p_value, 1.0);
  const sa::PoiseuilleProfileFit noslip = sa::fit_poiseuille_profile(p.y, p.v, p.se, rho, g, lower_wall, upper_wall);
  EXPECT_GT(noslip.reduced_chi_squared, 10.0);
  EXPECT_LT(noslip.p_value, 1e-6);
  EXPECT_GT(noslip.viscosity_stderr_scaled, 3.0 * noslip.viscosity.standard_error);
}

TEST(ProfileFit, NonParabolicProfileFailsTheChiSquaredTest) {
  // A plug-like profile (quartic) with small noise: chi^2/dof >> 1.
  std::vector<double> y, v, se;
  for (int i = 0; i < 30; ++i) {
    const double u = -1.0 + (i + 0.5) / 15.0;
    y.push_back(u);
    v.push_back(1.0 - u * u * u * u);
    se.push_back(1e-3);
  }
  const sa::QuadraticProfileFit fit = sa::fit_quadratic_profile(y, v, se, 1.0, 1.0);
  EXPECT_GT(fit.reduced_chi_squared, 100.0);
  EXPECT_LT(fit.p_value, 1e-10);
  EXPECT_GT(fit.viscosity_stderr_scaled, 10.0 * fit.viscosity.standard_error);
}

TEST(ProfileFit, BinStatisticsFromTimeSeries) {
  // 3 bins, 4096 samples each, independent AR(1) series with means 1, 2, 3.
  std::mt19937_64 rng(64);
  const std::size_t rows = 4096, bins = 3;
  std::vector<std::vector<double>> columns;
  for (std::size_t b = 0; b < bins; ++b)
    columns.push_back(suspension::analysis::testing::ar1_series(rows, 0.5, 1.0, rng,
                                                                1.0 + static_cast<double>(b)));
  std::vector<double> samples(rows * bins);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t b = 0; b < bins; ++b) samples[r * bins + b] = columns[b][r];
  const sa::BinnedProfileStatistics s = sa::binned_profile_statistics(samples, bins);
  const double true_se = std::sqrt(suspension::analysis::testing::ar1_variance_of_mean(rows, 0.5, 1.0));
  for (std::size_t b = 0; b < bins; ++b) {
    EXPECT_NEAR(s.mean[b], 1.0 + static_cast<double>(b), 4.0 * true_se);
    EXPECT_NEAR(s.standard_error[b], true_se, 0.3 * true_se);
  }
  EXPECT_THROW(sa::binned_profile_statistics(samples, 5), suspension::Error);
  EXPECT_DOUBLE_EQ(sa::bin_standard_error(4.0, 100.0, 4.0), 0.4);
}

TEST(ProfileFit, BadInputThrows) {
  const std::vector<double> y{0, 1, 2, 3}, v{0, 1, 1, 0}, se{1, 1, 0, 1}, ok{1, 1, 1, 1};
  EXPECT_THROW(sa::fit_quadratic_profile(y, v, se, 1.0, 1.0), suspension::Error);  // se = 0
  EXPECT_THROW(sa::fit_quadratic_profile(y, v, std::vector<double>{1, 1, 1}, 1.0, 1.0),
               suspension::Error);
  EXPECT_THROW(sa::fit_quadratic_profile(std::vector<double>{0, 1, 2}, std::vector<double>{0, 1, 0},
                                         std::vector<double>{1, 1, 1}, 1.0, 1.0),
               suspension::Error);  // 3 bins
  EXPECT_THROW(sa::fit_quadratic_profile(y, v, ok, -1.0, 1.0), suspension::Error);
  EXPECT_THROW(sa::fit_poiseuille_profile(y, v, ok, 1.0, 1.0, 3.0, 0.0), suspension::Error);
}

TEST(ProfileFit, MeanSlipLengthGivesEquationFiveFromTheCurvature) {
  // The mean of the two walls' slip lengths, with one error for the mean (the walls' b are
  // correlated through the fit): over 400 noisy profiles with slip velocity u_s its pull has
  // unit spread (within 10 %, as above), and for each exact profile the channel mean of the
  // parabola is rho g L^2 (1 + 6 b / L) / (12 mu) to round-off, the relation the run driver
  // states for eq. (5) against the curvature.
  std::mt19937_64 rng(64);
  const double slip_velocity = 0.004, length = upper_wall - lower_wall;
  const double expected_b = slip_velocity / (rho * g * length / (2.0 * mu));
  {
    const Profile p = make_profile(40, 1e-10, slip_velocity, rng);
    const sa::QuadraticProfileFit fit = sa::fit_quadratic_profile(p.y, p.v, p.se, rho, g);
    const auto b = sa::mean_slip_length(fit, lower_wall, upper_wall);
    const auto each = sa::slip_lengths(fit, lower_wall, upper_wall);
    EXPECT_NEAR(b.value, 0.5 * (each.lower.value + each.upper.value), 1e-14);
    EXPECT_NEAR(b.value, expected_b, 1e-7);
    const double mean = slip_velocity + rho * g * length * length / (12.0 * mu);  // exact channel mean
    EXPECT_NEAR(mean, rho * g * length * length * (1 + 6 * b.value / length) / (12.0 * fit.viscosity.value), 1e-9);
  }
  double pull_squares = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    const Profile p = make_profile(30, 2e-3, slip_velocity, rng);
    const sa::QuadraticProfileFit fit = sa::fit_quadratic_profile(p.y, p.v, p.se, rho, g);
    const auto b = sa::mean_slip_length(fit, lower_wall, upper_wall);
    const auto each = sa::slip_lengths(fit, lower_wall, upper_wall);
    ASSERT_GT(b.standard_error, 0.0);
    // The error of the mean is at most the mean of the two walls' errors (equal if fully correlated).
    EXPECT_LE(b.standard_error, 0.5 * (each.lower.standard_error + each.upper.standard_error) * (1 + 1e-12));
    const double pull = (b.value - expected_b) / b.standard_error;
    pull_squares += pull * pull;
  }
  EXPECT_NEAR(std::sqrt(pull_squares / trials), 1.0, 0.1);
}
