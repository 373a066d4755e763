// The whole PD simulation: conservation laws, determinism, checkpoints, high
// concentration, blow-up detection, initial state and the channel interface.
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>
#include <suspension/rigid/placement.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>

using namespace suspension;
using particles::Kind;

namespace {
// Equilibrium (NVE) parameters: no thermostat, no body force, start at rest + random.
pd::Parameters nve(std::int64_t n, double c) {
  pd::Parameters p;
  p.fluid_particles = n;
  p.concentration = c;
  p.thermostat_on = false;
  p.body_force_on = false;
  p.initial_flow = false;
  p.placement = rigid::Placement::lattice;
  return p;
}

double total_energy(const pd::ParticleDynamics& sim) { return sim.kinetic_energy() + sim.potential_energy(); }

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("suspension_pd_" + std::to_string(::getpid()) + "_" + name);
}
}  // namespace

// Leap-frog is symplectic: without thermostat and body force the total energy (kinetic
// + pair potential incl. the walls' static field) oscillates at O(dt^2) without drift.
// Measured on this system (400 fluid particles, 1e5 steps = 1000 t*): max |E - E0| =
// 7e-5 N fa (0.1% of the kinetic energy). Bounds: max deviation 5e-4 N fa (7x margin),
// drift between the first and last tenth of the run 1e-4 N fa.
TEST(PdSimulation, EnergyBoundedOverHundredThousandStepsNve) {
  pd::ParticleDynamics sim(nve(400, 0.0));
  const double fa = sim.derived().force * sim.derived().distance;
  const double n = static_cast<double>(sim.constants().fluid_particles);
  const double e0 = total_energy(sim);
  double worst = 0.0, first = 0.0, last = 0.0;
  const int blocks = 1000;
  for (int b = 0; b < blocks; ++b) {
    sim.advance(100);
    const double de = total_energy(sim) - e0;
    worst = std::max(worst, std::abs(de));
    if (b < blocks / 10) first += de / (blocks / 10);
    if (b >= blocks - blocks / 10) last += de / (blocks / 10);
  }
  EXPECT_EQ(sim.step_count(), 100000);
  EXPECT_LT(worst / (n * fa), 5e-4);
  EXPECT_LT(std::abs(last - first) / (n * fa), 1e-4);
  // The run is not trivially frozen: the fluid has a temperature of order 0.05 fa.
  EXPECT_GT(sim.sample().temperature / fa, 0.02);
}

// Newton's third law in the full channel: the pair forces on all particles (fluid,
// walls, members) sum to zero to rounding, so the mobile particles' momentum changes
// only by the walls' reaction: P(n) - P(0) = -dt sum_k (F_wall(k) + F_wall(k+1))/2.
TEST(PdSimulation, MomentumChangesOnlyByTheWallReaction) {
  pd::Parameters p = nve(3600, 0.05);  // discs need R > 2a: N >= 3600 at R = L/20
  p.placement = rigid::Placement::random;
  pd::ParticleDynamics sim(p);
  auto wall_force = [&] {
    double fx = 0, fy = 0, all = 0, scale = 0;
    const auto& q = sim.particles();
    for (std::size_t i = 0; i < q.size(); ++i) {
      all += q.fx[i] + q.fy[i];
      scale += std::abs(q.fx[i]) + std::abs(q.fy[i]);
      if (q.kind[i] == Kind::wall) {
        fx += q.fx[i];
        fy += q.fy[i];
      }
    }
    EXPECT_LT(std::abs(all), 1e-12 * scale);
    return std::pair{fx, fy};
  };
  const auto s0 = sim.sample();
  double ix = 0, iy = 0;
  auto [wx, wy] = wall_force();
  const double dt = sim.time_step();
  for (int k = 0; k < 500; ++k) {
    sim.advance(1);
    const auto [nx, ny] = wall_force();
    ix += 0.5 * dt * (wx + nx);
    iy += 0.5 * dt * (wy + ny);
    wx = nx;
    wy = ny;
  }
  const auto s1 = sim.sample();
  // Scale of the momentum bookkeeping: the thermal momentum sum |p| ~ N m v0.
  const double scale = 3600 * sim.derived().mass * 0.14 * sim.derived().sound_speed;
  EXPECT_NEAR(s1.momentum_x - s0.momentum_x, -ix, 1e-11 * scale);
  EXPECT_NEAR(s1.momentum_y - s0.momentum_y, -iy, 1e-11 * scale);
  EXPECT_GT(std::abs(iy), 1e-6 * scale);  // the walls did push
}

