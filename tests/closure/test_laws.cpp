// The analytic laws: reference values, dilute limits, and every derivative (d/dc, d/dc*,
// d/dA) against central finite differences over the whole domain, up to 1e-6 c* below c*.
#include <gtest/gtest.h>
#include <suspension/closure.hpp>
#include <suspension/fit.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "finite_difference.hpp"

namespace {

using namespace suspension::closure;
using suspension::closure::testing::central_difference;

// The acceptance numbers: Maron-Pierce at c = 0.3, c* = 0.77.
TEST(ClosureLaws, MaronPierceAcceptanceValues) {
  const auto mp = make("maron-pierce", 0.77, 2.0);
  const Value v = mp->evaluate(0.3);
  // Exact: (1 - 0.3/0.77)^-2 = 2.684019918..., 2/0.77 (1 - 0.3/0.77)^-3 = 11.42136135...
  EXPECT_NEAR(v.relative_viscosity, 2.68402, 5e-6);
  EXPECT_NEAR(v.derivative, 11.4214, 5e-5);
  EXPECT_NEAR(v.relative_viscosity, 2.6840199185151645, 1e-14);
  EXPECT_NEAR(v.derivative, 11.421361355383677, 1e-13);
  // ... and both match finite differences. Step h = 1e-4 d, d = c* - c = 0.47: the central
  // difference's truncation error is f^(3) h^2/(6 f') = 2 (h/d)^2 = 2e-8 relative.
  const double fd = central_difference([&](double c) { return mp->relative_viscosity(c); }, 0.3,
                                       1e-4 * 0.47);
  EXPECT_NEAR(fd / v.derivative, 1.0 + 2e-8, 1e-9);
}

// The closure values REFERENCES.md section 0 tabulates from the paper's fits (own calc
// there, 4 significant digits; recomputed independently in Python for this test).
TEST(ClosureLaws, ValuesOfThePapersFits) {
  struct Row { double c, einstein, mooney, mp, kd, eilers; };
  const std::vector<Row> rows{
      {0.05, 1.100, 1.111, 1.144, 1.110, 1.141}, {0.10, 1.200, 1.249, 1.321, 1.242, 1.322},
      {0.20, 1.400, 1.651, 1.825, 1.608, 1.891}, {0.30, 1.600, 2.365, 2.684, 2.216, 3.062},
      {0.40, 1.800, 3.828, 4.331, 3.380, 6.250}, {0.50, 2.000, 7.541, 8.133, 6.283, 22.56},
  };
  const auto einstein = make("einstein", 0.0, 2.0);
  const auto mooney = make("mooney", 0.99, 2.0);
  const auto mp = make("maron-pierce", 0.77, 2.0);
  const auto kd = make("krieger-dougherty", 0.67, 2.0);
  const auto eilers = make("eilers", 0.6, 2.5);  // GEOS: 1 + 1.25 c/(1 - c/0.6), 3D A
  for (const Row& r : rows) {
    SCOPED_TRACE("c = " + std::to_string(r.c));
    // 4 significant digits: half a unit of the 4th digit, relative.
    const auto close = [](double value, double table) { return std::fabs(value / table - 1) < 5e-4; };
    EXPECT_TRUE(close(einstein->relative_viscosity(r.c), r.einstein));
    EXPECT_TRUE(close(mooney->relative_viscosity(r.c), r.mooney));
    EXPECT_TRUE(close(mp->relative_viscosity(r.c), r.mp));
    EXPECT_TRUE(close(kd->relative_viscosity(r.c), r.kd));
    EXPECT_TRUE(close(eilers->relative_viscosity(r.c), r.eilers));
  }
  EXPECT_NEAR(mooney->relative_viscosity(0.6), 21.03, 0.005);
  EXPECT_NEAR(mp->relative_viscosity(0.6), 20.52, 0.005);
  EXPECT_NEAR(kd->relative_viscosity(0.6), 20.63, 0.005);
}

// Einstein's dilute limit: every law is 1 at c = 0 and its slope there is A, except
// Maron-Pierce whose slope is 2/c* (REFERENCES.md: 2.60 for c* = 0.77, not 2).
TEST(ClosureLaws, DiluteLimit) {
  for (const std::string& model : default_fit_models()) {  // the others: test_laws_of_other_codes
    SCOPED_TRACE(model);
    const auto law = make(model, 0.7, 2.5);
    const Value v = law->evaluate(0.0);
    EXPECT_DOUBLE_EQ(v.relative_viscosity, 1.0);
    const double expected = model == "maron-pierce" ? 2.0 / 0.7 : 2.5;
    EXPECT_NEAR(v.derivative, expected, 1e-14);
    EXPECT_NEAR(law->einstein_coefficient(), expected, 1e-14);
  }
  EXPECT_DOUBLE_EQ(einstein_coefficient(Dimension::two), 2.0);
  EXPECT_DOUBLE_EQ(einstein_coefficient(Dimension::three), 2.5);
  // Einstein in 3D: mu_r = 1 + 5/2 c.
  EXPECT_DOUBLE_EQ(make("einstein", 0.0, einstein_coefficient(Dimension::three))->relative_viscosity(0.1), 1.25);
}

struct Case { std::string model; double c_star, A; };
std::vector<Case> cases() {
  return {{"einstein", 0.0, 2.0},          {"einstein", 0.0, 2.5},
          {"mooney", 0.99, 2.0},           {"mooney", 0.6, 2.5},
          {"maron-pierce", 0.77, 2.0},     {"maron-pierce", 0.58, 2.5},
          {"krieger-dougherty", 0.67, 2.0}, {"krieger-dougherty", 0.63, 2.5},
          {"eilers", 0.6, 2.5},            {"eilers", 0.8, 2.0}};
}

// The sample points: a uniform grid over [0, c*) plus points approaching c* geometrically,
// down to 1e-6 c* below it (where mu_r reaches 1e12 for Maron-Pierce).
std::vector<double> points(double c_star) {
  std::vector<double> c;
  const double end = std::isfinite(c_star) ? c_star : 1.0;
  for (int i = 0; i < 50; ++i) c.push_back(end * i / 50.0);
  if (std::isfinite(c_star)) {
    for (double gap = 1e-1; gap >= 1e-6; gap /= 10) c.push_back(c_star * (1 - gap));
  }
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  return c;
}

// mu_r(c) is representable with room for a difference stencil (mooney overflows double
// precision before c*: exp(A c/(1 - c/c*)) > 1e308 for c > 0.9997 c* at c* = 0.99).
bool representable(const std::string& model, double c, double c_star, double A) {
  try {
    return law_derivatives(model, c, c_star, A).value < 1e200;
  } catch (const DomainError&) {
    return false;
  }
}

// d mu_r/dc against central differences. Step: 1e-4 of the smallest length on which the
// law changes (the distance to c*, to 0, and the e-folding length mu_r/mu_r'), so the
// truncation error is ~1e-8 relative everywhere; tolerance 1e-6 relative.
TEST(ClosureLaws, DerivativeMatchesFiniteDifferencesOverTheDomain) {
  int checked = 0;
  for (const Case& k : cases()) {
    const auto law = make(k.model, k.c_star, k.A);
    const double c_star = law->critical_concentration();
    for (double c : points(c_star)) {
      if (!representable(k.model, c, k.c_star, k.A)) continue;
      ++checked;
      SCOPED_TRACE(k.model + " c* = " + std::to_string(k.c_star) + " c = " + std::to_string(c));
      const Value at = law->evaluate(c);
      const double distance = std::min({std::isfinite(c_star) ? c_star - c : 1.0, c > 0 ? c : 1.0,
                                        at.relative_viscosity / at.derivative});
      const double h = 1e-4 * distance;
      if (c == 0.0) {
        // One-sided at 0 (the law is undefined below): second-order forward difference.
        const double f0 = law->relative_viscosity(0), f1 = law->relative_viscosity(h),
                     f2 = law->relative_viscosity(2 * h);
        EXPECT_NEAR((-3 * f0 + 4 * f1 - f2) / (2 * h) / law->evaluate(0).derivative, 1.0, 1e-6);
        continue;
      }
      const double fd = central_difference([&](double x) { return law->relative_viscosity(x); }, c, h);
      EXPECT_NEAR(fd / at.derivative, 1.0, 1e-6);
    }
  }
  EXPECT_GT(checked, 500);  // 10 laws x ~55 points, a few mooney points near c* excepted
}

// The parameter sensitivities (the fit's Jacobian) against central differences in c* and A.
TEST(ClosureLaws, ParameterDerivativesMatchFiniteDifferences) {
  for (const Case& k : cases()) {
    const bool has_c_star = k.model != "einstein";
    const bool has_A = k.model != "maron-pierce";
    const double c_star = has_c_star ? k.c_star : std::numeric_limits<double>::infinity();
    for (double c : points(c_star)) {
      if (c == 0.0 || !representable(k.model, c, k.c_star, k.A)) continue;
      SCOPED_TRACE(k.model + " c = " + std::to_string(c));
      const LawDerivatives d = law_derivatives(k.model, c, k.c_star, k.A);
      // Steps: 1e-4 of the parameter's scale and of its e-folding scale mu_r/|dmu_r/dp|.
      if (has_c_star) {
        const double h = 1e-4 * std::min(k.c_star - c, d.value / std::fabs(d.d_c_star));
        const double fd = central_difference(
            [&](double cs) { return law_derivatives(k.model, c, cs, k.A).value; }, k.c_star, h);
        EXPECT_NEAR(fd / d.d_c_star, 1.0, 1e-6);
      } else {
        EXPECT_EQ(d.d_c_star, 0.0);
      }
      if (has_A) {
        const double fd = central_difference(
            [&](double a) { return law_derivatives(k.model, c, k.c_star, a).value; }, k.A,
            1e-4 * std::min(k.A, d.value / std::fabs(d.d_A)));
        EXPECT_NEAR(fd / d.d_A, 1.0, 1e-6);
      } else {
        EXPECT_EQ(d.d_A, 0.0);
      }
      EXPECT_DOUBLE_EQ(d.value, make(k.model, k.c_star, k.A)->relative_viscosity(c));
    }
  }
}

// Each law increases strictly with c and is >= 1 on its domain.
TEST(ClosureLaws, IncreasingAndAboveOne) {
  for (const Case& k : cases()) {
    const auto law = make(k.model, k.c_star, k.A);
    double previous = 0.0;
    for (double c : points(law->critical_concentration())) {
      if (!representable(k.model, c, k.c_star, k.A)) continue;
      const Value v = law->evaluate(c);
      EXPECT_GE(v.relative_viscosity, 1.0);
      EXPECT_GT(v.derivative, 0.0);
      EXPECT_GT(v.relative_viscosity, previous);
      previous = v.relative_viscosity;
    }
  }
}

TEST(ClosureLaws, DomainErrors) {
  const auto mp = make("maron-pierce", 0.77, 2.0);
  for (double bad : {-1e-300, -0.1, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity(), 0.77, 0.8, 1.0}) {
    EXPECT_THROW(mp->evaluate(bad), DomainError) << bad;
  }
  try {
    mp->evaluate(0.8);
    FAIL();
  } catch (const DomainError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("c = 0.8"), std::string::npos) << message;
    EXPECT_NE(message.find("[0, 0.77)"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(mp->evaluate(std::nextafter(0.77, 0.0)));
  // Mooney overflows double precision just below c*: an error, not an infinite viscosity.
  EXPECT_THROW(make("mooney", 0.99, 2.0)->evaluate(0.99 * (1 - 1e-6)), DomainError);
  EXPECT_TRUE(std::isfinite(mp->relative_viscosity(std::nextafter(0.77, 0.0))));
  // Einstein is defined for every c >= 0.
  EXPECT_DOUBLE_EQ(make("einstein", 0, 2)->relative_viscosity(5.0), 11.0);
  EXPECT_EQ(make("einstein", 0, 2)->domain_end(), std::numeric_limits<double>::infinity());
  // A DomainError is a suspension::Error.
  EXPECT_THROW(mp->evaluate(-1), suspension::Error);
}

TEST(ClosureLaws, MakeValidatesItsArguments) {
  EXPECT_THROW(make("maron-peirce", 0.77, 2), suspension::InputError);
  try {
    make("maron-peirce", 0.77, 2);
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), "model");
    EXPECT_EQ(e.value(), "maron-peirce");
    EXPECT_NE(e.allowed().find("maron-pierce"), std::string::npos);
  }
  for (double bad : {0.0, -0.5, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(make("mooney", bad, 2), suspension::InputError);
    EXPECT_THROW(make("mooney", 0.7, bad), suspension::InputError);
  }
  // Parameters a law does not use are ignored.
  EXPECT_NO_THROW(make("einstein", std::numeric_limits<double>::quiet_NaN(), 2));
  EXPECT_NO_THROW(make("maron-pierce", 0.77, std::numeric_limits<double>::quiet_NaN()));
  const auto mp = make("maron-pierce", 0.77, 2);
  ASSERT_EQ(mp->parameters().size(), 1u);
  EXPECT_EQ(mp->parameters()[0].name, "c_star");
  EXPECT_EQ(make("krieger-dougherty", 0.67, 2)->parameters().size(), 2u);
  EXPECT_EQ(make("einstein", 0, 2)->parameters().size(), 1u);
  EXPECT_EQ(analytic_models(), (std::vector<std::string>{"einstein", "mooney", "maron-pierce",
                                                          "krieger-dougherty", "eilers", "thomas",
                                                          "zarraga", "boyer"}));
}

// clone() copies the law with its parameters.
TEST(ClosureLaws, CloneIsIndependentAndEqual) {
  const auto kd = make("krieger-dougherty", 0.67, 2.0);
  const auto copy = kd->clone();
  EXPECT_EQ(copy->model(), "krieger-dougherty");
  EXPECT_DOUBLE_EQ(copy->relative_viscosity(0.4), kd->relative_viscosity(0.4));
}

}  // namespace
