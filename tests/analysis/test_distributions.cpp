// Distribution functions against closed forms and tabulated quantiles.
#include <gtest/gtest.h>

#include <cmath>

#include <suspension/analysis/distributions.hpp>
#include <suspension/core/error.hpp>

namespace sa = suspension::analysis;

TEST(Distributions, ChiSquaredTwoDofIsExponential) {
  // chi^2(2) has CDF 1 - exp(-x/2): exact check of series and continued fraction branches.
  for (double x : {0.01, 0.5, 1.9, 2.1, 7.0, 40.0}) {
    EXPECT_NEAR(sa::chi_squared_cdf(x, 2.0), 1.0 - std::exp(-0.5 * x), 1e-13) << x;
    EXPECT_NEAR(sa::chi_squared_survival(x, 2.0), std::exp(-0.5 * x), 1e-13 * std::exp(-0.5 * x) + 1e-300) << x;
  }
}

TEST(Distributions, ChiSquaredOneDofIsErf) {
  // chi^2(1): P(X <= x) = erf(sqrt(x/2)).
  for (double x : {0.001, 0.3, 1.0, 3.84, 10.0})
    EXPECT_NEAR(sa::chi_squared_cdf(x, 1.0), std::erf(std::sqrt(0.5 * x)), 1e-13) << x;
}

TEST(Distributions, TabulatedQuantiles) {
  // 99% quantiles (standard tables, 6 decimals): these are the thresholds of Jonsson's test.
  const double expected[][2] = {{1, 6.634897}, {2, 9.210340}, {5, 15.086272},
                                {10, 23.209251}, {20, 37.566235}, {30, 50.892181}};
  for (const auto& row : expected)
    EXPECT_NEAR(sa::chi_squared_quantile(0.99, row[0]), row[1], 1e-6) << row[0];
  EXPECT_NEAR(sa::chi_squared_quantile(0.95, 1.0), 3.841459, 1e-6);
  EXPECT_NEAR(sa::chi_squared_quantile(0.5, 2.0), 2.0 * std::log(2.0), 1e-12);
}

TEST(Distributions, QuantileInvertsCdf) {
  for (double dof : {0.5, 1.0, 3.0, 17.0, 200.0})
    for (double p : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999999})
      EXPECT_NEAR(sa::chi_squared_cdf(sa::chi_squared_quantile(p, dof), dof), p, 1e-12)
          << dof << " " << p;
}

TEST(Distributions, PPlusQIsOne) {
  for (double a : {0.2, 1.0, 4.5, 60.0})
    for (double x : {0.0, 0.1, 1.0, 5.0, 61.0, 300.0})
      EXPECT_NEAR(sa::regularized_gamma_p(a, x) + sa::regularized_gamma_q(a, x), 1.0, 1e-13);
}

TEST(Distributions, NormalCdf) {
  EXPECT_NEAR(sa::normal_cdf(0.0), 0.5, 1e-16);
  EXPECT_NEAR(sa::normal_cdf(1.959963984540054), 0.975, 1e-14);
  EXPECT_NEAR(sa::normal_cdf(-1.0), 0.15865525393145707, 1e-15);
}

TEST(Distributions, BadArgumentsThrow) {
  EXPECT_THROW(sa::chi_squared_quantile(1.0, 3.0), suspension::Error);
  EXPECT_THROW(sa::chi_squared_quantile(0.5, 0.0), suspension::Error);
  EXPECT_THROW(sa::regularized_gamma_p(-1.0, 1.0), suspension::Error);
}
