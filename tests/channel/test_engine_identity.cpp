// Bit-identity of the channel engine (issue 13, "Behaviour does not change"): short PD and
// SPH runs (c = 0 and c = 0.3, 1 and 2 threads) through the library, exactly as the run
// driver sees them (channel::Simulation: advance, sample, add_to_profile, snapshot,
// constants, checkpoint), reduced to one 64-bit checksum each and compared with the values
// recorded from commit 46380e3 (main before the engine was rebuilt). Equal means equal
// bits: every double of the series, of the profile sums and of the final state (positions,
// velocities, forces, disc bodies) enters the checksum as its 8 bytes.
//
// Portability: the build has no -march=native (SUSPENSION_NATIVE is OFF by default) and no
// -ffast-math, and GCC on x86-64 does not contract a*b+c into an FMA without -mfma, so
// the bits are those of IEEE double arithmetic in the source's order plus the libm calls
// (sin, cos, pow, sqrt, exp) of the build machine's glibc; the ASan+UBSan build gives the
// same bits (checked; the sanitizers do not change floating-point code). On another
// architecture (aarch64 contracts to FMA by default) or another libm the values differ:
// the comparison runs on x86-64 only and is skipped elsewhere, saying why.
//
// Re-recorded once since (issue 14): the potential energy of eq. (6) is evaluated by another
// closed-form arrangement and its own logarithm (interactions::SplinePair::energy), which changes only
// the bits of the potential-energy series (<= 1e-15 relative) of PD and of SPH with discs;
// the trajectories, the other series, the profile and the final states are the bits of 46380e3
// (checked by comparing result files of ac1b630 and the new build, PD and SPH, 1 and 2 threads).
// Since issue 14 (session 11) U has its own checksum: the trajectory checksums (everything
// else) were recorded from 8f5a759, whose combined checksums were those above, and PD's
// energy checksums after its pair energies were summed by branch in lane sums (the same
// pair energies, another order: <= 5.1e-14 relative in the series of bench/README
// "Session 11"); SPH's are 8f5a759's.
//
// Session 12 (issue 14): the cases pd_cluster_* are PD with `pair_kernel: cluster` (the
// cluster-pair kernel: the same law, another summation order), recorded from its first
// version (branch issue-14c); its baseline, AVX2 and AVX-512 builds give these same values
// (SUSPENSION_CLUSTER_ISA=baseline|avx2|avx512). The pd_* cases (pair_kernel: rows4, the
// default) are unchanged.
//
// To record new values after a deliberate change of the physics:
//   SUSPENSION_PRINT_CHECKSUMS=1 ./channel_engine_identity_tests
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>
#include <suspension/methods/pd/register.hpp>
#include <suspension/methods/sph/register.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

using namespace suspension;

namespace {

// FNV-1a over the bytes of the values, in order.
struct Checksum {
  std::uint64_t value = 1469598103934665603ull;
  void bytes(const void* data, std::size_t size) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) {
      value ^= b[k];
      value *= 1099511628211ull;
    }
  }
  void add(double x) { bytes(&x, sizeof x); }
  void add(std::int64_t x) { bytes(&x, sizeof x); }
  void add(const std::vector<double>& v) {
    add(static_cast<std::int64_t>(v.size()));
    for (double x : v) add(x);
  }
};

// The potential energy goes to its own checksum: it is a diagnostic of the series that
// no step reads, and its evaluation may change in the last bits (issue 14) while the
// trajectory must not.
void add_sample(Checksum& sum, Checksum& energy, const channel::Sample& s) {
  for (double x : {s.time, s.v_av, s.kinetic_energy, s.temperature, s.momentum_x, s.momentum_y}) sum.add(x);
  energy.add(s.potential_energy);
}

void add_state(Checksum& sum, const particles::ParticleArrays& p, const rigid::RigidDiscs* discs) {
  for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.fx, &p.fy}) sum.add(*v);
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum.add(static_cast<std::int64_t>(p.kind[i]));
    sum.add(static_cast<std::int64_t>(p.tag[i]));
  }
  if (discs) {
    for (const auto* v : {&discs->x, &discs->y, &discs->angle, &discs->vx, &discs->vy, &discs->omega, &discs->fx,
                          &discs->fy, &discs->torque}) {
      sum.add(*v);
    }
  }
}

// The scenes: small N and R = L/10 so that c = 0.3 has ~10 discs; random placement.
std::string scene_text(const std::string& method, double concentration, int threads) {
  (void)threads;
  std::string text = "fluid_particles: 1600\nconcentration: " + std::to_string(concentration) +
                     "\nradius_over_length: 0.1\n";
  if (method == "sph") text += "wall_clearance: 0.5\n";
  if (method == "pd-cluster") text += "pair_kernel: cluster\n";
  return text;
}

