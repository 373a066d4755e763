// The regularisation past c_cap: exact below the cap, C1 at the cap, finite, increasing
// and with a bounded slope for every c >= 0; derivatives against finite differences on
// both sides of the cap; bad caps rejected.
#include <gtest/gtest.h>
#include <suspension/closure.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "finite_difference.hpp"

namespace {

using namespace suspension::closure;
using suspension::closure::testing::central_difference;

std::vector<std::unique_ptr<Closure>> laws() {
  std::vector<std::unique_ptr<Closure>> list;
  list.push_back(make("mooney", 0.99, 2.0));
  list.push_back(make("maron-pierce", 0.77, 2.0));
  list.push_back(make("krieger-dougherty", 0.67, 2.0));
  list.push_back(make("eilers", 0.6, 2.5));
  std::vector<double> c, mu;
  for (int i = 0; i <= 12; ++i) {
    c.push_back(0.05 * i);
    mu.push_back(list[1]->relative_viscosity(0.05 * i));
  }
  list.push_back(make_tabulated(c, mu));
  return list;
}

// The caps tried: 0.5, 0.9, 0.95 and 0.99 of c* (mooney's mu_r is 1e85 at 0.99 c*).
const std::vector<double> kCapFractions{0.5, 0.9, 0.95, 0.99};

TEST(ClosureRegularization, ExactBelowTheCapAndTangentAbove) {
  for (const auto& law : laws()) {
    for (double fraction : kCapFractions) {
      const double c_cap = fraction * law->critical_concentration();
      SCOPED_TRACE(law->model() + " c_cap = " + std::to_string(c_cap));
      const auto reg = law->regularized(c_cap);
      ASSERT_TRUE(reg->regularization().has_value());
      EXPECT_EQ(reg->regularization()->c_cap, c_cap);
      EXPECT_EQ(reg->domain_end(), std::numeric_limits<double>::infinity());
      for (int i = 0; i <= 100; ++i) {  // bit-identical on [0, c_cap]
        const double c = i == 100 ? c_cap : c_cap * i / 100.0;
        EXPECT_EQ(reg->evaluate(c).relative_viscosity, law->evaluate(c).relative_viscosity);
        EXPECT_EQ(reg->evaluate(c).derivative, law->evaluate(c).derivative);
      }
      const Value cap = law->evaluate(c_cap);
      for (double c : {c_cap * 1.001, 0.9, 1.0, 3.0}) {
        if (c <= c_cap) continue;
        const Value v = reg->evaluate(c);
        EXPECT_DOUBLE_EQ(v.derivative, cap.derivative);
        EXPECT_NEAR(v.relative_viscosity, cap.relative_viscosity + cap.derivative * (c - c_cap),
                    1e-12 * v.relative_viscosity);
      }
    }
  }
}

// C1 at the cap: value and slope continuous. Approaching the cap from both sides with
// gaps 1e-3 ... 1e-9 of c_cap: the value jump |f(cap+d) - f(cap-d)| is 2 d f' + O(d^2 f'')
// and the slope jump |f'(cap+d) - f'(cap-d)| is O(d f''), so both ratios must fall
// linearly with d (a C0-only law such as min(mu, muMax) would keep a slope jump of f').
TEST(ClosureRegularization, ContinuousValueAndSlopeAtTheCap) {
  for (const auto& law : laws()) {
    for (double fraction : kCapFractions) {
      const double c_cap = fraction * law->critical_concentration();
      SCOPED_TRACE(law->model() + " c_cap = " + std::to_string(c_cap));
      const auto reg = law->regularized(c_cap);
      const Value at = reg->evaluate(c_cap);
      // The law's own curvature f''/f' just below the cap, by a difference of slopes.
      const double d0 = 1e-6 * (law->critical_concentration() - c_cap);
      const double curvature = (at.derivative - law->evaluate(c_cap - d0).derivative) / (d0 * at.derivative);
      for (double gap = 1e-3; gap >= 1e-9; gap /= 10) {
        const double d = gap * (law->critical_concentration() - c_cap);
        const Value left = reg->evaluate(c_cap - d), right = reg->evaluate(c_cap + d);
        const double value_jump = std::fabs(right.relative_viscosity - left.relative_viscosity);
        EXPECT_LE(value_jump, 2 * d * at.derivative * 1.01);  // no jump beyond the slope's share
        // The slope jump is the law's curvature times d (1.5x margin for the curvature's
        // change over d), plus rounding: it vanishes as d -> 0.
        const double slope_jump = std::fabs(right.derivative - left.derivative) / at.derivative;
        EXPECT_LE(slope_jump, 1.5 * curvature * d + 1e-12) << "gap " << gap;
      }
      // The one-sided difference quotients at the cap agree with the reported slope.
      const double h = 1e-6 * (law->critical_concentration() - c_cap);
      const double right_fd = (reg->relative_viscosity(c_cap + h) - at.relative_viscosity) / h;
      const double left_fd = (at.relative_viscosity - reg->relative_viscosity(c_cap - h)) / h;
      EXPECT_NEAR(right_fd / at.derivative, 1.0, 1e-8);  // a straight line: rounding only
      EXPECT_NEAR(left_fd / at.derivative, 1.0, curvature * h + 1e-8);  // h f''/(2 f') on the curve
    }
  }
}

// Finite, increasing, slope bounded by the slope at the cap, for every c >= 0; and the
// derivative matches central differences on both sides of the cap and past c*.
TEST(ClosureRegularization, FiniteIncreasingBoundedAndDifferentiableEverywhere) {
  for (const auto& law : laws()) {
    for (double fraction : kCapFractions) {
      const double c_cap = fraction * law->critical_concentration();
      SCOPED_TRACE(law->model() + " c_cap = " + std::to_string(c_cap));
      const auto reg = law->regularized(c_cap);
      const double slope_cap = reg->evaluate(c_cap).derivative;
      double previous = 0.0;
      for (int i = 0; i <= 2000; ++i) {
        const double c = 2.0 * i / 2000.0;
        const Value v = reg->evaluate(c);
        ASSERT_TRUE(std::isfinite(v.relative_viscosity) && std::isfinite(v.derivative)) << c;
        EXPECT_GT(v.relative_viscosity, previous) << c;
        EXPECT_GT(v.derivative, 0.0) << c;
        EXPECT_LE(v.derivative, slope_cap * (1 + 1e-12)) << c;
        previous = v.relative_viscosity;
        // Central difference, keeping the stencil on one side of the cap (and, for the
        // table, inside one interval: its second derivative jumps at the nodes).
        double distance = std::fabs(c - c_cap);
        if (law->model() == "tabulated" && c < c_cap) {
          distance = std::min(distance, std::fabs(std::remainder(c, 0.05)));
        }
        if (c == 0.0 || distance < 1e-9) continue;
        const double to_edge = c < c_cap ? std::min({distance, c, v.relative_viscosity / v.derivative})
                                         : distance;
        const double h = 1e-4 * to_edge;
        const double fd = central_difference([&](double x) { return reg->relative_viscosity(x); }, c, h);
        EXPECT_NEAR(fd / v.derivative, 1.0, 1e-6) << c;
      }
      EXPECT_TRUE(std::isfinite(reg->relative_viscosity(1e6)));
    }
  }
}

// Einstein is linear: its tangent continuation is the law itself.
TEST(ClosureRegularization, EinsteinIsUnchanged) {
  const auto einstein = make("einstein", 0, 2.0);
  const auto reg = einstein->regularized(0.3);
  for (double c : {0.0, 0.2, 0.3, 0.5, 2.0}) {
    EXPECT_DOUBLE_EQ(reg->relative_viscosity(c), einstein->relative_viscosity(c));
  }
}

TEST(ClosureRegularization, BadCapsAreRejected) {
  const auto mp = make("maron-pierce", 0.77, 2.0);
  for (double bad : {0.0, -0.1, 0.77, 0.8, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    try {
      mp->regularized(bad);
      FAIL() << bad;
    } catch (const suspension::InputError& e) {
      EXPECT_EQ(e.key(), "c_cap");
      EXPECT_NE(e.allowed().find("0.77"), std::string::npos) << e.what();
    }
  }
  // A table's cap may sit on its last point.
  const auto table = make_tabulated({0, 0.3, 0.6}, {1, 2, 5});
  EXPECT_NO_THROW(table->regularized(0.6));
  EXPECT_THROW(table->regularized(0.61), suspension::InputError);
  EXPECT_THROW(table->evaluate(0.61), DomainError);
  EXPECT_DOUBLE_EQ(table->regularized(0.6)->relative_viscosity(0.7),
                   5 + table->evaluate(0.6).derivative * 0.1);
  // Negative c stays an error when regularised; a new cap replaces the old one.
  const auto reg = mp->regularized(0.7);
  EXPECT_THROW(reg->evaluate(-0.01), DomainError);
  EXPECT_THROW(reg->evaluate(std::numeric_limits<double>::quiet_NaN()), DomainError);
  EXPECT_EQ(reg->regularized(0.6)->regularization()->c_cap, 0.6);
  // A cap where the law overflows (mooney 1 - 1e-6 below c*) is rejected.
  EXPECT_THROW(make("mooney", 0.99, 2.0)->regularized(0.99 * (1 - 1e-6)), suspension::InputError);
  EXPECT_DOUBLE_EQ(reg->regularized(0.6)->evaluate(0.65).derivative, mp->evaluate(0.6).derivative);
}

}  // namespace
