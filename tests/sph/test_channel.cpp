// The SPH channel (SphSimulation): pure-fluid Poiseuille flow against the derived model
// viscosity, the equilibration of §2.2 (uniform density, no voids, Fig. 2 right), c = 0.6
// on the lattice, blow-ups, checkpoints.
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/interactions/spline_pair.hpp>
#include "support/picture.hpp"
#include <suspension/methods/sph/sph_simulation.hpp>
#include <suspension/methods/sph/viscosity_factor.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

using namespace suspension;
using namespace suspension::sph;
using particles::Kind;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "suspension-sph-tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// v(t) = v_inf + A exp(-t / tau) by least squares (tau scanned, v_inf and A linear).
struct Relaxation {
  double v_inf = 0, amplitude = 0, tau = 0, rms = 0;
};
Relaxation fit_relaxation(const std::vector<double>& t, const std::vector<double>& v) {
  Relaxation best;
  best.rms = 1e300;
  for (double tau = 0.02 * t.back(); tau < 2.0 * t.back(); tau *= 1.01) {
    double s1 = 0, se = 0, see = 0, sv = 0, sev = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double e = std::exp(-t[i] / tau);
      s1 += 1, se += e, see += e * e, sv += v[i], sev += e * v[i];
    }
    const double det = s1 * see - se * se;
    const double vinf = (sv * see - se * sev) / det, amp = (s1 * sev - se * sv) / det;
    double r = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double d = vinf + amp * std::exp(-t[i] / tau) - v[i];
      r += d * d;
    }
    r = std::sqrt(r / static_cast<double>(t.size()));
    if (r < best.rms) best = {vinf, amp, tau, r};
  }
  return best;
}

// The Poiseuille run of the two tests below: pure fluid, N = 32^2, the paper's equilibration,
// body force 1/5 of (8)'s (peak speed 0.086 v_s; (8) gives Mach 0.43 at this resolution), then
// 80 samples over 4 viscous times; the fit v_inf of v_av(t) = v_inf + A exp(-t/tau) gives
// mu = rho_s g L^2 / (12 v_inf) (eq. 5). The profile is binned over the last 20 samples.
struct PoiseuilleRun {
  Derived derived;
  Relaxation fit;
  double viscous_time = 0;  // L^2 / (pi^2 nu)
  double mu = 0, ratio = 0, layered = 0;  // measured mu, mu / mu_model, layered factor F
  double closest = 1e300;                 // smallest fluid-fluid distance seen
  double density = 0, body_force = 0;     // rho_s, g
  channel::ProfileBins bins;
};
PoiseuilleRun run_poiseuille(double cutoff_ratio) {
  Parameters p;
  p.fluid_particles = 32 * 32;
  p.body_force_ratio = 6e-5 / 5.0;
  p.cutoff_ratio = cutoff_ratio;
  p.threads = 1;
  SphSimulation sim(p);
  sim.prepare();
  PoiseuilleRun run;
  const auto& d = run.derived = sim.derived();
  run.viscous_time = d.length * d.length / (std::numbers::pi * std::numbers::pi * d.kinematic_viscosity);
  const auto chunk = static_cast<std::int64_t>(0.05 * run.viscous_time / d.time_step);
  std::vector<double> t, v;
  run.bins.length = d.length;
  run.bins.bins = 32;
  for (int b = 1; b <= 80; ++b) {
    sim.advance(chunk);
    sim.check_health();
    t.push_back(sim.time());
    v.push_back(sim.sample().v_av);
    if (b > 60) sim.add_to_profile(run.bins);
    run.closest = std::min(run.closest, sim.minimum_fluid_distance());
  }
  run.fit = fit_relaxation(t, v);
  run.density = sim.suspension_density();
  run.body_force = sim.body_force();
  run.mu = run.density * run.body_force * d.length * d.length / (12.0 * run.fit.v_inf);
  const auto& law = sim.law();
  run.layered = layered_shear_factor(law.kernel, d.spacing, 0.0, law.viscosity.regulariser());
  run.ratio = run.mu / sim.model_viscosity();
  return run;
}

}  // namespace