// A free droplet (no walls, away from the periodic seam) of fluid holding 4 discs:
// linear and angular momentum of the whole system are conserved to rounding (the
// leap-frog conserves both exactly for central pair forces and rigid bodies).
TEST(PdSimulation, DropletWithDiscsConservesLinearAndAngularMomentum) {
  // 4 discs of R = L/25 on a 2 x 2 lattice, inside a droplet of radius 0.4 L, 0.1 L from
  // the seam (evaporating particles must not reach it within the run).
  pd::Parameters p = nve(6400, 4 * std::numbers::pi / 625);
  p.radius_over_length = 0.04;
  p.wall_rows = 0;
  p.random_velocity = 0.05;
  p.lattice_ratio = 1.0;  // an unstressed lattice: the free surface ejects no particles
  pd::ParticleDynamics sim(p);
  ASSERT_EQ(sim.constants().discs, 4);
  const double length = sim.derived().length, centre = 0.5 * length;
  sim.keep_fluid_if([&](double x, double y) { return std::hypot(x - centre, y - centre) < 0.40 * length; });
  // Give the discs some spin and drift so that the test exercises rotation.
  auto* discs = sim.mutable_discs();
  for (std::size_t d = 0; d < discs->count(); ++d) {
    discs->omega[d] = 0.005 * (d % 2 == 0 ? 1 : -3);
    discs->vx[d] = 0.01 * static_cast<double>(d);
  }
  sim.refresh();
  auto momenta = [&](double& px, double& py, double& l, double& scale) {
    const auto& q = sim.particles();
    const double m = sim.derived().mass;
    px = py = l = scale = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.kind[i] != Kind::fluid) continue;
      px += m * q.vx[i];
      py += m * q.vy[i];
      l += m * ((q.x[i] - centre) * q.vy[i] - (q.y[i] - centre) * q.vx[i]);
      scale += m * std::hypot(q.vx[i], q.vy[i]) * length;
    }
    const auto& d = *sim.discs();
    const double mp = d.shape().mass;
    for (std::size_t k = 0; k < d.count(); ++k) {
      px += mp * d.vx[k];
      py += mp * d.vy[k];
      l += mp * ((d.x[k] - centre) * d.vy[k] - (d.y[k] - centre) * d.vx[k]) + d.shape().inertia * d.omega[k];
    }
  };
  double px0, py0, l0, scale;
  momenta(px0, py0, l0, scale);
  // Validity of the test: no pair interacts across the periodic seam (an evaporated
  // particle may cross it alone; a pair across it would exert a torque on the system).
  auto pairs_across_seam = [&] {
    const auto& q = sim.particles();
    const double cutoff = sim.derived().cutoff;
    std::vector<std::size_t> edge;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double x = sim.box().wrap(q.x[i]);
      if (x < cutoff || x > length - cutoff) edge.push_back(i);
    }
    int count = 0;
    for (std::size_t a = 0; a < edge.size(); ++a) {
      for (std::size_t b = a + 1; b < edge.size(); ++b) {
        const double raw = q.x[edge[a]] - q.x[edge[b]];
        const double dx = sim.box().minimum_image(raw), dy = q.y[edge[a]] - q.y[edge[b]];
        if (std::abs(dx - raw) > 0.5 * length && dx * dx + dy * dy < cutoff * cutoff) ++count;
      }
    }
    return count;
  };
  ASSERT_EQ(pairs_across_seam(), 0) << "initial state";
  for (int k = 0; k < 20; ++k) {
    sim.advance(50);
    ASSERT_EQ(pairs_across_seam(), 0) << "step " << sim.step_count();
  }
  double px, py, l, unused;
  momenta(px, py, l, unused);
  // Rounding: ~5e3 particles x 1000 steps of sums of O(scale) terms: 1e-11 relative.
  EXPECT_NEAR(px, px0, 1e-11 * scale / length);
  EXPECT_NEAR(py, py0, 1e-11 * scale / length);
  EXPECT_NEAR(l, l0, 1e-11 * scale);
  EXPECT_GT(std::abs(sim.discs()->omega[1] - (-0.015)), 1e-5);  // torques acted on the discs
}

