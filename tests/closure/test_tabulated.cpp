// The tabulated closure (PCHIP in ln mu_r): interpolates the nodes, stays monotone, is C1,
// its derivative matches finite differences, it converges to the law a table was sampled
// from, and bad tables name the offending entry.
#include <gtest/gtest.h>
#include <suspension/closure.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "finite_difference.hpp"

namespace {

using namespace suspension::closure;
using suspension::closure::testing::central_difference;

std::unique_ptr<Closure> sampled(const Closure& law, double step, double end) {
  std::vector<double> c, mu;
  const int n = static_cast<int>(std::lround(end / step));
  for (int i = 0; i <= n; ++i) {
    c.push_back(step * i);
    mu.push_back(law.relative_viscosity(step * i));
  }
  return make_tabulated(c, mu);
}

TEST(ClosureTabulated, InterpolatesTheNodes) {
  const std::vector<double> c{0, 0.1, 0.2, 0.35, 0.5, 0.6};
  const std::vector<double> mu{1, 1.3, 1.8, 3.1, 8.0, 20.5};
  const auto table = make_tabulated(c, mu);
  EXPECT_EQ(table->model(), "tabulated");
  EXPECT_EQ(table->critical_concentration(), 0.6);
  EXPECT_EQ(table->domain_end(), 0.6);
  EXPECT_TRUE(table->parameters().empty());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NEAR(table->relative_viscosity(c[i]), mu[i], 1e-14 * mu[i]);  // exp(ln mu)
  }
  const Table nodes = suspension::closure::table(*table);
  EXPECT_EQ(nodes.c, c);
  EXPECT_EQ(nodes.mu_r, mu);
  EXPECT_TRUE(suspension::closure::table(*make("maron-pierce", 0.77, 2)).c.empty());
}

// Monotone data give a monotone closure, also with a flat stretch and a sudden rise, where a
// cubic spline would overshoot and dip.
TEST(ClosureTabulated, MonotoneWithoutOvershoot) {
  const std::vector<double> c{0, 0.1, 0.2, 0.3, 0.4, 0.45, 0.5};
  const std::vector<double> mu{1, 1.2, 1.2, 1.2, 1.25, 10, 12};
  const auto table = make_tabulated(c, mu);
  double previous = 0.0;
  for (int i = 0; i <= 5000; ++i) {
    const double x = 0.5 * i / 5000.0;
    const Value v = table->evaluate(x);
    EXPECT_GE(v.relative_viscosity, previous) << x;
    EXPECT_GE(v.derivative, 0.0) << x;
    previous = v.relative_viscosity;
    // Between nodes the value stays within the nodes' range (no overshoot).
    const auto k = static_cast<std::size_t>(std::upper_bound(c.begin(), c.end(), x) - c.begin());
    if (k > 0 && k < c.size()) {
      EXPECT_GE(v.relative_viscosity, mu[k - 1] * (1 - 1e-14));
      EXPECT_LE(v.relative_viscosity, mu[k] * (1 + 1e-14));
    }
  }
  // The flat stretch is exactly flat.
  EXPECT_NEAR(table->relative_viscosity(0.15), 1.2, 1e-14);
  EXPECT_NEAR(table->relative_viscosity(0.25), 1.2, 1e-14);
}

// C1 at the nodes: the slopes from the left and the right agree (they are the same Hermite
// slope), and the derivative matches central differences inside every interval.
TEST(ClosureTabulated, ContinuouslyDifferentiable) {
  const auto table = sampled(*make("maron-pierce", 0.77, 2.0), 0.05, 0.6);
  const Table nodes = suspension::closure::table(*table);
  for (std::size_t i = 1; i + 1 < nodes.c.size(); ++i) {
    const double c = nodes.c[i], d = 1e-9;
    const double left = table->evaluate(c - d).derivative, right = table->evaluate(c + d).derivative;
    EXPECT_NEAR(left / right, 1.0, 1e-6) << c;
  }
  for (int i = 1; i < 600; ++i) {
    const double c = 0.6 * i / 600.0;
    const double to_node = std::fabs(std::remainder(c, 0.05));
    if (to_node < 1e-9) continue;  // stencil across a node: only C1 there
    const double h = 1e-3 * to_node;
    const double fd = central_difference([&](double x) { return table->relative_viscosity(x); }, c, h);
    EXPECT_NEAR(fd / table->evaluate(c).derivative, 1.0, 1e-6) << c;
  }
}

