// Stiff and extreme cases (issue 4): mu0 1e-3..1 Pa s, E' 1e9..1e11 Pa, long times, tip
// screen-out, near-wellbore screen-out, stop on screen-out.
#include <gtest/gtest.h>

#include <cmath>

#include "cases.hpp"

using namespace frac1d_test;

// Viscosity and modulus over their ranges, clean fluid: every run completes, stays finite
// and positive, balanced, and matches Nordgren to 2e-5 (40 cells; the error is the same
// dimensionless problem's, ~1e-5 at 40 cells).
TEST(Frac1dExtreme, ViscosityAndModulusRanges) {
  const Nordgren exact;
  for (double mu : {1e-3, 1.0}) {
    for (double modulus : {1e9, 1e11}) {
      Params p = nordgren_case(40, 1e-8);
      p.viscosity = mu;
      p.plane_strain_modulus = modulus;
      const Result r = run(p);
      ASSERT_EQ(r.status, Status::completed) << mu << " " << modulus << ": " << r.message;
      ASSERT_TRUE(finite_history(r));
      EXPECT_GT(r.min_width, 0.0);
      EXPECT_LT(r.volume_balance_error, 1e-12);
      EXPECT_LT(relative(r.history.length.back(), exact.length(p, mu, 100.0)), 2e-5)
          << mu << " " << modulus;
      EXPECT_LT(relative(r.history.inlet_width.back(), exact.width(p, mu, 100.0)), 2e-5)
          << mu << " " << modulus;
    }
  }
}

// t = 1e5 s without leak-off, from t0 = 0.1 s (six decades): completes, Nordgren to 2e-5.
TEST(Frac1dExtreme, LongTime) {
  Params p = nordgren_case(40, 1e-8);
  p.schedule = {{1e5, 0.0, 0.02}};
  p.start_time = 0.1;
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  const Nordgren exact;
  EXPECT_LT(relative(r.history.length.back(), exact.length(p, p.viscosity, 1e5)), 2e-5);
  EXPECT_LT(r.volume_balance_error, 1e-12);
}

namespace {

// Tip screen-out: pad, then a 0.3 slurry of 0.6 mm proppant (bridging below 1.8 mm) in a
// 0.5 Pa s gel, leak-off 2e-4 m/s^0.5. With the smeared (muscl) front the proppant reaches
// the narrow tip region first and bridges at ~0.8 l, then leak-off packs the slurry behind
// the bridge. With the sharp (front-tracking) front the pad keeps the proppant out of the
// narrow tip, and leak-off packs the front cell first (~155 s). Either way the front is
// arrested.
Params tip_screenout(ScreenoutAction action, ProppantScheme scheme = ProppantScheme::muscl) {
  Params p;
  p.proppant_scheme = scheme;
  p.schedule = {{100.0, 0.0, 0.02}, {600.0, 0.3, 0.02}};
  p.viscosity = 0.5;
  p.leakoff_coefficient = 2e-4;
  p.proppant_diameter = 6e-4;
  p.max_concentration = 0.7;
  p.closure = law("maron-pierce", 0.77, 0.7);
  p.cells = 60;
  p.output_times = {100, 300, 600};
  p.on_screenout = action;
  return p;
}

}  // namespace

// Tip screen-out, going on: bridging then packing recorded (time, place) in the front half
// of the fracture; after packing l stops and the inlet net pressure rises (the TSO
// signature); 0 <= c <= c_max (to the tolerance); no NaN; no width below -5e-9 m (the raw state dips below zero
// only in drained, closed cells, by the local error tolerance over the smallest graded tip
// cell: 2 % of the closed width, measured);
// balances to 1e-10.
TEST(Frac1dExtreme, TipScreenoutGoesOn) {
  const Params p = tip_screenout(ScreenoutAction::keep_going);
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  ASSERT_TRUE(finite_history(r));
  ASSERT_GE(r.screenouts.size(), 2u);
  EXPECT_EQ(r.screenouts[0].kind, "bridging");
  const Screenout* packing = nullptr;
  for (const auto& s : r.screenouts)
    if (s.kind == "packing" && !packing) packing = &s;
  ASSERT_NE(packing, nullptr);
  EXPECT_GT(packing->time, r.screenouts[0].time);
  EXPECT_GT(packing->time, 100.0);
  const History& h = r.history;
  std::size_t k = 0;
  while (h.time[k] < packing->time) ++k;
  const double l_at = h.length[k];
  EXPECT_GT(r.screenouts[0].position, 0.5 * l_at);
  EXPECT_GT(packing->position, 0.5 * l_at);
  EXPECT_LE(packing->position, l_at);
  EXPECT_DOUBLE_EQ(h.length.back(), l_at);  // arrested
  EXPECT_GT(h.inlet_net_pressure.back(), 1.5 * h.inlet_net_pressure[k]);
  EXPECT_GT(r.min_width, -5e-9);  // graded tip cells (leak-off): atol over a smaller A dx
  // c = M / max(V, closed volume): in a drained cell an atol-sized M (1e-14 m^3) over the
  // closed volume (~1e-7 m^3) reads ~1e-7.
  EXPECT_GT(r.min_concentration, -1e-6);
  EXPECT_LT(r.max_concentration, p.max_concentration + 1e-6);
  EXPECT_LT(r.volume_balance_error, 1e-10);
  EXPECT_LT(r.proppant_balance_error, 1e-10);
}

