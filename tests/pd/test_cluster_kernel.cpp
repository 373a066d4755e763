// PD's cluster-pair kernel (`pair_kernel: cluster`, particles/cluster_pairs.hpp, issue 14):
// its forces against the reference pair sum, Newton's third law, the energy of an NVE run
// against the row kernel's, determinism (seed, threads, checkpoint), the step's energy
// against the separate pass, the same bits from every instruction-set build, and the
// scene key. Tolerances and their reasons are stated at each check.
#include <suspension/core/error.hpp>
#include <suspension/interactions/spline_pair.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>
#include <suspension/methods/pd/register.hpp>
#include <suspension/particles/cluster_pairs.hpp>
#include <suspension/rigid/placement.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>

using namespace suspension;
using particles::Kind;
using Kernel = pd::Parameters::PairKernel;

namespace {

pd::Parameters scene(std::int64_t n, double c, Kernel kernel, int threads = 1) {
  pd::Parameters p;
  p.fluid_particles = n;
  p.concentration = c;
  p.pair_kernel = kernel;
  p.threads = threads;
  p.seed = 11;
  return p;
}

// The reference: every pair of the system once (O(N^2)), minimum image along x, the law
// PD gives it (eq. 6 for a pair with a fluid end and member-wall under disc_wall: paper;
// the repulsive law for members of different discs; none for wall-wall and same-disc
// pairs), summed in long double. Also, per particle, the sum of the pair forces' moduli
// (the scale of the rounding of any order of summation).
struct Reference {
  std::vector<long double> fx, fy;
  std::vector<double> scale;
};

Reference reference_forces(const pd::ParticleDynamics& sim) {
  const auto& p = sim.particles();
  const auto& d = sim.derived();
  const auto eq6 = interactions::SplinePair(interactions::SplinePair::make(d.distance, d.force, sim.params().cutoff_ratio));
  const auto contact = interactions::RepulsivePair(interactions::RepulsivePair::make(d.distance, d.force));
  const bool wall_repulsive = sim.params().disc_wall == pd::Parameters::DiscWall::repulsive;
  const std::size_t n = p.size();
  Reference r{std::vector<long double>(n, 0.0L), std::vector<long double>(n, 0.0L), std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Kind a = p.kind[i], b = p.kind[j];
      if (a == Kind::wall && b == Kind::wall) continue;
      if (a == Kind::member && b == Kind::member && p.body[i] == p.body[j]) continue;
      const bool repulsive = (a == Kind::member && b == Kind::member) ||
                             (wall_repulsive && ((a == Kind::member && b == Kind::wall) ||
                                                 (a == Kind::wall && b == Kind::member)));
      const double dx = sim.box().minimum_image(p.x[i] - p.x[j]), dy = p.y[i] - p.y[j];
      const double r2 = dx * dx + dy * dy;
      const double s = repulsive ? contact.force_over_r(r2) : eq6.force_over_r(r2);
      if (s == 0.0) continue;
      r.fx[i] += static_cast<long double>(s) * dx;
      r.fy[i] += static_cast<long double>(s) * dy;
      r.fx[j] -= static_cast<long double>(s) * dx;
      r.fy[j] -= static_cast<long double>(s) * dy;
      const double m = std::abs(s) * std::sqrt(r2);
      r.scale[i] += m;
      r.scale[j] += m;
    }
  }
  return r;
}