// Same seed and thread count: bit-identical trajectories (fixed chunked reductions).
TEST(PdSimulation, DeterministicForSeedAndThreads) {
  pd::Parameters p;
  p.fluid_particles = 3600;
  p.concentration = 0.1;
  p.threads = 2;
  p.seed = 5;
  pd::ParticleDynamics a(p), b(p);
  a.advance(200);  // ~30 list rebuilds with re-sorting
  b.advance(200);
  EXPECT_EQ(a.particles().x, b.particles().x);
  EXPECT_EQ(a.particles().vy, b.particles().vy);
  EXPECT_EQ(a.discs()->omega, b.discs()->omega);
  // Another seed gives another realisation.
  p.seed = 6;
  pd::ParticleDynamics c(p);
  EXPECT_NE(c.discs()->x, a.discs()->x);
}

// A sample's potential energy is summed by the pair loop of the last step of advance()
// (issue 14); it must be the separate pass over the list (potential_energy()) bit for bit,
// with and without discs, on 1 and 2 threads, and the separate pass again once the state
// is changed outside advance() (refresh()).
TEST(PdSimulation, SamplePotentialEnergyFromTheStepEqualsTheSeparatePass) {
  for (double c : {0.0, 0.1}) {
    for (int threads : {1, 2}) {
      pd::Parameters p;
      p.fluid_particles = 3600;
      p.concentration = c;
      p.threads = threads;
      pd::ParticleDynamics sim(p);
      for (int steps : {1, 7, 13}) {
        sim.advance(steps);
        const double separate = sim.potential_energy();
        EXPECT_EQ(sim.sample().potential_energy, separate) << "c " << c << ", " << threads << " threads";
      }
      sim.mutable_particles().x[0] += 0.01 * sim.derived().distance;
      sim.refresh();
      EXPECT_EQ(sim.sample().potential_energy, sim.potential_energy());
    }
  }
}

// The pure fluid (the benchmark's system, thermostat on): two runs with the same seed
// and 2 threads are bit-identical; 1 and 2 threads differ only by rounding (the chunked
// sums differ in order): after 100 steps (~15 list rebuilds, thermostat every step) the
// positions agree to 1e-9 a (rounding differences grow through the dynamics; measured
// 2.5e-14 a after 100 steps; 1e-9 leaves room and still catches any real difference,
// e.g. a force or a thermostat step missing on one chunk, which moves particles by >1e-6 a).
TEST(PdSimulation, PureFluidDeterministicAndThreadCountOnlyRounds) {
  pd::Parameters p;
  p.fluid_particles = 3600;
  p.concentration = 0.0;
  p.seed = 9;
  p.threads = 2;
  pd::ParticleDynamics a(p), b(p);
  a.advance(60);
  a.advance(40);  // two advance() calls (two parallel regions) = one of 100 steps
  b.advance(100);
  EXPECT_EQ(a.particles().x, b.particles().x);
  EXPECT_EQ(a.particles().y, b.particles().y);
  EXPECT_EQ(a.particles().vx, b.particles().vx);
  EXPECT_EQ(a.thermostat()->last_lambda(), b.thermostat()->last_lambda());
  p.threads = 1;
  pd::ParticleDynamics one(p);
  one.advance(100);
  ASSERT_EQ(one.particles().size(), a.particles().size());
  const double a0 = a.derived().distance;
  double worst = 0.0;
  // The same particle order: the sort depends on positions only (equal to rounding, and
  // a particle on a cell boundary could differ: compare by tag).
  std::vector<std::size_t> at(a.particles().size());
  for (std::size_t i = 0; i < at.size(); ++i) at[static_cast<std::size_t>(a.particles().tag[i])] = i;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const std::size_t k = at[static_cast<std::size_t>(one.particles().tag[i])];
    worst = std::max({worst, std::abs(one.particles().x[i] - a.particles().x[k]),
                      std::abs(one.particles().y[i] - a.particles().y[k])});
  }
  std::printf("1 vs 2 threads after 100 steps: largest position difference %.2e a\n", worst / a0);
  EXPECT_LT(worst, 1e-9 * a0);
  EXPECT_GT(a.list_stats().rebuilds, 5);
}

