// `solid_boundary: no-slip` (src/methods/sph/solid_boundary.hpp, README "Solid boundary: no-slip"):
// walls and disc members as SPH boundary particles (Adami, Hu & Adams 2012). Pure-fluid
// Poiseuille flow without slip; the momentum of fluid and discs changes only by the body
// force and the frozen walls' reaction (round-off); a disc's force and torque are the sums
// of its pair terms, recomputed here by brute force.
#include <suspension/interactions/spline_pair.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>
#include <suspension/methods/sph/viscosity_factor.hpp>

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
using particles::Kind;

namespace {

Parameters suspension_parameters(int threads) {
  Parameters p;
  p.fluid_particles = 50 * 50;  // R = 2.5 a
  p.concentration = 0.2;
  p.solid_boundary = SolidBoundary::no_slip;
  p.equilibrate = false;  // the lattice at the target pressure: enough for conservation laws
  p.body_force_ratio = 2e-5;
  p.seed = 11;
  p.threads = threads;
  return p;
}

double mobile_momentum(const SphSimulation& sim, int component) {
  const auto& p = sim.particles();
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) total += sim.derived().mass * (component == 0 ? p.vx[i] : p.vy[i]);
  }
  if (const auto* d = sim.discs()) total += component == 0 ? d->momentum_x() : d->momentum_y();
  return total;
}

}  // namespace

TEST(SphNoSlip, PoiseuilleHasNoSlipAtTheWalls) {
  // Pure fluid, N = 32^2, the paper's equilibration, body force 1/5 of (8)'s (peak speed
  // 0.086 v_s, as the paper-mode Poiseuille test), 4 viscous times L^2/(pi^2 nu) of flow from
  // the continuum Poiseuille profile (the slowest transient is then down to e^-4 of its
  // start, < 0.5% of v_av). The last 20 samples give v_av and the profile (32 bins).
  // Checks: the parabola fitted over the inner 90% has its zeros within 0.5 a of the wall
  // planes y = 0 and L (the slip length; the no-slip plane of the boundary
  // particles lies half a spacing outside the last fluid row, i.e. at y = 0), residual < 1%
  // of the peak; mu from eq. (5) and from the curvature agree within 3% (eq. 5 assumes no
  // slip); mu within 3% of the layered viscosity F mu_model (F = 0.916, README "The model
  // viscosity": what the paper-mode walls give to 0.7%). mu / mu_model is printed.
  Parameters p;
  p.fluid_particles = 32 * 32;
  p.body_force_ratio = 6e-5 / 5.0;
  p.solid_boundary = SolidBoundary::no_slip;
  p.threads = 1;
  SphSimulation sim(p);
  sim.prepare();
  const auto& d = sim.derived();
  const double viscous_time = d.length * d.length / (M_PI * M_PI * d.kinematic_viscosity);
  const auto chunk = static_cast<std::int64_t>(0.05 * viscous_time / d.time_step);
  channel::ProfileBins bins;
  bins.length = d.length;
  bins.bins = 32;
  double v_av = 0.0;
  for (int b = 1; b <= 80; ++b) {
    sim.advance(chunk);
    sim.check_health();
    if (b > 60) {
      sim.add_to_profile(bins);
      v_av += sim.sample().v_av / 20.0;
    }
  }
  const double rho = sim.suspension_density(), g = sim.body_force();
  const double mu = rho * g * d.length * d.length / (12.0 * v_av);
  const auto& law = sim.law();
  const double layered = layered_shear_factor(law.kernel, d.spacing, 0.0, law.viscosity.regulariser());
  const auto profile = central_profile(bins, 0.05);
  const std::vector<double>& yb = profile.y;
  const std::vector<double>& vb = profile.vx;
  const auto c = fit_parabola(yb, vb);
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < yb.size(); ++i) {
    worst = std::max(worst, std::abs(c[0] + c[1] * yb[i] + c[2] * yb[i] * yb[i] - vb[i]));
    peak = std::max(peak, vb[i]);
  }
  const double mu_profile = -rho * g / (2.0 * c[2]);
  const double disc = std::sqrt(c[1] * c[1] - 4 * c[2] * c[0]);
  const double y0 = std::min((-c[1] + disc) / (2 * c[2]), (-c[1] - disc) / (2 * c[2]));
  const double y1 = std::max((-c[1] + disc) / (2 * c[2]), (-c[1] - disc) / (2 * c[2]));
  // Slip length: how far beyond the wall plane the profile extrapolates to zero.
  const double slip_lower = -y0 / d.distance, slip_upper = (y1 - d.length) / d.distance;
  std::printf("no-slip Poiseuille: mu/mu_model = %.4f (layered %.4f: ratio %.4f), mu_profile/mu = %.4f, "
              "slip lengths %+.3f a and %+.3f a, residual %.2e of the peak\n",
              mu / sim.model_viscosity(), layered, mu / (layered * sim.model_viscosity()), mu_profile / mu, slip_lower,
              slip_upper, worst / peak);
  EXPECT_LT(std::abs(slip_lower), 0.5);
  EXPECT_LT(std::abs(slip_upper), 0.5);
  EXPECT_LT(worst, 0.01 * peak);
  EXPECT_NEAR(mu_profile / mu, 1.0, 0.03);
  EXPECT_NEAR(mu / (layered * sim.model_viscosity()), 1.0, 0.03);
}

