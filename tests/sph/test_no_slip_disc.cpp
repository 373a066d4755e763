// `solid_boundary: no-slip` with one disc in the Poiseuille channel: the disc, started
// without spin, turns at half the local vorticity of the flow, omega = -du/dy / 2 (Jeffery's
// rate for a circular disc in 2D; in Poiseuille flow the vorticity is linear in y, so its
// Laplacian, the Faxen correction of the rate, vanishes).
#include <suspension/methods/sph/sph_simulation.hpp>

#include "sph/support/parabola_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace suspension;
using namespace suspension::sph;
using suspension::sph::testing::central_profile;
using suspension::sph::testing::fit_parabola;

TEST(SphNoSlipDisc, SingleDiscTurnsAtHalfTheLocalVorticity) {
  // N = 80^2 (R = L/20 = 4 a, L = 80 a), c = pi/400 (one disc), the paper's equilibration and
  // body force of (8) (peak Mach 0.17 at this N; disc Reynolds number gamma_dot R^2 / nu ~ 0.1,
  // so the inertial correction to the rate is below 1%). The seed is the first whose random
  // placement puts the disc between 0.2 L and 0.32 L from a wall (where the shear rate is
  // 36-60% of the wall's). After the equilibration the disc's spin is set to 0; it spins up in
  // ~rho_p R^2 / (8 mu) (a few hundred steps); then over 0.4 viscous times L^2/(pi^2 nu) the
  // mean omega is compared with -u'(y_c)/2 of the parabola fitted to the fluid's profile
  // (inner 90%) over the same window, within 5% (the tolerance: the disc disturbs the
  // x-averaged profile and the walls, 5-8 R away, slow it by a few per cent at most).
  Parameters p;
  p.fluid_particles = 80 * 80;
  p.concentration = M_PI / 400.0;
  p.solid_boundary = SolidBoundary::no_slip;
  p.placement = rigid::Placement::random;
  p.threads = 1;
  std::uint64_t seed = 1;
  for (; seed < 200; ++seed) {
    p.seed = seed;
    SphSimulation probe(p);
    const double yc = probe.discs()->y[0] / probe.derived().length;
    if ((yc > 0.2 && yc < 0.32) || (yc > 0.68 && yc < 0.8)) break;
  }
  ASSERT_LT(seed, 200u);
  SphSimulation sim(p);
  ASSERT_EQ(sim.discs()->count(), 1u);
  sim.prepare();
  sim.mutable_discs()->omega[0] = 0.0;
  sim.refresh();
  const auto& d = sim.derived();
  const double viscous_time = d.length * d.length / (M_PI * M_PI * d.kinematic_viscosity);
  const auto chunk = static_cast<std::int64_t>(0.01 * viscous_time / d.time_step);
  sim.advance(5 * chunk);  // spin-up
  channel::ProfileBins bins;
  bins.length = d.length;
  bins.bins = 40;
  double omega = 0.0, yc = 0.0;
  const int samples = 40;
  for (int b = 0; b < samples; ++b) {
    sim.advance(chunk);
    sim.check_health();
    sim.add_to_profile(bins);
    omega += sim.discs()->omega[0] / samples;
    yc += sim.discs()->y[0] / samples;
  }
  const auto profile = central_profile(bins, 0.05);
  const auto c = fit_parabola(profile.y, profile.vx);
  const double shear = c[1] + 2.0 * c[2] * yc;
  const double expected = -0.5 * shear;
  std::printf("seed %llu: disc at y = %.3f L, omega = %.5e, -u'(y)/2 = %.5e: ratio %.4f; shear rate gamma a / v_s = "
              "%.2e, disc Re = %.3f\n",
              static_cast<unsigned long long>(seed), yc / d.length, omega, expected, omega / expected,
              shear * d.distance / d.sound_speed, std::abs(shear) * d.radius * d.radius / d.kinematic_viscosity);
  EXPECT_NEAR(omega / expected, 1.0, 0.05);
}