// Checkpoint after 150 steps, continue 150 steps; a fresh simulation resumed from the
// checkpoint and run 150 steps ends in the bit-identical state.
TEST(PdSimulation, CheckpointRoundTripIsBitExact) {
  pd::Parameters p;
  p.fluid_particles = 3600;
  p.concentration = 0.15;
  p.threads = 2;
  p.seed = 3;
  pd::ParticleDynamics a(p);
  a.advance(150);
  const auto path = temp_file("checkpoint.h5");
  {
    auto file = h5::File::create(path);
    a.write_checkpoint(file, "/checkpoint/pd");
    a.write_parameters(file, "/checkpoint/pd");
    file.close();
  }
  a.advance(150);
  pd::ParticleDynamics b(p);
  {
    const auto file = h5::File::open_read(path);
    b.read_checkpoint(file, "/checkpoint/pd");
  }
  EXPECT_EQ(b.step_count(), 150);
  b.advance(150);
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.particles().x, b.particles().x);
  EXPECT_EQ(a.particles().y, b.particles().y);
  EXPECT_EQ(a.particles().vx, b.particles().vx);
  EXPECT_EQ(a.particles().fy, b.particles().fy);
  EXPECT_EQ(a.discs()->angle, b.discs()->angle);
  EXPECT_EQ(a.discs()->omega, b.discs()->omega);
  EXPECT_EQ(a.sample().v_av, b.sample().v_av);
  // A checkpoint of another scene is refused with a clear message.
  p.concentration = 0.0;
  pd::ParticleDynamics c(p);
  const auto file = h5::File::open_read(path);
  EXPECT_THROW(c.read_checkpoint(file, "/checkpoint/pd"), Error);
  std::filesystem::remove(path);
}

// c = 0.6 on the square lattice (76 discs, the paper's highest concentration), driven
// and thermostatted: runs without overlap or blow-up.
TEST(PdSimulation, ConcentrationPointSixLatticeRunsWithoutOverlap) {
  pd::Parameters p;
  p.fluid_particles = 10000;
  p.concentration = 0.6;
  pd::ParticleDynamics sim(p);
  ASSERT_EQ(sim.constants().discs, 76);
  EXPECT_EQ(rigid::resolve_placement(p.placement, p.concentration), rigid::Placement::lattice);
  const double radius = sim.discs()->shape().radius;
  double closest = 1e300;
  for (int k = 0; k < 10; ++k) {  // 1000 steps = 10 t*: the lattice is squeezed by the flow
    sim.advance(100);
    ASSERT_NO_THROW(sim.check_health()) << "step " << sim.step_count();
    closest = std::min(closest, rigid::minimum_centre_distance(sim.box(), sim.discs()->x, sim.discs()->y));
  }
  EXPECT_GT(closest, 2 * radius);
}

