// Proppant transport: uniform slurry = Nordgren with mu0 mu_r(c0) (closure library laws),
// the stiff Maron-Pierce case, the limited scheme's bounds, the proppant balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cases.hpp"

using namespace frac1d_test;

namespace {

// A uniform slurry from t = 0 with bridging off (a PKN tip is always narrower than k d_p, so
// with bridging the proppant would stop short of the tip and c would not stay uniform).
Params uniform_slurry(const std::string& model, double c_star, double c0, double c_max) {
  Params p = nordgren_case(100, 1e-9);
  p.schedule = {{100.0, c0, 0.02}};
  p.max_concentration = c_max;
  p.closure = law(model, c_star, c_max);
  p.bridging_factor = 0.0;
  p.start_time = 0.01;
  p.output_times = {50.0, 100.0};
  return p;
}

}  // namespace

// Uniform injected concentration c0: c stays c0 everywhere and the fracture is Nordgren's
// with mu = mu0 mu_r(c0). Same tolerance as the clean case (4e-6): the discretisation is
// the same, the viscosity only rescales l and w.
TEST(Frac1dProppant, UniformSlurryIsNordgrenWithTheSlurryViscosity) {
  const Nordgren exact;
  struct Case {
    const char* model;
    double c_star, c0;
  };
  for (const Case c : {Case{"einstein", 0.0, 0.4}, Case{"maron-pierce", 0.77, 0.5},
                       Case{"krieger-dougherty", 0.67, 0.3}}) {
    const Params p = uniform_slurry(c.model, c.c_star, c.c0, 0.6);
    const Result r = run(p);
    ASSERT_EQ(r.status, Status::completed) << c.model << ": " << r.message;
    const double mu = p.viscosity * suspension::closure::make(c.model, c.c_star, 2.0)
                                        ->relative_viscosity(c.c0);
    EXPECT_LT(relative(r.history.length.back(), exact.length(p, mu, 100.0)), 4e-6) << c.model;
    EXPECT_LT(relative(r.history.inlet_width.back(), exact.width(p, mu, 100.0)), 4e-6) << c.model;
    for (const Profile& pr : r.profiles)
      for (double conc : pr.concentration) ASSERT_NEAR(conc, c.c0, 1e-6) << c.model;
    EXPECT_LT(r.proppant_balance_error, 1e-12);
    EXPECT_LT(r.volume_balance_error, 1e-12);
    // the proppant that entered is the schedule's: q0 c0 t
    EXPECT_NEAR(r.history.injected_proppant.back(), 0.02 * c.c0 * 100.0, 1e-9);
  }
}

// Stiff: c0 = 0.75 with Maron-Pierce c* = 0.77, mu_r = (1 - 0.75/0.77)^-2 = 1482. Runs to the
// end, c stays 0.75 (raw state within 1e-5, below c_max = 0.76), Nordgren with 1482 mu0 to
// 1e-5 (the l'^-1/5 viscosity scaling is the check; 60 cells).
TEST(Frac1dProppant, StiffMaronPierceNearCStar) {
  Params p = uniform_slurry("maron-pierce", 0.77, 0.75, 0.76);
  p.cells = 60;
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  ASSERT_TRUE(finite_history(r));
  const double mu_r = std::pow(1.0 - 0.75 / 0.77, -2.0);
  EXPECT_NEAR(mu_r, 1482.0, 1.0);
  const Nordgren exact;
  EXPECT_LT(relative(r.history.length.back(), exact.length(p, mu_r * p.viscosity, 100.0)), 1e-5);
  EXPECT_LT(relative(r.history.inlet_width.back(), exact.width(p, mu_r * p.viscosity, 100.0)), 1e-5);
  EXPECT_GT(r.min_concentration, 0.75 - 1e-5);
  EXPECT_LT(r.max_concentration, 0.75 + 1e-5);
  EXPECT_TRUE(r.screenouts.empty());
}

