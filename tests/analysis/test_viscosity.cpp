// Eq. (5) and the propagation of errors through it and through ratios.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <suspension/analysis/viscosity.hpp>
#include <suspension/core/error.hpp>

namespace sa = suspension::analysis;

TEST(Viscosity, EquationFiveWithThePapersNumbers) {
  // Paper §3: m = 0.09, N0 = 4e4 fluid particles, mg/f = 2.58e-5 with f = 0.3, so
  // g = 2.58e-5 * 0.3 / 0.09; the box holds N0 particles at spacing ~a0: L^2 = N0 a0^2 with
  // a0 = 0.98 a, a = 0.3.  rho_s = m N0 / L^2 (c = 0).
  const double m = 0.09, f = 0.3, a = 0.3;
  const std::size_t n0 = 40000;
  const double g = 2.58e-5 * f / m;
  const double width = std::sqrt(static_cast<double>(n0)) * 0.98 * a;
  const double rho = sa::mixture_density(m, n0, 0.0, 0, width);
  EXPECT_DOUBLE_EQ(rho, m / (0.98 * a * 0.98 * a));
  const double v = 0.05;
  const sa::ValueWithError mu = sa::viscosity_from_mean_velocity(rho, g, width, v, 0.001);
  EXPECT_DOUBLE_EQ(mu.value, rho * g * width * width / (12.0 * v));
  EXPECT_NEAR(mu.standard_error, mu.value * 0.02, 1e-15 * mu.value);  // 2% of v -> 2% of mu
  EXPECT_NEAR(mu.bias, mu.value * 4e-4, 1e-15 * mu.value);
}

TEST(Viscosity, MixtureDensityCountsProppant) {
  EXPECT_DOUBLE_EQ(sa::mixture_density(1.0, 100, 20.0, 5, 10.0), 2.0);
}

TEST(Viscosity, DeltaMethodAndBiasAgainstMonteCarlo) {
  // v ~ N(v0, se^2) with se/v0 = 5%: the spread of mu over draws equals the delta-method
  // error to 2% (finite-draw noise ~0.7%), the mean excess over mu(v0) equals the
  // second-order bias mu (se/v)^2 = 0.25% within 0.05% (its Monte Carlo error ~0.02%).
  std::mt19937_64 rng(51);
  const double v0 = 0.2, se = 0.01, rho = 1.3, g = 0.02, width = 50.0;
  std::normal_distribution<double> normal(v0, se);
  const sa::ValueWithError exact = sa::viscosity_from_mean_velocity(rho, g, width, v0, se);
  double sum = 0.0, squares = 0.0;
  const int draws = 200000;
  for (int i = 0; i < draws; ++i) {
    const double mu = sa::viscosity_from_mean_velocity(rho, g, width, normal(rng), se).value;
    sum += mu;
    squares += mu * mu;
  }
  const double mean = sum / draws;
  const double spread = std::sqrt(squares / draws - mean * mean);
  EXPECT_NEAR(spread / exact.standard_error, 1.0, 0.02);
  EXPECT_NEAR((mean - exact.value) / exact.value, exact.bias / exact.value, 5e-4);
}

TEST(Viscosity, RelativeViscosityIsTheVelocityRatio) {
  // Same rho_s g: mu_s/mu_0 = v_0/v_s; errors in quadrature of the relative errors.
  const double rho = 1.0, g = 0.01, width = 20.0;
  const sa::ValueWithError fluid = sa::viscosity_from_mean_velocity(rho, g, width, 0.30, 0.003);
  const sa::ValueWithError mixture = sa::viscosity_from_mean_velocity(rho, g, width, 0.12, 0.0024);
  const sa::ValueWithError r = sa::relative_viscosity(mixture, fluid);
  EXPECT_DOUBLE_EQ(r.value, 0.30 / 0.12);
  EXPECT_NEAR(r.standard_error, 2.5 * std::hypot(0.01, 0.02), 1e-14);
  // The 1/v biases: the fluid's cancels against the denominator term, the mixture's stays.
  EXPECT_NEAR(r.bias, 2.5 * 0.02 * 0.02, 1e-14);
}