// The largest |F - F_ref| over the particles, relative to that particle's scale.
double worst_relative_error(const pd::ParticleDynamics& sim, const Reference& r) {
  const auto& p = sim.particles();
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (r.scale[i] == 0.0) continue;
    const double ex = static_cast<double>(static_cast<long double>(p.fx[i]) - r.fx[i]);
    const double ey = static_cast<double>(static_cast<long double>(p.fy[i]) - r.fy[i]);
    worst = std::max(worst, std::hypot(ex, ey) / r.scale[i]);
  }
  return worst;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("suspension_cluster_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

// The forces after a driven run (list rebuilds, particles across x = 0 = L, discs with
// their member-wall and member-member pairs) against the reference, for both kernels.
// Tolerance 1e-14 of the particle's sum of pair-force moduli: each pair force is the
// law's value to a few ulp (the cluster kernel's clamp of u differs from force_over_r's by
// rounding, <= 2e-16 relative), and a sum of ~20 such terms in any order is within
// ~20 x 2.2e-16 = 4.4e-15 of that scale; measured <= 4e-16 for both kernels. A missing or
// doubled pair (a pair beyond the list, a wrong image, a dummy particle's force) is an
// error of order 1/20 of the scale or more.
TEST(PdClusterKernel, ForcesEqualTheReferencePairSum) {
  for (double c : {0.0, 0.2}) {
    for (int threads : {1, 2}) {
      for (Kernel kernel : {Kernel::rows4, Kernel::cluster}) {
        pd::ParticleDynamics sim(scene(3600, c, kernel, threads));
        sim.advance(150);
        const Reference r = reference_forces(sim);
        const double worst = worst_relative_error(sim, r);
        std::printf("c = %.1f, %d threads, %s: largest relative force error %.2e\n", c, threads,
                    kernel == Kernel::cluster ? "cluster" : "rows4", worst);
        EXPECT_LT(worst, 1e-14) << "c = " << c << ", " << threads << " threads";
        EXPECT_GT(sim.list_stats().rebuilds, 10);
      }
    }
  }
}

// The same at the production's settings (N = 1e4, c = 0.3, placement packed, disc_wall
// repulsive, sample_interval-free stepping) after 2000 steps (~300 list rebuilds): the
// kernel's list stays complete over many rebuilds and discs crossing x = 0 = L.
TEST(PdClusterKernel, ForcesEqualTheReferencePairSumAtProductionSettings) {
  pd::Parameters p = scene(10000, 0.3, Kernel::cluster);
  p.placement = rigid::Placement::packed;
  p.disc_wall = pd::Parameters::DiscWall::repulsive;
  pd::ParticleDynamics sim(p);
  sim.advance(2000);
  const double worst = worst_relative_error(sim, reference_forces(sim));
  std::printf("N = 1e4, c = 0.3, packed, repulsive, 2000 steps: largest relative force error %.2e\n", worst);
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(sim.list_stats().rebuilds, 100);
}

// Newton's third law: every pair adds F to one particle and -F to the other (a tile's j
// forces are the negated sum of its i forces' terms), so the pair forces on all particles
// sum to zero to rounding. Tolerance 1e-14 of the sum of |F_i| (a sum of ~1e4 terms of
// either sign, each rounded: measured ~4e-18); a one-sided pair breaks it by O(1/N).
TEST(PdClusterKernel, PairForcesSumToZero) {
  for (double c : {0.0, 0.2}) {
    pd::ParticleDynamics sim(scene(3600, c, Kernel::cluster));
    sim.advance(100);
    const auto& p = sim.particles();
    long double sx = 0, sy = 0;
    double total = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      sx += p.fx[i];
      sy += p.fy[i];
      total += std::hypot(p.fx[i], p.fy[i]);
    }
    const double net = std::hypot(static_cast<double>(sx), static_cast<double>(sy));
    std::printf("c = %.1f: |sum F| / sum |F| = %.2e\n", c, net / total);
    EXPECT_LT(net, 1e-14 * total) << "c = " << c;
  }
}

// NVE (no thermostat, no drive, 400 fluid particles, 2e4 steps = 200 t*): the total
// energy oscillates at O(dt^2) without drift, as with the row kernel. Bounds: those of
// PdSimulation.EnergyBoundedOverHundredThousandStepsNve (max |E - E0| < 5e-4 N fa, drift
// first to last tenth < 1e-4 N fa), and the cluster kernel's largest deviation within 2x
// of the row kernel's (the same integrator and law: the rounding of the forces does not
// enter the energy error at this order; measured ratio ~1).
TEST(PdClusterKernel, NveEnergyErrorAsTheRowKernels) {
  double worst_of[2] = {0, 0};
  for (Kernel kernel : {Kernel::rows4, Kernel::cluster}) {
    pd::Parameters p = scene(400, 0.0, kernel);
    p.thermostat_on = false;
    p.body_force_on = false;
    p.initial_flow = false;
    pd::ParticleDynamics sim(p);
    const double fa = sim.derived().force * sim.derived().distance;
    const double n = static_cast<double>(sim.constants().fluid_particles);
    const double e0 = sim.kinetic_energy() + sim.potential_energy();
    double worst = 0.0, first = 0.0, last = 0.0;
    const int blocks = 200;
    for (int b = 0; b < blocks; ++b) {
      sim.advance(100);
      const double de = sim.kinetic_energy() + sim.sample().potential_energy - e0;
      worst = std::max(worst, std::abs(de));
      if (b < blocks / 10) first += de / (blocks / 10);
      if (b >= blocks - blocks / 10) last += de / (blocks / 10);
    }
    std::printf("%s: max |E - E0| = %.3e N fa, drift %.3e N fa\n", kernel == Kernel::cluster ? "cluster" : "rows4",
                worst / (n * fa), (last - first) / (n * fa));
    EXPECT_LT(worst / (n * fa), 5e-4);
    EXPECT_LT(std::abs(last - first) / (n * fa), 1e-4);
    worst_of[kernel == Kernel::cluster ? 1 : 0] = worst;
  }
  EXPECT_LT(worst_of[1], 2.0 * worst_of[0]);
}

