// PD engine throughput on the pure-fluid channel (the benchmark's "our side"; see
// bench/README.md). Usage:
//   pd_throughput N STEPS THREADS [WARMUP]
// Builds the §3 reference system scaled to N fluid particles (eq. 8), runs WARMUP steps
// (default 200), then STEPS timed steps, and prints one line:
//   pd N=<fluid> particles=<all incl. walls> threads=<T> steps=<S> seconds=<s>
//      particle_steps_per_s=<fluid particles x steps / s> rebuilds=<list builds>
// Particle-steps count the mobile fluid particles (the walls are frozen), the same count
// as LAMMPS's integrated group.
#include <suspension/methods/pd/particle_dynamics.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s N STEPS THREADS [WARMUP]\n", argv[0]);
    return 2;
  }
  suspension::pd::Parameters p;
  p.fluid_particles = std::atoll(argv[1]);
  const long steps = std::atol(argv[2]);
  p.threads = std::atoi(argv[3]);
  const long warmup = argc > 4 ? std::atol(argv[4]) : 200;
  p.seed = 7;
  if (const char* skin = std::getenv("PD_SKIN")) p.skin = std::atof(skin);  // tuning only
  if (const char* kernel = std::getenv("PD_KERNEL")) {  // rows4 (default) or cluster
    p.pair_kernel = std::string(kernel) == "cluster" ? suspension::pd::Parameters::PairKernel::cluster
                                                     : suspension::pd::Parameters::PairKernel::rows4;
  }
  suspension::pd::ParticleDynamics sim(p);
  sim.advance(warmup);
  const auto builds0 = sim.list_stats().rebuilds;
  auto cpu_seconds = [] {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec);
  };
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  const auto t1 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t1 - t0).count();
  const double cpu = cpu_seconds() - c0;
  const auto fluid = sim.constants().fluid_particles;
  const auto t2 = std::chrono::steady_clock::now();
  const auto s = sim.sample();  // incl. the pair potential energy
  const double sample_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  std::printf("pd N=%lld particles=%zu threads=%d steps=%ld seconds=%.4f cpu_seconds=%.4f particle_steps_per_s=%.6e rebuilds=%lld "
              "pairs=%zu T/fa=%.4f v_av=%.5f sample_s=%.2e\n",
              static_cast<long long>(fluid), sim.particles().size(), p.threads, steps, seconds, cpu,
              static_cast<double>(fluid) * static_cast<double>(steps) / seconds,
              static_cast<long long>(sim.list_stats().rebuilds - builds0), sim.list_stats().pairs,
              s.temperature / (sim.derived().force * sim.derived().distance), s.v_av, sample_seconds);
  return 0;
}