// The health check's one-pass test of a healthy state (engine::check_fluid, issue 14)
// must let through exactly what the per-particle checks let through: each fault of a
// single fluid particle is still reported with its message, and a wall particle's state
// is still not checked.
TEST(PdSimulation, HealthCheckReportsEachFaultOfOneFluidParticle) {
  pd::Parameters p;
  p.fluid_particles = 900;
  pd::ParticleDynamics sim(p);
  sim.advance(2);
  ASSERT_NO_THROW(sim.check_health());
  const double vs = sim.derived().sound_speed, length = sim.derived().length;
  std::size_t fluid = 0, wall = 0;
  while (sim.particles().kind[fluid] != Kind::fluid) ++fluid;
  while (sim.particles().kind[wall] == Kind::fluid) ++wall;
  struct Fault {
    const char* what;
    std::function<void(particles::ParticleArrays&)> apply;
  };
  const std::vector<Fault> faults = {
      {"non-finite", [&](particles::ParticleArrays& q) { q.x[fluid] = std::numeric_limits<double>::infinity(); }},
      {"non-finite", [&](particles::ParticleArrays& q) { q.y[fluid] = std::nan(""); }},
      {"non-finite", [&](particles::ParticleArrays& q) { q.vy[fluid] = std::nan(""); }},
      {"moves at", [&](particles::ParticleArrays& q) { q.vx[fluid] = 5.01 * vs; }},
      {"left the channel", [&](particles::ParticleArrays& q) { q.y[fluid] = 1.5 * length; }},
      {"left the channel", [&](particles::ParticleArrays& q) { q.y[fluid] = -0.5 * length; }}};
  for (const auto& fault : faults) {
    const auto saved = sim.particles();
    fault.apply(sim.mutable_particles());
    try {
      sim.check_health();
      ADD_FAILURE() << fault.what << ": not detected";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fault.what), std::string::npos) << e.what();
    }
    sim.mutable_particles() = saved;
  }
  sim.mutable_particles().vx[fluid] = 4.99 * vs;  // below the limit: healthy
  sim.mutable_particles().vy[fluid] = 0.0;
  EXPECT_NO_THROW(sim.check_health());
  sim.mutable_particles().vx[wall] = std::nan("");  // a wall particle is not integrated: not checked
  EXPECT_NO_THROW(sim.check_health());
}

TEST(PdSimulation, BlowUpsAreDetectedNamingTheStep) {
  pd::Parameters p;
  p.fluid_particles = 3600;
  p.concentration = 0.1;
  {
    pd::ParticleDynamics sim(p);
    sim.advance(3);
    EXPECT_NO_THROW(sim.check_health());
    auto& q = sim.mutable_particles();
    std::size_t i = 0;
    while (q.kind[i] != Kind::fluid) ++i;
    q.vx[i] = std::nan("");
    try {
      sim.check_health();
      FAIL() << "NaN not detected";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("step 3"), std::string::npos) << e.what();
    }
  }
  {
    pd::ParticleDynamics sim(p);
    auto* d = sim.mutable_discs();
    d->x[1] = d->x[0] + 1.5 * d->shape().radius;  // push a disc into another
    d->y[1] = d->y[0];
    sim.refresh();
    try {
      sim.check_health();
      FAIL() << "overlap not detected";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
    }
  }
  {
    // A drive far too strong (the "Re x 10 by 10 g" extreme case): the kinetic energy is that
    // of the mean flow, and the message says so instead of blaming the time step. A uniform
    // mean flow of v_s (0.5 m v_s^2 = 3 fa per particle, v_s^2 = 6 fa/m, plus the thermal part)
    // exceeds the runaway limit of 20 T = 2.5 fa.
    pd::ParticleDynamics sim(p);
    auto& q = sim.mutable_particles();
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.kind[i] == Kind::fluid) q.vx[i] += sim.derived().sound_speed;
    }
    try {
      sim.check_health();
      FAIL() << "runaway kinetic energy not detected";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("transonic"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("body_force"), std::string::npos) << e.what();
    }
  }
  {
    // A time step 15 times the paper's: the run blows up and is stopped.
    p.time_step_ratio = 0.15;
    pd::ParticleDynamics sim(p);
    bool caught = false;
    for (int k = 0; k < 200 && !caught; ++k) {
      sim.advance(10);
      try {
        sim.check_health();
      } catch (const Error& e) {
        caught = std::string(e.what()).find("PD blow-up at step") != std::string::npos;
      }
    }
    EXPECT_TRUE(caught);
  }
}