// Pad, then the stiff slurry: a viscosity jump x1482 travels down the fracture. Runs, keeps
// 0 <= c <= 0.75 (raw state: -1e-8 .. 0.75 (1 + 10 rtol), see the next test), holds
// both balances to 1e-10, and the proppant front stays behind the tip.
TEST(Frac1dProppant, PadThenStiffSlurry) {
  Params p = uniform_slurry("maron-pierce", 0.77, 0.75, 0.76);
  p.schedule = {{30.0, 0.0, 0.02}, {100.0, 0.75, 0.02}};
  p.rtol = 1e-6;
  p.atol = 1e-10;
  p.start_time = 0.0;
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  ASSERT_TRUE(finite_history(r));
  EXPECT_GT(r.min_concentration, -1e-8);
  EXPECT_LT(r.max_concentration, 0.75 * (1 + 10 * p.rtol));
  EXPECT_LT(r.volume_balance_error, 1e-10);
  EXPECT_LT(r.proppant_balance_error, 1e-10);
  EXPECT_GT(r.min_width, 0.0);
  const double front = r.history.proppant_front.back(), l = r.history.length.back();
  EXPECT_GT(front, 0.2 * l);
  EXPECT_LT(front, l);
  // The slurry stage's pressure: higher than the pad's at the switch (the viscosity law acts).
  std::size_t at_switch = 0;
  while (r.history.time[at_switch] < 30.0) ++at_switch;
  EXPECT_GT(r.history.inlet_net_pressure.back(), 2.0 * r.history.inlet_net_pressure[at_switch]);
}

// The limited upwind scheme on a decreasing schedule (0 -> 0.3 -> 0.1): no leak-off, so c can
// only be transported, never concentrated. The semi-discrete scheme makes no new extrema;
// BDF time stepping is not TVD, so over- and undershoots of the order of the tolerance
// remain: the raw state stays within [-1e-8, 0.3 (1 + 10 rtol)].
// Also: the scheduled proppant entered (q0 sum c_k dt_k) is all in the fracture.
TEST(Frac1dProppant, LimitedAdvectionMakesNoNewExtrema) {
  Params p = uniform_slurry("maron-pierce", 0.77, 0.3, 0.6);
  p.schedule = {{20.0, 0.0, 0.02}, {60.0, 0.3, 0.02}, {100.0, 0.1, 0.02}};
  p.rtol = 1e-6;
  p.atol = 1e-10;
  p.start_time = 0.0;
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  EXPECT_GT(r.min_concentration, -1e-8);
  EXPECT_LT(r.max_concentration, 0.3 * (1 + 10 * p.rtol)) << r.max_concentration - 0.3;
  const double scheduled = 0.02 * (0.3 * 40.0 + 0.1 * 40.0);
  EXPECT_NEAR(r.history.scheduled_proppant.back(), scheduled, 1e-12);
  EXPECT_NEAR(r.history.injected_proppant.back(), scheduled, 1e-9);
  EXPECT_NEAR(r.history.fracture_proppant.back(), scheduled, 1e-9);
  // two stage changes, each a re-initialisation
  EXPECT_EQ(r.statistics.reinitializations, 2);
}

// Every output holds the balances (not only the end): injected = fracture + leaked and
// entered = in fracture, to 1e-12 relative (they are kept by every Newton iterate).
TEST(Frac1dProppant, BalancesAtEveryOutput) {
  Params p = uniform_slurry("krieger-dougherty", 0.67, 0.3, 0.6);
  p.schedule = {{20.0, 0.0, 0.02}, {100.0, 0.3, 0.02}};
  p.leakoff_coefficient = 5e-5;
  p.rtol = 1e-6;
  p.atol = 1e-10;
  p.start_time = 0.0;
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  const History& h = r.history;
  for (std::size_t k = 0; k < h.time.size(); ++k) {
    ASSERT_NEAR(h.fracture_volume[k] + h.leaked_volume[k], h.injected_volume[k],
                1e-12 * h.injected_volume[k]) << h.time[k];
    ASSERT_NEAR(h.fracture_proppant[k], h.injected_proppant[k],
                1e-12 * std::max(h.injected_proppant[k], 1e-6)) << h.time[k];
  }
  EXPECT_GT(h.leaked_volume.back(), 0.0);
  // leak-off concentrates the slurry: c rises above the injected 0.3 somewhere
  EXPECT_GT(r.max_concentration, 0.3);
}
