// `fixed_discs: true` (src/methods/sph/fixed_discs.hpp, README "Fixed discs"): a disc held at the
// channel centre in the no-slip Poiseuille channel. The disc stays exactly where it was put
// and at rest; the fluid's momentum changes only by the body force, the walls' reaction and
// the disc's drag (to round-off); in steady state the body force on the fluid is carried by
// the walls and the disc; the recorded series is the mean of the per-step forces.
#include <suspension/methods/sph/sph_simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace suspension;
using namespace suspension::sph;
using particles::Kind;

namespace {

double fluid_momentum_x(const SphSimulation& sim) {
  const auto& p = sim.particles();
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) total += sim.derived().mass * p.vx[i];
  }
  return total;
}

}  // namespace

TEST(SphFixedDisc, HeldDiscCarriesItsShareOfTheBodyForce) {
  // N = 40^2, R/L = 0.1 (R = 4 a: blockage R/(L/2) = 0.2), one disc (c = pi R^2 / L^2) on the
  // lattice placement, i.e. at the channel centre; solid_boundary: no-slip; the paper's
  // equilibration and body force of (8). 4 viscous times tau = L^2/(pi^2 nu) of flow from
  // the pure fluid's Poiseuille profile, one step at a time.
  //  (1) After every step the disc is at its held centre and angle, at rest (exact).
  //  (2) Momentum bookkeeping of the fluid alone, leap-frog: P(n) - P(0) = sum_k [M g dt -
  //      (dt/2)(R_{k-1} + R_k) - (dt/2)(D_{k-1} + D_k)], R_k the pair force on the frozen
  //      wall rows, D_k the force on the disc (what it records) at force evaluation k: the
  //      pair terms are antisymmetric, so the fluid feels -R_k - D_k. Tolerance 1e-12 of
  //      sum |m v| (round-off of 7000 steps of 1600 particles; the test of the walls alone,
  //      test_no_slip.cpp, measures 1e-15 per 300 steps). Fails if the recorded drag is not
  //      the force the fluid feels.
  //  (3) Steady state: over the last 2 tau, M g T = I_wall + I_disc within 2% of M g T. What
  //      is left is the fluid's momentum change over the window, i.e. the flux still relaxing
  //      after 2 tau: the slowest mode decays as e^(-t/tau), its amplitude at the start of the
  //      window is below e^-2 of the few-% flux deficit the disc causes (measured: printed).
  //  (4) The disc carries a real share: I_disc > 5% of M g T (at blockage 0.2 the 2D drag
  //      is ~10-20% of the channel's body force), so (3) is not carried by the walls alone.
  //  (5) The recorded block means are the means of the per-step forces (1e-12 relative).
  Parameters p;
  p.fluid_particles = 40 * 40;
  p.radius_over_length = 0.1;
  p.concentration = M_PI * 0.01;
  p.placement = rigid::Placement::lattice;
  p.solid_boundary = SolidBoundary::no_slip;
  p.fixed_discs = true;
  p.threads = 1;
  SphSimulation sim(p);
  ASSERT_NE(sim.discs(), nullptr);
  ASSERT_EQ(sim.discs()->count(), 1u);
  sim.prepare();
  const auto& d = sim.derived();
  const auto* record = sim.fixed_discs();
  ASSERT_NE(record, nullptr);
  EXPECT_DOUBLE_EQ(sim.discs()->x[0], 0.5 * d.length);
  EXPECT_DOUBLE_EQ(sim.discs()->y[0], 0.5 * d.length);
  const double held_x = record->x[0], held_y = record->y[0], held_angle = record->angle[0];

  const double dt = d.time_step, g = sim.body_force();
  double fluid_mass = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    if (sim.particles().kind[i] == Kind::fluid) fluid_mass += d.mass;
  }
  const double tau = d.length * d.length / (M_PI * M_PI * d.kinematic_viscosity);
  const auto steps = static_cast<std::int64_t>(4.0 * tau / dt) / FixedDiscRecord::block_steps *
                     FixedDiscRecord::block_steps;
  const std::int64_t window_start = steps / 2;
  const double p0 = fluid_momentum_x(sim);
  auto reaction = sim.wall_reaction();
  double drag = sim.discs()->fx[0];
  double expect = 0.0, window_p0 = 0.0, wall_impulse = 0.0, disc_impulse = 0.0, window_drag_sum = 0.0;
  bool held = true;
  for (std::int64_t s = 0; s < steps; ++s) {
    if (s == window_start) window_p0 = fluid_momentum_x(sim);
    const auto before = reaction;
    const double drag_before = drag;
    sim.advance(1);
    reaction = sim.wall_reaction();
    drag = sim.discs()->fx[0];
    const double wall = 0.5 * dt * (before[0] + reaction[0]), disc = 0.5 * dt * (drag_before + drag);
    expect += fluid_mass * g * dt - wall - disc;
    if (s >= window_start) {
      wall_impulse += wall;
      disc_impulse += disc;
      window_drag_sum += drag;
    }
    const auto& discs = *sim.discs();
    held = held && discs.x[0] == held_x && discs.y[0] == held_y && discs.angle[0] == held_angle &&
           discs.vx[0] == 0.0 && discs.vy[0] == 0.0 && discs.omega[0] == 0.0;
  }
  EXPECT_TRUE(held) << "the disc moved";
  sim.check_health();

  double scale = 0.0;
  const auto& pa = sim.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] == Kind::fluid) scale += d.mass * std::hypot(pa.vx[i], pa.vy[i]);
  }
  const double error = fluid_momentum_x(sim) - p0 - expect;
  const double window = static_cast<double>(steps - window_start) * dt;
  const double body_impulse = fluid_mass * g * window;
  const double balance = (body_impulse - wall_impulse - disc_impulse) / body_impulse;
  const double dp_window = fluid_momentum_x(sim) - window_p0;
  std::printf("fixed disc, N = 40^2, R/L = 0.1: %lld steps; bookkeeping error %.2e of sum |m v| = %.3e; last 2 tau: "
              "body %.4e = wall %.4e + disc %.4e (disc share %.4f), balance %+.2e (fluid dP %+.2e / body)\n",
              static_cast<long long>(steps), error, scale, body_impulse, wall_impulse, disc_impulse,
              disc_impulse / body_impulse, balance, dp_window / body_impulse);
  EXPECT_LT(std::abs(error), 1e-12 * scale);
  EXPECT_LT(std::abs(balance), 0.02);
  EXPECT_GT(disc_impulse / body_impulse, 0.05);

  // (5) The record: blocks of block_steps steps, the last half of them the window.
  ASSERT_EQ(record->recorded_steps, steps);
  ASSERT_EQ(record->blocks(), static_cast<std::size_t>(steps / FixedDiscRecord::block_steps));
  const double recorded = record->mean(record->fx, 0, record->blocks() / 2);
  const double direct = window_drag_sum / static_cast<double>(steps - window_start);
  EXPECT_NEAR(recorded, direct, 1e-12 * std::abs(direct));
  EXPECT_DOUBLE_EQ(record->time.back(), static_cast<double>(steps) * dt);
}
