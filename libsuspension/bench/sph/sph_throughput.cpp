// SPH engine throughput on the pure-fluid channel, side by side with our PD engine on the
// same N and thread count (Debian's LAMMPS has no SPH package). Usage:
//   sph_throughput N STEPS THREADS [REPEATS=3] [WARMUP=200]
// Builds the §3 reference systems of both methods scaled to N fluid particles (eq. 8),
// equilibrates the SPH one (not timed), runs WARMUP untimed and STEPS timed steps per
// repeat and prints, per method, the median over the repeats of
//   particle-steps/s  (mobile fluid particles x steps / wall seconds, as LAMMPS counts)
// and for SPH the pair evaluations per second (listed pairs x 2 passes, density and
// forces, per step / wall seconds), and the ratio SPH / PD. Aim (issue 5): >= 1/3.
#include <suspension/methods/pd/particle_dynamics.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
// FNV-1a over the bits of the SPH state (positions, velocities, forces, densities in the
// particles' current order): equal across builds iff the runs are bit-for-bit identical.
std::uint64_t state_checksum(const suspension::sph::SphSimulation& sim) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const std::vector<double>& v) {
    for (double d : v) {
      h ^= std::bit_cast<std::uint64_t>(d);
      h *= 1099511628211ULL;
    }
  };
  const auto& p = sim.particles();
  mix(p.x);
  mix(p.y);
  mix(p.vx);
  mix(p.vy);
  mix(p.fx);
  mix(p.fy);
  mix(sim.density());
  return h;
}
template <class Sim>
double timed(Sim& sim, long steps) {
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s N STEPS THREADS [REPEATS] [WARMUP]\n", argv[0]);
    return 2;
  }
  const long n = std::atol(argv[1]), steps = std::atol(argv[2]);
  const int threads = std::atoi(argv[3]);
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
  const long warmup = argc > 5 ? std::atol(argv[5]) : 200;

  suspension::sph::Parameters sp;
  sp.fluid_particles = n;
  sp.threads = threads;
  sp.seed = 7;
  if (const char* skin = std::getenv("SPH_SKIN")) sp.skin = std::atof(skin);  // tuning only
  // Determinism checks with discs (the checksum below); not a throughput setting.
  if (const char* c = std::getenv("SPH_CONCENTRATION")) sp.concentration = std::atof(c);
  suspension::sph::SphSimulation sph(sp);
  sph.prepare();
  sph.advance(warmup);
  suspension::pd::Parameters pp;
  pp.fluid_particles = n;
  pp.threads = threads;
  pp.seed = 7;
  suspension::pd::ParticleDynamics pd(pp);
  pd.advance(warmup);

  std::vector<double> sph_rate, pd_rate, sph_pairs;
  const auto fluid_sph = static_cast<double>(sph.constants().fluid_particles);
  const auto fluid_pd = static_cast<double>(pd.constants().fluid_particles);
  for (int r = 0; r < repeats; ++r) {  // interleaved, so that load changes hit both
    const double s = timed(sph, steps);
    sph_rate.push_back(fluid_sph * static_cast<double>(steps) / s);
    sph_pairs.push_back(2.0 * static_cast<double>(sph.list_stats().pairs) * static_cast<double>(steps) / s);
    const double q = timed(pd, steps);
    pd_rate.push_back(fluid_pd * static_cast<double>(steps) / q);
  }
  const double a = median(sph_rate), b = median(pd_rate);
  std::printf("N=%ld threads=%d steps=%ld repeats=%d: SPH %.4e particle-steps/s (pair evaluations %.4e /s, %zu listed "
              "pairs), PD %.4e particle-steps/s, SPH/PD = %.3f\n",
              n, threads, steps, repeats, a, median(sph_pairs), sph.list_stats().pairs, b, a / b);
  std::printf("SPH state checksum %016llx (step %lld)\n", static_cast<unsigned long long>(state_checksum(sph)),
              static_cast<long long>(sph.step_count()));
  return 0;
}