// The same with on_screenout = stop: stops at the first screen-out (the bridging) with a
// message that says so, and keeps the history computed up to there.
// Front tracking: the sharp front packs (c = c_max by leak-off) before it bridges; the
// front is arrested there, the inlet pressure rises, the balances hold; and with
// on_screenout = stop the run stops at the packing with a message naming it.
TEST(Frac1dExtreme, TipScreenoutWithASharpFront) {
  const Params p = tip_screenout(ScreenoutAction::keep_going, ProppantScheme::front_tracking);
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  ASSERT_TRUE(finite_history(r));
  ASSERT_FALSE(r.screenouts.empty());
  EXPECT_EQ(r.screenouts[0].kind, "packing");
  const History& h = r.history;
  std::size_t k = 0;
  while (h.time[k] < r.screenouts[0].time) ++k;
  EXPECT_GT(r.screenouts[0].position, 0.5 * h.length[k]);
  EXPECT_DOUBLE_EQ(h.length.back(), h.length[k]);  // arrested
  EXPECT_GT(h.inlet_net_pressure.back(), 1.5 * h.inlet_net_pressure[k]);
  EXPECT_GT(r.min_width, -1e-9);
  EXPECT_LT(r.max_concentration, p.max_concentration + 1e-6);
  EXPECT_LT(r.volume_balance_error, 1e-10);
  EXPECT_LT(r.proppant_balance_error, 1e-10);
  const Result stopped = run(tip_screenout(ScreenoutAction::stop, ProppantScheme::front_tracking));
  EXPECT_EQ(stopped.status, Status::screened_out);
  EXPECT_NE(stopped.message.find("screen-out (packing"), std::string::npos) << stopped.message;
}

TEST(Frac1dExtreme, TipScreenoutStops) {
  const Result r = run(tip_screenout(ScreenoutAction::stop));
  EXPECT_EQ(r.status, Status::screened_out);
  EXPECT_NE(r.message.find("screen-out"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("bridging"), std::string::npos) << r.message;
  ASSERT_EQ(r.screenouts.size(), 1u);
  EXPECT_DOUBLE_EQ(r.history.time.back(), r.screenouts[0].time);
  EXPECT_GT(r.history.time.size(), 10u);
}

// A slurry too thick for the inlet width from the start: the proppant bridges at the inlet
// (x = 0), packs the first cell and the run stops -- the injection cannot go on -- with a
// clear message; the balances held up to there.
TEST(Frac1dExtreme, NearWellboreScreenout) {
  Params p;
  p.schedule = {{100.0, 0.5, 0.02}};
  p.proppant_diameter = 2e-3;  // bridging width 6 mm > the inlet width early on
  p.max_concentration = 0.6;
  p.closure = law("maron-pierce", 0.77, 0.6);
  p.cells = 40;
  const Result r = run(p);
  EXPECT_EQ(r.status, Status::screened_out);
  EXPECT_NE(r.message.find("near-wellbore"), std::string::npos) << r.message;
  ASSERT_FALSE(r.screenouts.empty());
  EXPECT_EQ(r.screenouts.front().kind, "bridging");
  EXPECT_DOUBLE_EQ(r.screenouts.front().position, 0.0);
  EXPECT_LT(r.volume_balance_error, 1e-10);
  EXPECT_LT(r.history.time.back(), 100.0);
}