// Determinism: the same seed and thread count give the same bits; a checkpoint read into
// a fresh simulation continues bit for bit (the cluster list is rebuilt from the list's
// build positions, as the row list is); the step's potential energy is the separate pass's.
TEST(PdClusterKernel, DeterministicCheckpointExactAndStepEnergyEqualsTheSeparatePass) {
  for (int threads : {1, 2}) {
    const pd::Parameters p = scene(3600, 0.15, Kernel::cluster, threads);
    pd::ParticleDynamics a(p), b(p);
    a.advance(120);
    b.advance(120);
    EXPECT_EQ(a.particles().x, b.particles().x);
    EXPECT_EQ(a.particles().vy, b.particles().vy);
    EXPECT_EQ(a.sample().potential_energy, a.potential_energy()) << threads << " threads";
    const auto path = temp_file("checkpoint-" + std::to_string(threads) + ".h5");
    {
      auto file = h5::File::create(path);
      a.write_checkpoint(file, "/checkpoint/pd");
      file.close();
    }
    a.advance(130);
    pd::ParticleDynamics c(p);
    {
      const auto file = h5::File::open_read(path);
      c.read_checkpoint(file, "/checkpoint/pd");
    }
    EXPECT_EQ(c.sample().potential_energy, b.sample().potential_energy);  // the separate pass after a resume
    c.advance(130);
    EXPECT_EQ(a.particles().x, c.particles().x) << threads << " threads";
    EXPECT_EQ(a.particles().vx, c.particles().vx);
    EXPECT_EQ(a.particles().fy, c.particles().fy);
    EXPECT_EQ(a.discs()->omega, c.discs()->omega);
    EXPECT_EQ(a.sample().potential_energy, c.sample().potential_energy);
    std::filesystem::remove(path);
  }
}

// The baseline x86-64, AVX2 and AVX-512 builds of the kernel do the same operations in the
// same order: the same force buffer and the energy's r^2 buffers, bit for bit, on a state with discs and
// boundary tiles (builds the CPU lacks are skipped).
TEST(PdClusterKernel, EveryInstructionSetBuildGivesTheSameBits) {
  pd::ParticleDynamics sim(scene(3600, 0.2, Kernel::cluster));
  sim.advance(50);
  const auto& p = sim.particles();
  const auto& d = sim.derived();
  const auto law = interactions::SplinePair(interactions::SplinePair::make(d.distance, d.force, sim.params().cutoff_ratio));
  particles::ClusterPairList cl;
  cl.build(sim.box(), p.x, p.y, p.kind, sim.derived().cutoff + sim.params().skin * d.distance,
           sim.params().skin * d.distance, 2.0 * d.spacing, 1);
  std::size_t boundary = 0;
  for (std::size_t q = 0; q < cl.i_clusters(); ++q) boundary += cl.first_tile(q + 1) - cl.first_boundary(q);
  EXPECT_GT(boundary, 0u) << "the state should have tiles across x = 0 = L";
  auto run = [&](auto kernel) {
    std::vector<double> f(8 * cl.clusters(), 0.0);
    const std::size_t room = 16 * cl.tiles() + 24;
    std::vector<double> inner(room), outer(room);
    particles::detail::TileEnergy e{inner.data(), outer.data(), 0, 0, law.cutoff2(), law.energy_branch2()};
    kernel(cl, 0, cl.i_clusters(), sim.box().length, law, f.data(), &e);
    f.insert(f.end(), inner.begin(), inner.begin() + static_cast<std::ptrdiff_t>(e.inner_count));
    f.insert(f.end(), outer.begin(), outer.begin() + static_cast<std::ptrdiff_t>(e.outer_count));
    f.push_back(static_cast<double>(e.inner_count));
    return f;
  };
  const auto base = run(particles::detail::cluster_rows_baseline<interactions::SplinePair, true>);
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx2")) {
    const auto avx2 = run(particles::detail::cluster_rows_avx2<interactions::SplinePair, true>);
    EXPECT_EQ(0, std::memcmp(base.data(), avx2.data(), base.size() * sizeof(double)));
  }
  if (__builtin_cpu_supports("avx512f")) {
    const auto avx512 = run(particles::detail::cluster_rows_avx512<interactions::SplinePair, true>);
    EXPECT_EQ(0, std::memcmp(base.data(), avx512.data(), base.size() * sizeof(double)));
  }
#endif
}

// The scene key: both values read, anything else is an error naming the key, the value
// and the allowed values.
TEST(PdClusterKernel, SceneKeyReadsBothValuesAndRejectsOthers) {
  channel::CommonOptions options;
  for (const std::string value : {"rows4", "cluster"}) {
    auto s = yaml::Reader::load_string("pair_kernel: " + value + "\n", "<kernel>");
    const auto p = pd::parameters_from_scene(s, options);
    EXPECT_EQ(p.pair_kernel, value == "cluster" ? Kernel::cluster : Kernel::rows4);
  }
  auto s = yaml::Reader::load_string("pair_kernel: tiles\n", "<kernel>");
  try {
    (void)pd::parameters_from_scene(s, options);
    ADD_FAILURE() << "pair_kernel: tiles was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const char* part : {"pair_kernel", "tiles", "rows4", "cluster"}) {
      EXPECT_NE(what.find(part), std::string::npos) << part << " missing in: " << what;
    }
  }
}