TEST(SphNoSlip, MomentumChangesOnlyByTheBodyForceAndTheWallReaction) {
  // c = 0.2, N = 50^2, 300 steps (list rebuilds included), 1 and 2 threads. With the
  // leap-frog, P(n) - P(0) = sum_k [M g dt - (dt/2)(R_{k-1} + R_k)] exactly in real
  // arithmetic, where M is the mobile mass (fluid and discs), g the body force along x and
  // R_k the total pair force on the frozen wall rows at force evaluation k (the pair terms
  // are antisymmetric, so the mobile particles feel -R_k). Tolerance 1e-12 of the sum of
  // |m v| (round-off of 300 steps of 2500 particles: 1e-15 measured).
  for (const int threads : {1, 2}) {
    SphSimulation sim(suspension_parameters(threads));
    ASSERT_NE(sim.discs(), nullptr);
    const auto& d = sim.derived();
    const double dt = d.time_step, g = sim.body_force();
    double mobile_mass = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i) {
      if (sim.particles().kind[i] == Kind::fluid) mobile_mass += d.mass;
    }
    mobile_mass += static_cast<double>(sim.discs()->count()) * sim.discs()->shape().mass;
    const double px0 = mobile_momentum(sim, 0), py0 = mobile_momentum(sim, 1);
    const double disc_px0 = sim.discs()->momentum_x();
    auto reaction = sim.wall_reaction();
    double expect_x = 0.0, expect_y = 0.0, wall_impulse = 0.0;
    for (int s = 0; s < 300; ++s) {
      const auto before = reaction;
      sim.advance(1);
      reaction = sim.wall_reaction();
      expect_x += mobile_mass * g * dt - 0.5 * dt * (before[0] + reaction[0]);
      expect_y += -0.5 * dt * (before[1] + reaction[1]);
      wall_impulse += 0.5 * dt * std::abs(before[0] + reaction[0]);
    }
    double scale = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == Kind::fluid) scale += d.mass * std::hypot(p.vx[i], p.vy[i]);
    }
    const double dx = mobile_momentum(sim, 0) - px0 - expect_x, dy = mobile_momentum(sim, 1) - py0 - expect_y;
    std::printf("threads %d: momentum error (%.2e, %.2e) of sum |m v| = %.3e; body-force impulse %.3e, wall impulse "
                "%.3e, disc momentum change %.3e\n",
                threads, dx, dy, scale, mobile_mass * g * dt * 300, wall_impulse, sim.discs()->momentum_x() - disc_px0);
    EXPECT_LT(std::abs(dx), 1e-12 * scale);
    EXPECT_LT(std::abs(dy), 1e-12 * scale);
    EXPECT_GT(wall_impulse, 0.0);  // the walls do act (the check is not vacuous)
    EXPECT_NE(sim.discs()->momentum_x(), disc_px0);
  }
}