std::unique_ptr<channel::Simulation> build(const std::string& method, double concentration, int threads) {
  auto scene = yaml::Reader::load_string(scene_text(method, concentration, threads), "<engine-identity>");
  channel::CommonOptions options;
  options.seed = 7;
  options.threads = threads;
  if (method == "pd" || method == "pd-cluster") {
    return std::make_unique<pd::ParticleDynamics>(pd::parameters_from_scene(scene, options));
  }
  return std::make_unique<sph::SphSimulation>(sph::parameters_from_scene(scene, options));
}

const particles::ParticleArrays& arrays(const channel::Simulation& sim) {
  if (const auto* p = dynamic_cast<const pd::ParticleDynamics*>(&sim)) return p->particles();
  return dynamic_cast<const sph::SphSimulation&>(sim).particles();
}
const rigid::RigidDiscs* discs(const channel::Simulation& sim) {
  if (const auto* p = dynamic_cast<const pd::ParticleDynamics*>(&sim)) return p->discs();
  return dynamic_cast<const sph::SphSimulation&>(sim).discs();
}

// Steps of the runs: PD at dt = 0.01 t*, SPH at its own dt; a few list rebuilds each.
constexpr std::int64_t segment = 10, segments = 200;  // 2000 steps, a sample every 10

struct Checksums {
  std::uint64_t trajectory = 0, energy = 0;
};