// The initial state of §2/§3: the Poiseuille profile of the pure fluid plus random
// velocities of amplitude v0 = 0.14 v_s with zero net momentum; rho_s g independent of c.
TEST(PdSimulation, InitialStateAndChannelConstants) {
  pd::Parameters p;
  p.fluid_particles = 10000;
  p.concentration = 0.0;
  pd::ParticleDynamics pure(p);
  EXPECT_EQ(pure.discs(), nullptr);  // c = 0 builds no rigid bodies
  EXPECT_EQ(pure.particles().count(Kind::member), 0u);
  const auto& d = pure.derived();
  const auto c0 = pure.constants();
  EXPECT_EQ(c0.fluid_particles, 10000);
  EXPECT_NEAR(c0.length, 200 * 0.98 * 0.3, 1e-12);  // L is the same at every N (eq. 8)
  EXPECT_NEAR(c0.sound_speed, std::sqrt(6 * 0.3 * 0.3 / 0.09), 1e-12);
  EXPECT_NEAR(d.mass, 0.36, 1e-12);
  EXPECT_NEAR(d.distance, 0.6, 1e-12);
  // mg/f = 2.58e-5 at N0; g1 = (N0/N1) g0.
  EXPECT_NEAR(c0.body_force, 4.0 * 2.58e-5 * 0.3 / 0.09, 1e-15);
  // Profile: the binned mean of vx - u(y) is the random part's mean (zero) within noise.
  const double curvature = d.fluid_density * d.reference_body_force / (2 * d.initial_viscosity);
  double sum = 0.0, speed2 = 0.0, count = 0.0;
  const auto& q = pure.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.kind[i] != Kind::fluid) continue;
    const double random_x = q.vx[i] - curvature * q.y[i] * (d.length - q.y[i]);
    sum += random_x;
    speed2 += random_x * random_x + q.vy[i] * q.vy[i];
    count += 1;
  }
  EXPECT_NEAR(sum / count, 0.0, 1e-12);
  EXPECT_NEAR(std::sqrt(speed2 / count), 0.14 * d.sound_speed, 1e-3);
  // With discs: rho_s g = rho_f g0 (the body force renormalised, §2).
  p.concentration = 0.3;
  pd::ParticleDynamics mixed(p);
  const auto c3 = mixed.constants();
  EXPECT_NEAR(c3.density * c3.body_force, d.fluid_density * d.reference_body_force, 1e-12 * c0.body_force);
  EXPECT_GT(c3.density, c0.density);
  EXPECT_EQ(c3.discs, static_cast<std::int64_t>(std::llround(0.3 * 400 / std::numbers::pi)));
  // The discs displace the fluid of their effective area pi (R + a0/2)^2 (the fluid keeps
  // the lattice density), less the sites still trapped against a ring after relaxation;
  // no fluid particle starts closer than 0.75 a to a ring, none feels more than 5 f.
  const auto& relax = mixed.relaxation();
  const auto& dm = mixed.derived();
  const double effective = dm.radius + 0.5 * dm.spacing;
  EXPECT_EQ(static_cast<double>(c3.fluid_particles + static_cast<std::int64_t>(relax.removed)),
            10000 - std::round(static_cast<double>(c3.discs) * std::numbers::pi * effective * effective /
                               (dm.spacing * dm.spacing)));
  EXPECT_LE(relax.removed, 2u);
  EXPECT_GT(relax.initial_force, 100 * dm.force);  // the raw lattice overlaps the rings
  EXPECT_LT(relax.final_force, 5 * dm.force);
  double closest = 1e300;
  const auto& mq = mixed.particles();
  for (std::size_t i = 0; i < mq.size(); ++i) {
    if (mq.kind[i] != Kind::fluid) continue;
    for (std::size_t j = 0; j < mq.size(); ++j) {
      if (mq.kind[j] != Kind::member) continue;
      const double dx = mixed.box().minimum_image(mq.x[i] - mq.x[j]), dy = mq.y[i] - mq.y[j];
      closest = std::min(closest, dx * dx + dy * dy);
    }
  }
  EXPECT_GE(std::sqrt(closest), 0.75 * dm.distance);
  // v_av is the centre-of-mass velocity of all mobile particles, discs included.
  const auto s = mixed.sample();
  double px = 0, mass = 0;
  for (std::size_t i = 0; i < mixed.particles().size(); ++i) {
    if (mixed.particles().kind[i] != Kind::fluid) continue;
    px += mixed.derived().mass * mixed.particles().vx[i];
    mass += mixed.derived().mass;
  }
  for (double v : mixed.discs()->vx) px += mixed.discs()->shape().mass * v;
  mass += mixed.discs()->shape().mass * static_cast<double>(mixed.discs()->count());
  EXPECT_NEAR(s.v_av, px / mass, 1e-13 * std::abs(s.v_av));  // summation order differs
  EXPECT_NEAR(mass / (c3.length * c3.length), c3.density, 1e-12);
}

