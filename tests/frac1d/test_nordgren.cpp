// Nordgren's zero-leak-off similarity solution: the constants from our own ODE integration,
// and frac1d against it.
#include <gtest/gtest.h>

#include <cmath>

#include "cases.hpp"

using namespace frac1d_test;

// The similarity constants, solved here from (f^4)'' = f/5 - (4/5) xi f' by RK4 from the tip.
// Against REFERENCES.md (own calc, 6 digits: f(0) = 0.834943, int f = 0.628898; quoted
// constants 0.6646, 2.5435 to 4-5 digits): tolerance = half a unit of the last quoted digit.
TEST(NordgrenSimilarity, ConstantsFromTheOde) {
  const NordgrenSimilarity s(4000);
  EXPECT_NEAR(s.tip_value(), 0.834943, 5e-7);
  EXPECT_NEAR(s.integral(), 0.628898, 5e-7);
  EXPECT_NEAR(s.length_constant(), 0.6646, 5e-5);
  EXPECT_NEAR(s.width_constant(), 2.5435, 5e-5);
}

// RK4 in sigma = (1 - xi)^(1/3) is regular at the tip: the constants converge at fourth order
// (each halving of the step cuts the change by ~16; tolerance: at least 10, i.e. order > 3.3).
TEST(NordgrenSimilarity, FourthOrderConvergence) {
  const double c1 = NordgrenSimilarity(50).integral();
  const double c2 = NordgrenSimilarity(100).integral();
  const double c3 = NordgrenSimilarity(200).integral();
  EXPECT_GT(std::abs(c1 - c2) / std::abs(c2 - c3), 10.0);
}

// The table satisfies the once-integrated ODE (residual by finite differences of the stored
// f, independent of the RK stages): 1e-9 relative at 4000 steps (5-point differences, h^4).
TEST(NordgrenSimilarity, SatisfiesTheFirstIntegral) {
  EXPECT_LT(NordgrenSimilarity(4000).max_first_integral_residual(), 1e-9);
  EXPECT_LT(NordgrenSimilarity(200).max_first_integral_residual(), 1e-5);
}

// The profile shape w(x)/w(0) against REFERENCES.md (own calc, 3 digits): 0.966 at 0.1,
// 0.891 at 0.3, 0.798 at 0.5, 0.674 at 0.7, 0.468 at 0.9; tolerance 1e-3 (the digits given).
TEST(NordgrenSimilarity, ProfileShape) {
  const NordgrenSimilarity s;
  const double xi[] = {0.1, 0.3, 0.5, 0.7, 0.9};
  const double ratio[] = {0.966, 0.891, 0.798, 0.674, 0.468};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s.profile(xi[k]) / s.tip_value(), ratio[k], 1e-3);
  EXPECT_NEAR(s.tail_integral(0.0), s.integral(), 1e-15);
  EXPECT_EQ(s.profile(1.0), 0.0);
}

// frac1d against Nordgren at T = 100 s (four decades after the start): with 100 cells the
// measured errors are ~8e-7 (l) and ~1.1e-6 (w0), second order in the cell size
// (frac1d/results/work_precision.txt). Tolerance 4e-6: a few times that, still 100x below
// what a first-order tip treatment gives at this resolution (~3e-4).
TEST(Frac1dNordgren, LengthAndInletWidth) {
  const Params p = nordgren_case(100, 1e-9);
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  const Nordgren exact;
  const double t = r.history.time.back();
  EXPECT_DOUBLE_EQ(t, 100.0);
  EXPECT_LT(relative(r.history.length.back(), exact.length(p, p.viscosity, t)), 4e-6);
  EXPECT_LT(relative(r.history.inlet_width.back(), exact.width(p, p.viscosity, t)), 4e-6);
  // net pressure is E' w(0)/(2h) exactly
  EXPECT_DOUBLE_EQ(r.history.inlet_net_pressure.back(),
                   p.plane_strain_modulus * r.history.inlet_width.back() / (2.0 * p.height));
  EXPECT_LT(r.volume_balance_error, 1e-12);
}

