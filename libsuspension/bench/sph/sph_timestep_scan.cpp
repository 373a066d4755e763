// The largest stable SPH time step (issue 5, "Stability"). Usage:
//   sph_timestep_scan N CONCENTRATION FLOW_STEPS DT1 DT2 ... [--body-force X] [--extrapolated]
// For each dt (in t*), builds the channel (the body force of (8) times X, default 1),
// runs the equilibration of §2.2 and FLOW_STEPS steps of flow with the health check
// (non-finite state, a particle faster than 5 v_s, a density outside (0.5, 1.8) rho0,
// particles through walls, overlapping discs) every 100 steps, and prints "stable" or the
// blow-up message. The largest stable dt is the answer (README records the numbers).
#include <suspension/core/error.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s N CONCENTRATION FLOW_STEPS DT... [--body-force X]\n", argv[0]);
    return 2;
  }
  const long n = std::atol(argv[1]);
  const double c = std::atof(argv[2]);
  const long flow = std::atol(argv[3]);
  double body = 1.0;
  bool extrapolated = false;  // velocity in S_ij: extrapolated instead of the half step
  std::vector<double> steps;
  for (int i = 4; i < argc; ++i) {
    if (std::strcmp(argv[i], "--body-force") == 0 && i + 1 < argc) {
      body = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--extrapolated") == 0) {
      extrapolated = true;
    } else {
      steps.push_back(std::atof(argv[i]));
    }
  }
  double largest = 0;
  for (double dt : steps) {
    suspension::sph::Parameters p;
    p.fluid_particles = n;
    p.concentration = c;
    p.time_step_ratio = dt;
    p.body_force_ratio *= body;
    p.extrapolate_velocity = extrapolated;
    p.wall_clearance = 0.5;  // the 9 x 9 lattice of c = 0.6 fits the walls at N >= 1e4
    p.seed = 3;
    const auto t0 = std::chrono::steady_clock::now();
    std::string verdict = "stable";
    long done = 0, equilibration = 0;
    try {
      suspension::sph::SphSimulation sim(p);
      sim.prepare();
      equilibration = sim.equilibration().steps;
      for (; done < flow; done += 100) {
        sim.advance(100);
        sim.check_health();
      }
    } catch (const suspension::Error& e) {
      verdict = e.what();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("N=%ld c=%.2f dt=%.4f t* (%s velocity in S_ij): %s (equilibration %ld steps, flow %ld steps, %.1f s)\n",
                n, c, dt, extrapolated ? "extrapolated" : "half-step", verdict.c_str(), equilibration, done, s);
    std::fflush(stdout);
    if (verdict == "stable" && dt > largest) largest = dt;
  }
  std::printf("largest stable dt at c = %.2f: %.4f t*\n", c, largest);
  return 0;
}