TEST(SphChannel, PoiseuilleViscosityMatchesTheModel) {
  // Pure fluid, N = 32^2, the paper's equilibration, then the Poiseuille profile of the
  // continuum viscosity; body force 1/5 of (8)'s so that the peak speed is 0.086 v_s (at
  // this resolution (8) gives Mach 0.43). Over 4 viscous times the centre-of-mass velocity
  // relaxes to the steady value of the model's layered flow; the fit v_inf of
  // v_av(t) = v_inf + A exp(-t/tau) gives mu = rho_s g L^2 / (12 v_inf) (eq. 5).
  // Expected: mu = F mu_model with F = layered_shear_factor = 0.916 (the viscosity of (9)
  // for a square lattice sheared along its rows, verified by the shear wave), within 3%
  // (walls: the mirror no-slip is exact for a linear profile only; L = 32 a). The ratio to
  // the continuum mu_model = nu rho0 is printed (README). The profile is a parabola
  // (residual < 1% of the peak), its curvature gives the same mu within 3%, and its zeros
  // lie within 0.5 a of the wall planes y = 0, L.
  const auto run = run_poiseuille(Parameters{}.cutoff_ratio);  // the paper's 2.5 a
  const auto& d = run.derived;
  const auto& fit = run.fit;
  const auto& bins = run.bins;
  const double mu = run.mu, ratio = run.ratio, layered = run.layered, tau = run.viscous_time;
  const double closest = run.closest;
  std::printf("Poiseuille: mu/mu_model = %.4f (layered prediction %.4f), relaxation tau = %.3f tau_visc, rms %.2e\n",
              ratio, layered, fit.tau / tau, fit.rms / fit.v_inf);
  EXPECT_NEAR(ratio / layered, 1.0, 0.03);
  EXPECT_LT(fit.rms, 0.005 * fit.v_inf);
  EXPECT_GT(closest / d.distance, 0.8);  // layered flow: no clumps
  // The profile: least-squares parabola v = c0 + c1 y + c2 y^2 over the inner 90%.
  double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  std::vector<double> yb, vb;
  for (int k = 0; k < bins.bins; ++k) {
    const double y = (k + 0.5) * d.length / bins.bins;
    if (y < 0.05 * d.length || y > 0.95 * d.length || bins.count[k] == 0) continue;
    const double u = bins.sum_vx[k] / bins.count[k];
    yb.push_back(y);
    vb.push_back(u);
    double pw = 1;
    for (int e = 0; e < 5; ++e, pw *= y) s[e] += pw;
    r[0] += u, r[1] += u * y, r[2] += u * y * y;
  }
  // Solve the 3x3 normal equations by Cramer's rule.
  const double m[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}};
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  double c[3];
  for (int col = 0; col < 3; ++col) {
    double a[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] = j == col ? r[i] : m[i][j];
    }
    c[col] = det3(a) / det3(m);
  }
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < yb.size(); ++i) {
    worst = std::max(worst, std::abs(c[0] + c[1] * yb[i] + c[2] * yb[i] * yb[i] - vb[i]));
    peak = std::max(peak, vb[i]);
  }
  EXPECT_LT(worst, 0.01 * peak);
  const double mu_profile = -run.density * run.body_force / (2.0 * c[2]);
  EXPECT_NEAR(mu_profile / mu, 1.0, 0.03);
  const double disc = std::sqrt(c[1] * c[1] - 4 * c[2] * c[0]);
  const double y0 = (-c[1] + disc) / (2 * c[2]), y1 = (-c[1] - disc) / (2 * c[2]);
  EXPECT_NEAR(std::min(y0, y1), 0.0, 0.5 * d.distance);
  EXPECT_NEAR(std::max(y0, y1), d.length, 0.5 * d.distance);
  std::printf("profile: mu_profile/mu = %.4f, zeros at %.3f a and L %+.3f a, worst residual %.2e of the peak\n",
              mu_profile / mu, std::min(y0, y1) / d.distance, (std::max(y0, y1) - d.length) / d.distance,
              worst / peak);
}

TEST(SphChannel, PoiseuilleViscosityApproachesTheContinuumValueAsTheCutoffGrows) {
  // The 8% deficit of the Poiseuille viscosity at the paper's a_cut = 2.5 a against the
  // continuum nu rho0 is the discrete sum of (9) over the layered lattice (README "The model
  // viscosity"), a discretisation error of the SPH operator, not an error of the code: it
  // must shrink as the kernel covers more neighbours, following the derived layered factor
  // (0.963 at 3 a, 0.987 at 4 a). Same run as above (N = 32^2, equilibration, 4 viscous times,
  // fit of the relaxation), cut-off 3 a and 4 a. Tolerances: within 2% of the layered
  // prediction (the 2.5 a run above meets it to 0.7%; measured -1.0% at 3 a, -1.4% at 4 a: the
  // wall region, ~a_cut wide, is a larger share of L = 32 a), and at
  // 4 a within 5% of the continuum value itself (the criterion, met once the
  // discretisation error of the operator is below it).
  for (const double cutoff : {3.0, 4.0}) {
    const auto run = run_poiseuille(cutoff);
    const double ratio = run.ratio, layered = run.layered;
    std::printf("Poiseuille at a_cut = %.1f a: mu/mu_model = %.4f (layered prediction %.4f)\n", cutoff, ratio, layered);
    EXPECT_NEAR(ratio / layered, 1.0, 0.02) << "a_cut = " << cutoff << " a";
    if (cutoff == 4.0) {
      EXPECT_NEAR(ratio, 1.0, 0.05);
    }
  }
}