TEST(Viscosity, RatioOfIndependentEstimatesAgainstMonteCarlo) {
  std::mt19937_64 rng(52);
  const sa::ValueWithError a{3.0, 0.09, 0.0}, b{1.5, 0.075, 0.0};
  const sa::ValueWithError r = sa::ratio(a, b);
  std::normal_distribution<double> na(a.value, a.standard_error), nb(b.value, b.standard_error);
  double sum = 0.0, squares = 0.0;
  const int draws = 200000;
  for (int i = 0; i < draws; ++i) {
    const double x = na(rng) / nb(rng);
    sum += x;
    squares += x * x;
  }
  const double mean = sum / draws, spread = std::sqrt(squares / draws - mean * mean);
  // Delta method to first order: the exact spread is larger by O((se/b)^2) ~ 0.5%.
  EXPECT_NEAR(spread / r.standard_error, 1.0, 0.02);
  // Monte Carlo error of the mean 2.6e-4: tolerance 3 of those.
  EXPECT_NEAR(mean - r.value, r.bias, 8e-4);
}

TEST(Viscosity, BadInputThrowsWithTheQuantityNamed) {
  try {
    sa::viscosity_from_mean_velocity(1.0, 0.01, 10.0, -0.1, 0.01);
    FAIL() << "no throw";
  } catch (const suspension::Error& e) {
    EXPECT_NE(std::string(e.what()).find("v_av"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sa::viscosity_from_mean_velocity(0.0, 0.01, 10.0, 0.1, 0.01), suspension::Error);
  EXPECT_THROW(sa::viscosity_from_mean_velocity(1.0, 0.01, 10.0, 0.1, -1.0), suspension::Error);
  EXPECT_THROW(sa::ratio({1.0, 0.1, 0.0}, {0.0, 0.1, 0.0}), suspension::Error);
}

// The flux-mode floor of tau_int (one function for the run and the campaign): exact
// arithmetic, so exact comparisons (a rounding-level tolerance for the square root).
TEST(Viscosity, FluxModeFloorReplacesAShorterEstimateAndScalesTheErrors) {
  const double rho = 1.5, L = 20.0, mu = 0.7;
  const double floor = rho * L * L / (12.0 * mu);  // 71.43 model time
  const auto short_one = sa::flux_mode_correlation_floor(rho, L, mu, floor / 4);
  EXPECT_DOUBLE_EQ(short_one.floor, floor);
  EXPECT_DOUBLE_EQ(short_one.time, floor);
  EXPECT_NEAR(short_one.error_scale, 2.0, 1e-15);  // sqrt(4)
  const auto long_one = sa::flux_mode_correlation_floor(rho, L, mu, 2 * floor);
  EXPECT_DOUBLE_EQ(long_one.time, 2 * floor);
  EXPECT_EQ(long_one.error_scale, 1.0);
  // No finite positive estimate: nothing to scale, the estimate stays (NaN, not the floor).
  const auto none = sa::flux_mode_correlation_floor(rho, L, mu, std::nan(""));
  EXPECT_DOUBLE_EQ(none.floor, floor);
  EXPECT_TRUE(std::isnan(none.time));
  EXPECT_EQ(none.error_scale, 1.0);
  // No computable floor (mu <= 0, NaN): the estimate stays, the floor is NaN.
  for (double bad : {0.0, -1.0, std::nan("")}) {
    const auto f = sa::flux_mode_correlation_floor(rho, L, bad, 3.0);
    EXPECT_TRUE(std::isnan(f.floor)) << bad;
    EXPECT_EQ(f.time, 3.0) << bad;
    EXPECT_EQ(f.error_scale, 1.0) << bad;
  }
}