TEST(SphNoSlip, DiscForceAndTorqueAreTheSumsOfTheirPairTerms) {
  // After 200 steps of the c = 0.2 channel: for every disc, the force and torque it moved
  // under (RigidDiscs::fx, fy, torque of the last force evaluation) against a brute-force
  // sum over all particle pairs (no neighbour list) of the force on each member: from a
  // fluid particle the SPH pair with the boundary values (rho_b, p_b, the ghost velocity) and
  // the core, minus the force on the fluid; from wall particles and members of other discs
  // eq. (6) truncated at r = a. Tolerance 1e-9 of the sum of |pair force| (summation order
  // only).
  SphSimulation sim(suspension_parameters(1));
  sim.advance(200);
  const auto& p = sim.particles();
  const auto& discs = *sim.discs();
  const auto& box = sim.box();
  const auto& law = sim.law();
  const auto contact = interactions::RepulsivePair(interactions::RepulsivePair::make(sim.derived().distance, sim.derived().force));
  const auto& rho = sim.density();
  const auto& pr = sim.pressure();
  const auto& ux = sim.viscous_vx();
  const auto& uy = sim.viscous_vy();
  const auto& gx = sim.ghost_vx();
  const auto& gy = sim.ghost_vy();
  const double h2 = law.kernel.support2();
  int checked = 0;
  for (std::size_t di = 0; di < discs.count(); ++di) {
    double fx = 0, fy = 0, torque = 0, magnitude = 0;
    for (int k = 0; k < discs.shape().members(); ++k) {
      const auto b = static_cast<std::size_t>(discs.member_particle(di, k));
      double fbx = 0, fby = 0;
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (p.kind[j] == Kind::member && p.body[j] == p.body[b]) continue;
        const double dx = box.minimum_image(p.x[j] - p.x[b]), dy = p.y[j] - p.y[b];  // r_j - r_b
        const double r2 = dx * dx + dy * dy;
        if (p.kind[j] == Kind::fluid) {
          if (r2 >= h2) continue;
          const double v_dot_r = (ux[j] - gx[b]) * dx + (uy[j] - gy[b]) * dy;
          const double s = law.force_over_r(r2, rho[j], rho[b], pr[j] / (rho[j] * rho[j]), pr[b] / (rho[b] * rho[b]),
                                            v_dot_r);
          fbx -= s * dx;  // the fluid particle receives s (r_j - r_b)
          fby -= s * dy;
          magnitude += std::abs(s) * std::sqrt(r2);
        } else {
          const double s = contact.force_over_r(r2);  // on j: s (r_j - r_b)
          fbx -= s * dx;
          fby -= s * dy;
          magnitude += std::abs(s) * std::sqrt(r2);
        }
      }
      const double ox = box.minimum_image(p.x[b] - discs.x[di]), oy = p.y[b] - discs.y[di];
      fx += fbx;
      fy += fby;
      torque += ox * fby - oy * fbx;
    }
    const double radius = discs.shape().ring_radius;
    EXPECT_NEAR(discs.fx[di], fx, 1e-9 * magnitude) << "disc " << di;
    EXPECT_NEAR(discs.fy[di], fy, 1e-9 * magnitude) << "disc " << di;
    EXPECT_NEAR(discs.torque[di], torque, 1e-9 * magnitude * radius) << "disc " << di;
    EXPECT_GT(magnitude, 0.0);
    if (di == 0) {
      std::printf("disc 0: F = (%.6e, %.6e) [brute (%.6e, %.6e)], T = %.6e [brute %.6e], sum |f| = %.3e\n",
                  discs.fx[di], discs.fy[di], fx, fy, discs.torque[di], torque, magnitude);
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}