// The run: 2000 steps, sampled every 10 (series and profile), a checkpoint at step 1000
// read into a fresh simulation that finishes the run; the trajectory checksum covers the
// series but U, the profile sums, the constants, the final state and a snapshot, the
// energy checksum the series of U.
Checksums run_checksum(const std::string& method, double concentration, int threads) {
  Checksum sum, energy;
  auto sim = build(method, concentration, threads);
  channel::ProfileBins bins;
  bins.length = sim->constants().length;
  bins.bins = 20;
  bins.count.assign(20, 0.0);
  bins.sum_vx = bins.sum_vx2 = bins.sum_thermal = bins.count;
  add_sample(sum, energy, sim->sample());
  const auto dir = std::filesystem::temp_directory_path() /
                   ("suspension-engine-identity-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file_name = dir / (method + "-" + std::to_string(threads) + ".h5");
  for (std::int64_t s = 0; s < segments; ++s) {
    if (s == segments / 2) {
      {
        auto file = h5::File::create(file_name);
        sim->write_checkpoint(file, "/checkpoint");
      }
      auto fresh = build(method, concentration, threads);
      const auto file = h5::File::open_read(file_name);
      fresh->read_checkpoint(file, "/checkpoint");
      sim = std::move(fresh);
    }
    sim->advance(segment);
    sim->check_health();
    add_sample(sum, energy, sim->sample());
    sim->add_to_profile(bins);
  }
  std::filesystem::remove_all(dir);
  for (const auto* v : {&bins.count, &bins.sum_vx, &bins.sum_vx2, &bins.sum_thermal}) sum.add(*v);
  const auto c = sim->constants();
  for (double x : {c.length, c.body_force, c.density, c.fluid_mass, c.sound_speed, c.time_unit,
                   c.reference_viscosity, c.particle_distance, c.disc_radius, c.disc_ring_radius}) {
    sum.add(x);
  }
  if (concentration > 0) {
    EXPECT_GE(c.discs, 8) << "the c = 0.3 scene should build about 10 discs";
  }
  sum.add(c.fluid_particles);
  sum.add(c.discs);
  sum.add(sim->step_count());
  sum.add(sim->time());
  add_state(sum, arrays(*sim), discs(*sim));
  const auto snap = sim->snapshot();
  sum.add(snap.x);
  sum.add(snap.y);
  sum.add(snap.disc_angle);
  for (auto id : snap.id) sum.add(static_cast<std::int64_t>(id));
  return {sum.value, energy.value};
}

struct Case {
  const char* method;
  double concentration;
  int threads;
  std::uint64_t trajectory;  // recorded from commit 46380e3 (without U: from 8f5a759, which had its bits)
  std::uint64_t energy;      // the series of U (last recorded: issue 14, above)
};

class EngineIdentity : public ::testing::TestWithParam<Case> {};

TEST_P(EngineIdentity, SameBitsAsBeforeTheEngine) {
  const Case& c = GetParam();
  const Checksums got = run_checksum(c.method, c.concentration, c.threads);
  if (std::getenv("SUSPENSION_PRINT_CHECKSUMS")) {
    std::printf("  {\"%s\", %.1f, %d, 0x%016" PRIx64 "ull, 0x%016" PRIx64 "ull},\n", c.method, c.concentration,
                c.threads, got.trajectory, got.energy);
  }
#if !defined(__x86_64__)
  GTEST_SKIP() << "the recorded checksums are x86-64 bits (see the file comment); got " << got.trajectory;
#endif
  EXPECT_EQ(got.trajectory, c.trajectory) << c.method << " c = " << c.concentration << ", " << c.threads
                                          << " threads: the state differs from commit 46380e3 (a change of the "
                                             "physics or of the order of a sum); if deliberate, record new values "
                                             "(file comment)";
  EXPECT_EQ(got.energy, c.energy) << c.method << " c = " << c.concentration << ", " << c.threads
                                  << " threads: the series of the potential energy changed; if deliberate (its "
                                     "evaluation or summation order), record the new energy value (file comment)";
}

// Two equal runs agree (the precondition of the comparison above; it would fail, e.g.,
// with an uninitialised buffer).
TEST(EngineIdentity, RepeatedRunIsIdentical) {
  for (const char* method : {"pd", "pd-cluster"}) {
    const Checksums a = run_checksum(method, 0.3, 2), b = run_checksum(method, 0.3, 2);
    EXPECT_EQ(a.trajectory, b.trajectory) << method;
    EXPECT_EQ(a.energy, b.energy) << method;
  }
}

// The one checkpoint reader (engine/state_file.hpp) checks every particle kind for both
// methods (SPH's former copy had lost the check): a kind out of {0, 1, 2} is an error
// naming the dataset, not a silent reinterpretation.
TEST(EngineCheckpoint, AnInvalidParticleKindIsRejectedByPdAndSph) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("suspension-engine-kind-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const std::string method : {"pd", "sph"}) {
    const auto path = dir / (method + ".h5");
    auto sim = build(method, 0.0, 1);
    {
      auto file = h5::File::create(path);
      sim->write_checkpoint(file, "/checkpoint");
      auto kind = file.read_ints("/checkpoint/kind");
      kind[3] = 7;
      file.write("/checkpoint/kind", kind);
      file.close();
    }
    auto fresh = build(method, 0.0, 1);
    const auto file = h5::File::open_read(path);
    try {
      fresh->read_checkpoint(file, "/checkpoint");
      ADD_FAILURE() << method << ": a checkpoint with particle kind 7 was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("invalid particle kind"), std::string::npos) << method << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("/checkpoint/kind"), std::string::npos) << method << ": " << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Runs, EngineIdentity,
                         ::testing::Values(Case{"pd", 0.0, 1, 0x3c9ff1a1da3a573cull, 0xdbf3dd40fbd25e2full},
                                           Case{"pd", 0.0, 2, 0x761b8dff9fb164cbull, 0x018f65fcd70b182cull},
                                           Case{"pd", 0.3, 1, 0x1b8a58baa69a9e94ull, 0x578b9d94b41c4ab0ull},
                                           Case{"pd", 0.3, 2, 0xeb8ca7b56b4d73baull, 0xa6a8226f4f02c593ull},
                                           Case{"pd-cluster", 0.0, 1, 0x70440414f617155eull, 0x339e9dc311c1c2ddull},
                                           Case{"pd-cluster", 0.0, 2, 0x667dcd1a7338bbbdull, 0x07411e2825297d26ull},
                                           Case{"pd-cluster", 0.3, 1, 0x84e19023b8170eb3ull, 0x453a98690d782164ull},
                                           Case{"pd-cluster", 0.3, 2, 0x8efc3e8161f28c78ull, 0xc0a5d87b79db44bdull},
                                           Case{"sph", 0.0, 1, 0x99a4d665d155d009ull, 0xfd1b1de846b2663aull},
                                           Case{"sph", 0.0, 2, 0x1485d851fb1672f6ull, 0x4c730e9b1603be23ull},
                                           Case{"sph", 0.3, 1, 0xaa21fa98912146d7ull, 0xaca3d96afe7769acull},
                                           Case{"sph", 0.3, 2, 0xe8db89dea2af5f84ull, 0x0f8d5b330420b897ull}),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string name = param_info.param.method;
                           if (name == "pd-cluster") name = "pd_cluster";
                           return name + (param_info.param.concentration > 0 ? "_c03" : "_c0") +
                                  "_" + std::to_string(param_info.param.threads) + "threads";
                         });

}  // namespace
