// Time-step stability scan of the PD engine (see bench/README.md):
//   pd_timestep_scan N C DURATION THREADS dt1 dt2 ...     (dt in units of t*)
// For each dt, two runs of DURATION t* from the same initial state (seed 1):
//  * driven: the paper's channel (body force, thermostat); "stable" = check_health()
//    passes at every 1/100 of the run (no NaN, no runaway speed/energy, no overlapping
//    discs); the final thermal temperature T/T0 is printed (it still rises from the
//    initial ~0.45 T0 towards T0 over the first ~200 t*);
//  * NVE: thermostat and body force off; reports the largest |E - E0| per particle in
//    units of fa (the leap-frog error grows as dt^2 while stable).
// Prints one line per dt.
#include <suspension/core/error.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s N C DURATION THREADS dt1 [dt2 ...]\n", argv[0]);
    return 2;
  }
  suspension::pd::Parameters base;
  base.fluid_particles = std::atoll(argv[1]);
  base.concentration = std::atof(argv[2]);
  const double duration = std::atof(argv[3]);
  base.threads = std::atoi(argv[4]);
  std::printf("# N=%lld c=%g duration=%g t*\n", static_cast<long long>(base.fluid_particles), base.concentration, duration);
  std::printf("# dt/t*   driven            T/T0    NVE max|dE|/(N fa)\n");
  for (int k = 5; k < argc; ++k) {
    const double dt = std::atof(argv[k]);
    const auto steps = static_cast<std::int64_t>(std::llround(duration / dt));
    const std::int64_t chunk = std::max<std::int64_t>(1, steps / 100);
    std::string driven = "stable", reason;
    double temperature = 0;
    {
      suspension::pd::Parameters p = base;
      p.time_step_ratio = dt;
      suspension::pd::ParticleDynamics sim(p);
      try {
        for (std::int64_t s = 0; s < steps; s += chunk) {
          sim.advance(chunk);
          sim.check_health();
        }
        temperature = sim.sample().temperature / sim.derived().temperature;
      } catch (const suspension::Error& e) {
        driven = "blow-up@" + std::to_string(sim.step_count());
        reason = e.what();
      }
    }
    double worst = NAN;
    {
      suspension::pd::Parameters p = base;
      p.time_step_ratio = dt;
      p.thermostat_on = false;
      p.body_force_on = false;
      suspension::pd::ParticleDynamics sim(p);
      const double norm = static_cast<double>(sim.constants().fluid_particles) * sim.derived().force * sim.derived().distance;
      const double e0 = sim.kinetic_energy() + sim.potential_energy();
      worst = 0;
      try {
        for (std::int64_t s = 0; s < steps; s += chunk) {
          sim.advance(chunk);
          sim.check_health();
          worst = std::max(worst, std::abs(sim.kinetic_energy() + sim.potential_energy() - e0) / norm);
        }
      } catch (const suspension::Error&) {
        worst = INFINITY;
      }
    }
    std::printf("%-8.4f %-17s %-7.3f %.3e  %s\n", dt, driven.c_str(), temperature, worst, reason.c_str());
    std::fflush(stdout);
  }
  return 0;
}