// Self-similarity along the whole run, not only at T: l(t) t^(-4/5) is constant to the same
// discretisation error at every recorded step after t = 1 s (tolerance 1e-5).
TEST(Frac1dNordgren, SelfSimilarHistory) {
  const Params p = nordgren_case(100, 1e-9);
  const Result r = run(p);
  const Nordgren exact;
  for (std::size_t k = 0; k < r.history.time.size(); ++k) {
    const double t = r.history.time[k];
    if (t < 1.0) continue;
    ASSERT_LT(relative(r.history.length[k], exact.length(p, p.viscosity, t)), 1e-5) << t;
    ASSERT_LT(relative(r.history.inlet_width[k], exact.width(p, p.viscosity, t)), 1e-5) << t;
  }
}

// The width profile at T against f(xi)/f(0) at the cell centres (cell means there): the
// tip-cell mean differs from its centre value by the asymptote's 6%, so the check skips the
// tip cell; elsewhere 2e-3 (the O(dx^2) difference between a cell mean and a point value).
TEST(Frac1dNordgren, WidthProfile) {
  Params p = nordgren_case(100, 1e-9);
  p.output_times = {100.0};
  const Result r = run(p);
  ASSERT_EQ(r.profiles.size(), 1u);
  const Profile& pr = r.profiles.front();
  const Nordgren exact;
  const double w0 = exact.width(p, p.viscosity, 100.0);
  const double f0 = exact.similarity.tip_value();
  for (std::size_t i = 0; i + 1 < pr.x.size(); ++i) {
    const double xi = pr.x[i] / pr.length;
    EXPECT_NEAR(pr.width[i] / w0, exact.similarity.profile(xi) / f0, 2e-3) << xi;
  }
}

// Observed order of convergence in the cell size at a tight tolerance: between 1.7 and 2.3
// on 50 -> 100 -> 200 cells (measured ~1.95-2.0; the report has the full table).
TEST(Frac1dNordgren, SecondOrderInSpace) {
  const Nordgren exact;
  double previous_l = 0, previous_w = 0;
  for (int cells : {50, 100, 200}) {
    const Params p = nordgren_case(cells, 1e-10);
    const Result r = run(p);
    const double el = relative(r.history.length.back(), exact.length(p, p.viscosity, 100.0));
    const double ew = relative(r.history.inlet_width.back(), exact.width(p, p.viscosity, 100.0));
    if (previous_l > 0) {
      EXPECT_GT(std::log2(previous_l / el), 1.7) << cells;
      EXPECT_LT(std::log2(previous_l / el), 2.3) << cells;
      EXPECT_GT(std::log2(previous_w / ew), 1.7) << cells;
      EXPECT_LT(std::log2(previous_w / ew), 2.3) << cells;
    }
    previous_l = el;
    previous_w = ew;
  }
}

// The discrete solution forgets where it started: from t0 = 1e-4 s or 1 s the state at T
// agrees to 1e-6 (the similarity solution is an attractor; the start only sets t0).
TEST(Frac1dNordgren, IndependentOfTheStartTime) {
  Params a = nordgren_case(50, 1e-9), b = a;
  a.start_time = 1e-4;
  b.start_time = 1.0;
  const Result ra = run(a), rb = run(b);
  EXPECT_LT(relative(ra.history.length.back(), rb.history.length.back()), 1e-6);
  EXPECT_LT(relative(ra.history.inlet_width.back(), rb.history.inlet_width.back()), 1e-6);
}

// A fluid-only schedule without leak-off solves cells + 1 unknowns (volumes and l): no
// concentration equation, no leak-off terms.
TEST(Frac1dNordgren, OnlyWhatTheSceneNeeds) {
  const Result r = run(nordgren_case(40, 1e-6));
  EXPECT_EQ(r.statistics.unknowns, 41);
  EXPECT_TRUE(r.screenouts.empty());
  EXPECT_EQ(r.history.fracture_proppant.back(), 0.0);
  EXPECT_EQ(r.history.leaked_volume.back(), 0.0);
}