// `disc_wall: repulsive` (tables/README.md "Session 10": discs at the walls) changes only the
// pairs of disc members with wall particles, to the disc-disc law: the repulsive branch of
// (6), zero force beyond a. So (exact comparisons: the same operations on the same state)
// - the construction is the same (placement and fluid relaxation do not use those pairs):
//   every position equal at step 0;
// - every fluid particle's force is the same (fluid rows never see the class);
// - where members sit within the cut-off of wall particles, the pair energy differs: the
//   repulsive law has no well, so the potential energy is strictly higher;
// - a pure fluid has no such pairs: the two runs stay equal bit for bit.
TEST(PdSimulation, DiscWallRepulsiveChangesOnlyTheMemberWallPairs) {
  pd::Parameters p;
  p.fluid_particles = 3600;
  p.concentration = 0.3;
  p.wall_clearance = 1.0;  // outer rings 1 a from the wall row: member-wall pairs in (a, a_cut)
  p.placement = rigid::Placement::packed;
  pd::Parameters q = p;
  q.disc_wall = pd::Parameters::DiscWall::repulsive;
  pd::ParticleDynamics paper(p), repulsive(q);
  const auto& a = paper.particles();
  const auto& b = repulsive.particles();
  ASSERT_EQ(a.size(), b.size());
  std::size_t near_wall_members = 0;
  const double cut = p.cutoff_ratio * paper.derived().distance;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.y[i], b.y[i]) << i;
    if (a.kind[i] == Kind::fluid) {
      EXPECT_EQ(a.fx[i], b.fx[i]) << i;
      EXPECT_EQ(a.fy[i], b.fy[i]) << i;
    }
    if (a.kind[i] == Kind::member && (a.y[i] < cut || a.y[i] > paper.derived().length - cut)) ++near_wall_members;
  }
  ASSERT_GT(near_wall_members, 0u) << "the placement put no disc near a wall: the test would check nothing";
  EXPECT_GT(repulsive.potential_energy(), paper.potential_energy());

  p.concentration = q.concentration = 0.0;
  pd::ParticleDynamics fluid_a(p), fluid_b(q);
  fluid_a.advance(50);
  fluid_b.advance(50);
  for (std::size_t i = 0; i < fluid_a.particles().size(); ++i) {
    ASSERT_EQ(fluid_a.particles().x[i], fluid_b.particles().x[i]) << i;
    ASSERT_EQ(fluid_a.particles().vx[i], fluid_b.particles().vx[i]) << i;
  }
}