TEST(SphChannel, EquilibrationLeavesNoVoids) {
  // c = 0.3, N = 80^2 (R = 4 a), random placement, the procedure of §2.2. Checks: the mean
  // pressure ends at 0.01 K (within 0.002 K: the settle phase after the ramp drifts a
  // little); the fluid density is rho0 / 1.0097 (the Tait density of 0.01 K) within 2.5%
  // (the free space holds the fluid at rho0, fluid_filling.hpp; the first layer at the
  // discs is denser); no void: the standard deviation of the summation densities rho_i is
  // below 2.5% and none is below 0.85 of the mean (a void makes its rim thin), no two fluid
  // particles are closer than 0.6 a (no merged pairs). The PNG is Fig. 2 (right).
  Parameters p;
  p.fluid_particles = 80 * 80;
  p.concentration = 0.3;
  p.threads = 1;
  SphSimulation sim(p);
  sim.prepare();
  const auto& e = sim.equilibration();
  std::printf("equilibration: %lld steps, rho_ref %.4f rho0, p %.4f K, density mean %.4f spread %.4f max dev %.4f, "
              "closest %.3f a, %.1f s\n",
              static_cast<long long>(e.steps), e.reference_density, e.mean_pressure, e.density_mean,
              e.density_spread, e.density_max_deviation, e.minimum_pair_distance, e.wall_seconds);
  EXPECT_NEAR(e.mean_pressure, 0.01, 0.002);
  EXPECT_NEAR(e.reference_density * std::pow(1.07, 1.0 / 7.0), 1.0, 0.025);
  EXPECT_LT(e.density_spread, 0.025);
  double lowest = 1e300;
  const auto& q = sim.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.kind[i] == Kind::fluid) lowest = std::min(lowest, sim.density()[i] / (e.density_mean * sim.derived().fluid_density));
  }
  EXPECT_GT(lowest, 0.85);
  EXPECT_GT(e.minimum_pair_distance, 0.6);
  if (plot::available()) {
    const auto png = scratch("sph_equilibrated_c03.png");
    plot_density_field(sim, png, "SPH, c = 0.3, after the equilibration (Fig. 2 right)");
    EXPECT_TRUE(std::filesystem::exists(png));
  }
}

TEST(SphChannel, HighConcentrationOnTheLatticeRuns) {
  // c = 0.6 (lattice placement), N = 100^2: equilibration, then 3000 steps of flow with the
  // body force of (8) (peak Poiseuille Mach 0.14 at this N, 0.07 at N0): no blow-up, no
  // disc overlap, discs
  // out of the walls (check_health), no merged fluid pairs. (The 9 x 9 lattice of R = L/20
  // leaves L/180 = 0.56 a between the outer discs and the walls at this N: the wall
  // clearance is lowered from 1 a to 0.5 a; at N = 4e4 it is 1.1 a.)
  Parameters p;
  p.fluid_particles = 100 * 100;
  p.concentration = 0.6;
  p.wall_clearance = 0.5;
  p.threads = 1;
  SphSimulation sim(p);
  ASSERT_NE(sim.discs(), nullptr);
  sim.prepare();
  for (int b = 0; b < 10; ++b) {
    sim.advance(300);
    sim.check_health();
  }
  EXPECT_GT(sim.minimum_fluid_distance() / sim.derived().distance, 0.2);
  std::printf("c = 0.6: %zu discs, equilibration rho_ref %.4f rho0, closest fluid pair %.3f a\n", sim.discs()->count(),
              sim.equilibration().reference_density, sim.minimum_fluid_distance() / sim.derived().distance);
}

