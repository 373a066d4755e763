// Carter leak-off: the large-leak-off limit l = q0 sqrt(t)/(pi C_L h), the exposure-time
// bookkeeping, and the volume balance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cases.hpp"

using namespace frac1d_test;

namespace {

Params carter_case(double leakoff, double t_end, int cells = 60) {
  Params p = nordgren_case(cells, 1e-7);
  p.schedule = {{t_end, 0.0, 0.02}};
  p.leakoff_coefficient = leakoff;
  p.atol = 1e-10;
  p.start_time = 0.0;
  return p;
}

double carter_length(const Params& p, double t) {
  return p.schedule.front().rate * std::sqrt(t) /
         (std::numbers::pi * p.leakoff_coefficient * p.height);
}

}  // namespace

// Large leak-off: the fracture stores a fraction ~ w/(4 C_L sqrt t) of the injected volume
// and l approaches the Carter limit from below as that fraction falls. Checks:
//  * l/l_Carter - 1 is negative and smaller in size than 2x the stored fraction;
//  * doubling C_L brings l closer to the limit by ~2^(5/4) = 2.4 (stored fraction ~
//    C_L^-5/4), accepted in [1.9, 3] (120 cells: in this leak-off-dominated regime the
//    spatial error converges at ~1.4 only -- the leak-off tip layer is not resolved -- and
//    is still ~0.03 % at 120 cells);
//  * at C_L = 2e-3 m/s^0.5, t = 1e4 s: within 0.5 %.
TEST(Frac1dLeakoff, CarterLimit) {
  double previous = 0;
  for (double leakoff : {1e-3, 2e-3}) {
    const Params p = carter_case(leakoff, 1e4, 120);
    const Result r = run(p);
    ASSERT_EQ(r.status, Status::completed) << r.message;
    const double t = r.history.time.back();
    const double deviation = r.history.length.back() / carter_length(p, t) - 1.0;
    const double stored = r.history.fracture_volume.back() / r.history.injected_volume.back();
    EXPECT_LT(deviation, 0.0);
    EXPECT_LT(-deviation, 2.0 * stored) << leakoff;
    if (previous != 0) {
      EXPECT_GT(previous / deviation, 1.9);
      EXPECT_LT(previous / deviation, 3.0);
      EXPECT_LT(-deviation, 5e-3);
    }
    previous = deviation;
  }
}

// The integrated leaked volume agrees with its closed form int_0^l 4 h C_L sqrt(t - tau) dx
// computed from the tracked exposure time (tau(x) of the front's actual path): to 2e-3
// relative (both carry the O(dx^2) error of the exposure field and the cell quadrature).
// And the volume balance holds to 1e-12 at every step.
TEST(Frac1dLeakoff, LeakedVolumeMatchesTheExposureField) {
  const Params p = carter_case(2e-4, 2000.0);
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  const History& h = r.history;
  EXPECT_NEAR(h.leaked_volume.back() / h.leaked_volume_closed_form.back(), 1.0, 2e-3);
  EXPECT_LT(r.volume_balance_error, 1e-12);
  EXPECT_GT(h.leaked_volume.back(), 0.3 * h.injected_volume.back());
  // leak-off slows the fracture down against Nordgren's
  const Nordgren exact;
  EXPECT_LT(h.length.back(), exact.length(p, p.viscosity, 2000.0));
}

// Exposure time for a front l ~ t^(1/2) (the Carter limit) is t (1 - xi^2): exact in the
// tracked field to the discretisation (checked through the leaked volume's closed form,
// which for this tau is q0 t exactly when storage vanishes) -- and a run with C_L = 0 has no
// exposure unknowns: cells + 1.
TEST(Frac1dLeakoff, OnlyWithLeakoff) {
  Params p = carter_case(0.0, 100.0, 30);
  EXPECT_EQ(run(p).statistics.unknowns, 31);
  p.leakoff_coefficient = 1e-4;
  // volumes, exposure times, l, leaked volume
  EXPECT_EQ(run(p).statistics.unknowns, 2 * 30 + 2);
}

// A long run with leak-off (t = 1e5 s): completes, volume balanced, length between the
// Carter limit's 90 % and the limit itself.
TEST(Frac1dLeakoff, LongTime) {
  const Params p = carter_case(5e-4, 1e5, 40);
  const Result r = run(p);
  ASSERT_EQ(r.status, Status::completed) << r.message;
  ASSERT_TRUE(finite_history(r));
  const double ratio = r.history.length.back() / carter_length(p, 1e5);
  EXPECT_GT(ratio, 0.9);
  EXPECT_LT(ratio, 1.0);
  EXPECT_LT(r.volume_balance_error, 1e-12);
  EXPECT_GT(r.min_width, 0.0);
}