// A table sampled from Maron-Pierce (c* = 0.77, to c = 0.6) converges to it as the table is
// refined. PCHIP with Fritsch-Butland slopes is third-order accurate where the data are
// smooth and strictly monotone; next to the steep end (c* - 0.6 = 0.17 is only a few steps)
// the observed order approaches 3 from below (measured 2.35, 2.60, 2.78, 2.88 for steps
// 0.05 ... 0.00625). Required: every order > 2.3, increasing, the last > 2.8; and at the
// paper's step 0.05 the error is below 1 % (measured 0.29 %).
TEST(ClosureTabulated, ConvergesToTheSampledLaw) {
  const auto mp = make("maron-pierce", 0.77, 2.0);
  std::vector<double> errors;
  for (double step : {0.1, 0.05, 0.025, 0.0125, 0.00625}) {
    const auto table = sampled(*mp, step, 0.6);
    double worst = 0.0;
    for (int i = 0; i <= 6000; ++i) {
      const double c = 0.6 * i / 6000.0;
      worst = std::max(worst, std::fabs(table->relative_viscosity(c) / mp->relative_viscosity(c) - 1));
    }
    errors.push_back(worst);
  }
  EXPECT_LT(errors[1], 1e-2);
  std::vector<double> orders;
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    std::printf("[ pchip ] step %g: max relative error %.3e, observed order %.2f\n", 0.1 / (1 << i),
                errors[i], order);
    EXPECT_GT(order, 2.3) << "refinement " << i << ": errors " << errors[i - 1] << " -> " << errors[i];
    orders.push_back(order);
  }
  for (std::size_t i = 1; i < orders.size(); ++i) EXPECT_GT(orders[i], orders[i - 1]);
  EXPECT_GT(orders.back(), 2.8);
  // The initial slope approximates Maron-Pierce's 2/c*.
  EXPECT_NEAR(sampled(*mp, 0.0125, 0.6)->einstein_coefficient(), 2.0 / 0.77, 2e-3);
}

TEST(ClosureTabulated, TwoPointsAreLinearInLogMu) {
  const auto table = make_tabulated({0.0, 0.4}, {1.0, std::exp(1.0)});
  EXPECT_NEAR(table->relative_viscosity(0.2), std::exp(0.5), 1e-14);
  EXPECT_NEAR(table->evaluate(0.2).derivative, std::exp(0.5) / 0.4, 1e-13);
}

TEST(ClosureTabulated, DomainIsTheTable) {
  const auto table = make_tabulated({0, 0.3, 0.6}, {1, 2, 5});
  EXPECT_NO_THROW(table->evaluate(0.6));
  EXPECT_THROW(table->evaluate(0.6000001), DomainError);
  EXPECT_THROW(table->evaluate(-0.1), DomainError);
}

void expect_table_error(const std::vector<double>& c, const std::vector<double>& mu,
                        const std::string& key, const std::string& value) {
  try {
    make_tabulated(c, mu);
    FAIL() << "no error for key " << key;
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.value(), value) << e.what();
  }
}

TEST(ClosureTabulated, BadTablesNameTheEntry) {
  expect_table_error({0, 0.1}, {1, 1.2, 1.3}, "table.mu_r", "3 values");
  expect_table_error({0}, {1}, "table.c", "1 values");
  expect_table_error({0.05, 0.1}, {1, 1.2}, "table.c[0]", "0.05");
  expect_table_error({0, 0.2, 0.1}, {1, 1.2, 1.3}, "table.c[2]", "0.1");
  expect_table_error({0, 0.2, 0.2}, {1, 1.2, 1.3}, "table.c[2]", "0.2");
  expect_table_error({0, 0.2, 1.0}, {1, 1.2, 1.3}, "table.c[2]", "1");
  expect_table_error({0, 0.2, 0.3}, {1, 1.2, 1.1}, "table.mu_r[2]", "1.1");
  expect_table_error({0, 0.2, 0.3}, {1, -1, 1.1}, "table.mu_r[1]", "-1");
  expect_table_error({0, 0.2, 0.3}, {1.01, 1.2, 1.3}, "table.mu_r[0]", "1.01");
}

}  // namespace