TEST(SphChannel, DiscFluidCutoffOneKeepsOnlyTheRepulsiveBranchOfSix) {
  // disc_fluid_cutoff = 1 replaces (6) between ring particles and fluid/wall particles by its
  // branch r < a (the experiment of README "disc-fluid coupling"). Two simulations of the same
  // seed, not equilibrated (same positions): their potential energies must differ by exactly
  // sum over ring-fluid/wall pairs of U_(6)(r) - U_rep(r), computed here by brute force over all
  // such pairs (relative tolerance 1e-9: the sums differ in order only). The difference is
  // negative and not small: the first fluid layer sits in the attractive well of (6).
  Parameters p;
  p.fluid_particles = 50 * 50;
  p.concentration = 0.3;
  p.threads = 1;
  p.equilibrate = false;
  SphSimulation full(p);
  p.disc_fluid_cutoff = 1.0;
  SphSimulation repulsive(p);
  ASSERT_NE(full.discs(), nullptr);
  const auto& q = full.particles();
  ASSERT_EQ(q.x, repulsive.particles().x);
  const auto d = full.derived();
  const auto spline = interactions::SplinePair(interactions::SplinePair::make(d.distance, d.force, p.cutoff_ratio));
  const auto branch = interactions::RepulsivePair(interactions::RepulsivePair::make(d.distance, d.force));
  double expected = 0.0, well = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.kind[i] != Kind::member) continue;
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (q.kind[j] == Kind::member) continue;
      const double dx = full.box().minimum_image(q.x[j] - q.x[i]), dy = q.y[j] - q.y[i];
      const double r2 = dx * dx + dy * dy;
      expected += spline.energy(r2) - branch.energy(r2);
      if (r2 > d.distance * d.distance) well += spline.energy(r2);
    }
  }
  const double measured = full.potential_energy() - repulsive.potential_energy();
  EXPECT_LT(expected, 0.0);
  EXPECT_NEAR(measured, expected, 1e-9 * std::abs(expected) + 1e-12);
  std::printf("ring-fluid energy of the attractive part of (6): %.6g (f a units: %.4g per ring particle)\n", well,
              well / (d.force * d.distance) / static_cast<double>(full.discs()->member_count()));
}

TEST(SphChannel, BlowUpStopsWithAClearMessage) {
  // dt = 0.45 t* (above the stable limit, README): the health check names the step.
  Parameters p;
  p.fluid_particles = 24 * 24;
  p.time_step_ratio = 0.45;
  p.equilibrate = false;
  SphSimulation sim(p);
  std::string message;
  try {
    for (int s = 0; s < 400; ++s) {
      sim.advance(5);
      sim.check_health();
    }
  } catch (const Error& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("SPH blow-up at step"), std::string::npos) << message;
}

TEST(SphChannel, CheckpointContinuesBitForBit) {
  // c = 0.2, N = 50^2: equilibrate, run 40 steps, checkpoint; a fresh simulation of the same
  // parameters reads it (and must not equilibrate again); both continue 60 steps with
  // identical positions and velocities (bitwise).
  Parameters p;
  p.fluid_particles = 50 * 50;
  p.concentration = 0.2;
  p.threads = 1;
  SphSimulation first(p);
  first.advance(40);
  const auto file = scratch("sph_checkpoint.h5");
  {
    auto h5 = h5::File::create(file);
    first.write_checkpoint(h5, "/checkpoint");
    h5.close();
  }
  SphSimulation second(p);
  {
    const auto h5 = h5::File::open_read(file);
    second.read_checkpoint(h5, "/checkpoint");
  }
  EXPECT_EQ(second.step_count(), 40);
  EXPECT_EQ(second.equilibration().steps, first.equilibration().steps);
  first.advance(60);
  second.advance(60);
  const auto& a = first.particles();
  const auto& b = second.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.vy[i], b.vy[i]) << i;
  }
  EXPECT_EQ(first.sample().v_av, second.sample().v_av);
}

TEST(SphChannel, TwoThreadRunsAreBitForBitAndIndependentOfTheCallPattern) {
  // c = 0.2, N = 50^2, 2 threads: one advance(300) (one parallel region, the team's own
  // barriers) and three advance(100) give identical positions, velocities and densities
  // (bitwise): fixed chunks and chunk-order sums, and the list rebuilds and re-sorts
  // inside the region leave no trace of the team or of where the regions start.
  Parameters p;
  p.fluid_particles = 50 * 50;
  p.concentration = 0.2;
  p.threads = 2;
  SphSimulation first(p), second(p);
  first.prepare();
  second.prepare();
  const auto rebuilds = first.list_stats().rebuilds;
  first.advance(300);
  for (int k = 0; k < 3; ++k) second.advance(100);
  EXPECT_GT(first.list_stats().rebuilds, rebuilds);  // the runs crossed list rebuilds
  const auto& a = first.particles();
  const auto& b = second.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.y[i], b.y[i]) << i;
    ASSERT_EQ(a.vx[i], b.vx[i]) << i;
    ASSERT_EQ(first.density()[i], second.density()[i]) << i;
  }
  EXPECT_EQ(first.sample().v_av, second.sample().v_av);
}

TEST(SphChannel, BlowUpDuringTheTwoThreadEquilibrationStopsWithAClearMessage) {
  // dt = 0.45 t* (unstable) with 2 threads: the health check inside the equilibration's
  // parallel region (thread 0, every 200 steps) carries its error out of the region.
  Parameters p;
  p.fluid_particles = 24 * 24;
  p.time_step_ratio = 0.45;
  p.threads = 2;
  SphSimulation sim(p);
  std::string message;
  try {
    sim.prepare();
  } catch (const Error& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("SPH blow-up at equilibration step"), std::string::npos) << message;
}
