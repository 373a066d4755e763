// The laws other fracture codes use, built in beside the paper's: thomas (OpenFOAM's slurry
// model), zarraga (Zarraga, Hill & Leighton 2000), boyer (Boyer, Guazzelli & Pouliquen 2011,
// Dontsov & Peirce's basis). Values against the published formulas evaluated independently
// (Python, the J-form of boyer as published), derivatives against finite differences, and
// the edge contract at and past c*.
#include <gtest/gtest.h>
#include <suspension/closure.hpp>
#include <suspension/fit.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "finite_difference.hpp"

namespace {

using namespace suspension::closure;
using suspension::closure::testing::central_difference;

constexpr double inf = std::numeric_limits<double>::infinity();

// Reference values: the published formulas evaluated in Python (double precision, a
// different expression order: boyer through J = (c*/c - 1)^2 as in the paper). Agreement to
// 1e-13 relative is what two orderings of the same double-precision arithmetic give here;
// REFERENCES.md section 6 quotes the c = 0.3 values to 8 digits (3.0516451, 3.6045446,
// 3.3127771).
TEST(ClosureLawsOfOtherCodes, PublishedValues) {
  struct Row { double c, thomas, zarraga, boyer, boyer_custom; };
  const std::vector<Row> rows{
      {0.1, 1.36485791860534, 1.3413438698990297, 1.3313017002205774, 1.3319920031987205},
      {0.3, 3.0516450619143556, 3.6045446307396927, 3.312777103698786, 3.2950495049504953},
      {0.5, 15.747671635134914, 42.80621086685219, 31.8850450643558, 26.000000000000007},
  };
  const auto thomas = make("thomas", 0.0, 0.0);
  const auto zarraga = make("zarraga", 0.62, 0.0);
  const auto boyer = make("boyer", 0.585, 0.0);
  // boyer with every constant changed: c* 0.6, mu1 0.3, mu2 0.8, I0 0.01.
  const auto custom = make("boyer", {{"c_star", 0.6}, {"mu1", 0.3}, {"mu2", 0.8}, {"I0", 0.01}});
  for (const Row& r : rows) {
    SCOPED_TRACE("c = " + std::to_string(r.c));
    EXPECT_NEAR(thomas->relative_viscosity(r.c) / r.thomas, 1.0, 1e-13);
    EXPECT_NEAR(zarraga->relative_viscosity(r.c) / r.zarraga, 1.0, 1e-13);
    EXPECT_NEAR(boyer->relative_viscosity(r.c) / r.boyer, 1.0, 1e-13);
    EXPECT_NEAR(custom->relative_viscosity(r.c) / r.boyer_custom, 1.0, 1e-13);
  }
  // Hand-computed at c = 0.3 (REFERENCES.md section 6, 8 digits).
  EXPECT_NEAR(thomas->relative_viscosity(0.3), 3.0516451, 5e-8);
  EXPECT_NEAR(zarraga->relative_viscosity(0.3), 3.6045446, 5e-8);
  EXPECT_NEAR(boyer->relative_viscosity(0.3), 3.3127771, 5e-8);
  // The defaults of the named make() are the published constants.
  const auto by_default = make("boyer", std::vector<Parameter>{});
  EXPECT_EQ(by_default->relative_viscosity(0.3), boyer->relative_viscosity(0.3));
  EXPECT_EQ(make("zarraga", std::vector<Parameter>{})->critical_concentration(), 0.62);
  EXPECT_EQ(by_default->critical_concentration(), 0.585);
}

// The dilute limits as the formulas give them. Thomas's correlation does not pass through
// the pure fluid: mu_r(0) = 1.00273, slope 2.5 + 16.6 * 0.00273 = 2.545318. Zarraga's slope
// is 3/c* - 2.34 (2.4987 at 0.62); boyer's is 5/2 (the mu_c term is O(c^2)).
TEST(ClosureLawsOfOtherCodes, DiluteLimits) {
  const Value thomas = make("thomas", 0, 0)->evaluate(0.0);
  EXPECT_DOUBLE_EQ(thomas.relative_viscosity, 1.00273);
  EXPECT_NEAR(thomas.derivative, 2.545318, 1e-15);
  const Value zarraga = make("zarraga", 0.62, 0)->evaluate(0.0);
  EXPECT_DOUBLE_EQ(zarraga.relative_viscosity, 1.0);
  EXPECT_NEAR(zarraga.derivative, 3.0 / 0.62 - 2.34, 1e-14);
  const Value boyer = make("boyer", 0.585, 0)->evaluate(0.0);
  EXPECT_DOUBLE_EQ(boyer.relative_viscosity, 1.0);
  EXPECT_NEAR(boyer.derivative, 2.5, 1e-14);
}

std::vector<double> grid(double end) {
  std::vector<double> c;
  for (int i = 1; i < 50; ++i) c.push_back(end * i / 50.0);
  if (end < 1.0) {
    for (double gap = 1e-1; gap >= 1e-6; gap /= 10) c.push_back(end * (1 - gap));
  }
  return c;
}

// dmu_r/dc against central differences over the domain, up to 1e-6 c* below c*: step 1e-4
// of the smallest length on which the law changes (distance to c*, to 0, mu/mu'), truncation
// ~1e-8 relative, tolerance 1e-6 (as ClosureLaws.DerivativeMatchesFiniteDifferences...).
TEST(ClosureLawsOfOtherCodes, DerivativeMatchesFiniteDifferences) {
  std::vector<std::unique_ptr<Closure>> laws;
  laws.push_back(make("thomas", 0, 0));
  laws.push_back(make("zarraga", 0.62, 0));
  laws.push_back(make("zarraga", 0.75, 0));
  laws.push_back(make("boyer", 0.585, 0));
  laws.push_back(make("boyer", {{"c_star", 0.64}, {"mu1", 0.1}, {"mu2", 1.5}, {"I0", 0.3}}));
  int checked = 0;
  for (const auto& law : laws) {
    const double c_star = law->critical_concentration();
    for (double c : grid(std::isfinite(c_star) ? c_star : 0.9)) {
      SCOPED_TRACE(law->model() + " c* = " + std::to_string(c_star) + " c = " + std::to_string(c));
      const Value at = law->evaluate(c);
      const double distance = std::min({std::isfinite(c_star) ? c_star - c : 1.0, c,
                                        at.relative_viscosity / at.derivative});
      const double fd = central_difference([&](double x) { return law->relative_viscosity(x); },
                                           c, 1e-4 * distance);
      EXPECT_NEAR(fd / at.derivative, 1.0, 1e-6);
      EXPECT_GT(at.derivative, 0.0);  // strictly increasing
      ++checked;
    }
  }
  EXPECT_GT(checked, 260);
}

// d/dc* (the fit's Jacobian) of zarraga and boyer against central differences in c*.
TEST(ClosureLawsOfOtherCodes, CriticalConcentrationDerivativeMatchesFiniteDifferences) {
  for (const std::string model : {"zarraga", "boyer"}) {
    const double c_star = model == "zarraga" ? 0.62 : 0.585;
    for (double c : grid(c_star)) {
      SCOPED_TRACE(model + " c = " + std::to_string(c));
      const LawDerivatives d = law_derivatives(model, c, c_star, 0.0);
      EXPECT_EQ(d.d_A, 0.0);
      const double h = 1e-4 * std::min(c_star - c, d.value / std::fabs(d.d_c_star));
      const double fd = central_difference(
          [&](double cs) { return law_derivatives(model, c, cs, 0.0).value; }, c_star, h);
      EXPECT_NEAR(fd / d.d_c_star, 1.0, 1e-6);
    }
  }
  const LawDerivatives t = law_derivatives("thomas", 0.4, 0.0, 0.0);
  EXPECT_EQ(t.d_c_star, 0.0);
  EXPECT_EQ(t.d_A, 0.0);
}

// At and past c* the new laws behave as the paper's: zarraga and boyer diverge at c*, so c >=
// c* is a DomainError unless regularised (then the C1 tangent line); thomas has no c* and is
// finite for every c >= 0 (like einstein): its domain never ends.
TEST(ClosureLawsOfOtherCodes, EdgesAtAndPastCriticalConcentration) {
  for (const std::string model : {"zarraga", "boyer"}) {
    SCOPED_TRACE(model);
    const auto law = make(model, std::vector<Parameter>{});
    const double c_star = law->critical_concentration();
    EXPECT_THROW(law->evaluate(c_star), DomainError);
    EXPECT_THROW(law->evaluate(0.9), DomainError);
    EXPECT_THROW(law->evaluate(-0.1), DomainError);
    EXPECT_TRUE(std::isfinite(law->relative_viscosity(std::nextafter(c_star, 0.0))));
    const double cap = 0.95 * c_star;
    const auto reg = law->regularized(cap);
    const Value at_cap = law->evaluate(cap);
    EXPECT_EQ(reg->evaluate(0.5 * cap).relative_viscosity, law->evaluate(0.5 * cap).relative_viscosity);
    EXPECT_DOUBLE_EQ(reg->evaluate(0.9).relative_viscosity,
                     at_cap.relative_viscosity + at_cap.derivative * (0.9 - cap));
    EXPECT_EQ(reg->evaluate(0.9).derivative, at_cap.derivative);
    EXPECT_THROW(law->regularized(c_star), suspension::InputError);
  }
  const auto thomas = make("thomas", 0, 0);
  EXPECT_EQ(thomas->critical_concentration(), inf);
  EXPECT_EQ(thomas->domain_end(), inf);
  EXPECT_NEAR(thomas->relative_viscosity(0.6), 63.89, 0.005);  // REFERENCES.md section 0 table
  EXPECT_TRUE(std::isfinite(thomas->relative_viscosity(1.0)));
  // Thomas grows like e^(16.6 c); a cap makes it linear past c_cap like any other law.
  const auto capped = thomas->regularized(0.6);
  EXPECT_DOUBLE_EQ(capped->evaluate(0.7).derivative, thomas->evaluate(0.6).derivative);
}

TEST(ClosureLawsOfOtherCodes, ParametersAndErrors) {
  EXPECT_TRUE(make("thomas", 0, 0)->parameters().empty());
  ASSERT_EQ(make("zarraga", 0.62, 0)->parameters().size(), 1u);
  const auto boyer = make("boyer", 0.585, 0)->parameters();
  ASSERT_EQ(boyer.size(), 4u);
  EXPECT_EQ(boyer[0].name, "c_star");
  EXPECT_EQ(boyer[1].name, "mu1");
  EXPECT_EQ(boyer[1].value, 0.32);
  EXPECT_EQ(boyer[2].name, "mu2");
  EXPECT_EQ(boyer[2].value, 0.7);
  EXPECT_EQ(boyer[3].name, "I0");
  EXPECT_EQ(boyer[3].value, 0.005);
  // Named parameters: unknown names, bad values and missing required ones are InputErrors.
  try {
    make("zarraga", {{"A", 2.5}});
    FAIL();
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), "A");
    EXPECT_NE(e.allowed().find("c_star"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make("boyer", {{"I0", -1.0}}), suspension::InputError);
  EXPECT_THROW(make("boyer", {{"mu2", inf}}), suspension::InputError);
  try {
    make("maron-pierce", std::vector<Parameter>{});
    FAIL();
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), "c_star");
  }
  EXPECT_EQ(make("maron-pierce", {{"c_star", 0.77}})->relative_viscosity(0.3),
            make("maron-pierce", 0.77, 2.0)->relative_viscosity(0.3));
  // A takes the dimension's Einstein coefficient by default.
  EXPECT_EQ(make("einstein", {}, Dimension::three)->relative_viscosity(0.1), 1.25);
  EXPECT_EQ(model_dimension("thomas"), Dimension::three);
  EXPECT_EQ(model_dimension("zarraga"), Dimension::three);
  EXPECT_EQ(model_dimension("boyer"), Dimension::three);
  EXPECT_EQ(model_dimension("maron-pierce"), Dimension::two);
  // The valid range of a closure made by name is its domain [0, c*).
  EXPECT_EQ(valid_range(*make("boyer", 0.585, 0)).hi, 0.585);
  EXPECT_EQ(valid_range(*make("thomas", 0, 0)).hi, inf);
  EXPECT_EQ(valid_range(*make("thomas", 0, 0)).lo, 0.0);
}

// A table drawn from boyer is fitted back by boyer (c* only; mu1, mu2, I0 fixed at theirs).
TEST(ClosureLawsOfOtherCodes, FitRecoversCriticalConcentration) {
  FitData data;
  const auto truth = make("boyer", 0.6, 0);
  for (double c = 0.05; c < 0.56; c += 0.05) {
    data.c.push_back(c);
    data.mu_r.push_back(truth->relative_viscosity(c));
    data.sigma.push_back(0.01 * data.mu_r.back());
  }
  FitOptions options;
  options.bootstrap_samples = 0;
  const auto fits = fit_models(data, options, {"boyer", "zarraga", "thomas", "maron-pierce"});
  ASSERT_EQ(fits.size(), 4u);
  EXPECT_EQ(fits.front().model(), "boyer");
  EXPECT_NEAR(fits.front().closure->critical_concentration(), 0.6, 1e-8);
  EXPECT_LT(fits.front().statistics.chi2, 1e-10);
  // The default set is the five laws fitted before (the 3D laws only when named).
  EXPECT_EQ(fit_models(data, options).size(), 5u);
}

}  // namespace
