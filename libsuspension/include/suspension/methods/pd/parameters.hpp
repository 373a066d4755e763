// Parameters of a PD channel simulation (§2.1 and §3 of the seed paper), as a plain
// struct with the paper's values as defaults, and the quantities derived from them at
// the resolution N by the scaling relations (8). The physics never sees YAML: the scene
// is read into this struct by pd/scene.cpp.
//
// Units: the paper's unit system, in which the reference system (N0 = 4e4 particles)
// has m = 0.09, a = 0.3, f = 0.3 (so v_s = sqrt(6fa/m) = 2.449 and t* = 2 pi sqrt(ma/6f)
// = 0.7695). Ratios marked (a), (t*), (v_s), (fa) are in those units of the simulated
// resolution N.
#pragma once

#include <suspension/engine/channel_scale.hpp>
#include <suspension/rigid/placement.hpp>

#include <cstdint>
#include <string>

namespace suspension::pd {

struct Parameters {
  // Resolution and suspension.
  std::int64_t fluid_particles = 40000;  // N: the fluid lattice is n x n, n = round(sqrt(N))
  double concentration = 0.0;            // c = pi R^2 N_p / L^2, in [0, 0.7]
  double radius_over_length = 0.05;      // R / L (§3: 1/20)
  double density_ratio = 2.0;            // rho_p / rho_f (§3: 2)
  rigid::Placement placement = rigid::Placement::automatic;  // random (c <= 0.4) | lattice

  // Reference system of §3 at N0 (scaled to N by eq. 8).
  double reference_particles = 4e4;  // N0
  double mass = 0.09;                // m at N0
  double distance = 0.3;             // a at N0
  double force = 0.3;                // f at N0
  double body_force_ratio = 2.58e-5;  // m g / f at N0 and c = 0 (g scales as N0/N, eq. 8)
  bool body_force_on = true;         // false: no driving (equilibrium / NVE runs)

  // Numerical parameters of §3 (dimensionless).
  double lattice_ratio = 0.98;     // a0 / a
  double cutoff_ratio = 2.1;       // a_cut / a
  double time_step_ratio = 0.01;   // dt / t*
  double random_velocity = 0.14;   // v0 / v_s

  // Berendsen strip thermostat.
  bool thermostat_on = true;
  double strip_width = 5.0;       // (a): strip x in [0, 5a)
  double time_constant = 1.0;     // (t*): Berendsen tau (see README for the choice)
  double temperature = 0.125;     // T / (f a), T = thermal kinetic energy per particle

  // Initial flow: Poiseuille u(y) = rho_f g y (L - y) / (2 mu0) of the pure fluid.
  // mu0 <= 0: the built-in estimate (README), scaled to N by (8): mu ~ sqrt(N0/N).
  double initial_viscosity = 0.0;  // mu0 (paper units of the resolution N)
  bool initial_flow = true;        // false: start at rest (plus the random velocities)

  // Construction details (the paper is silent; see README).
  int wall_rows = 2;               // rows of frozen fluid particles per wall (§2: two)
  double skin = 0.4;               // (a): Verlet-list skin (measured optimum 0.4-0.5, README)
  double disc_gap = 1.0;           // (a): minimum gap between disc surfaces at placement
  double wall_clearance = 1.0;     // (a): minimum gap between a disc's outer ring and the innermost wall row
  double fluid_exclusion = 0.5;    // (a0): a disc displaces the fluid of pi (R_r + this a0)^2 (README)
  double ring_offset = 0.0;        // (a): the outer ring at R_r = R + ring_offset (issue 12; paper: 0)
  // The law between disc members and wall particles (scene key `disc_wall`): the full eq. (6),
  // as the paper's disc-fluid pairs (the wall rows are frozen fluid), or its repulsive branch
  // only, the disc-disc law (no adhesion of non-cohesive proppant to the walls). README.
  enum class DiscWall { paper, repulsive };
  DiscWall disc_wall = DiscWall::paper;
  // The pair-force kernel (scene key `pair_kernel`, issue 14): `rows4`, the Verlet list's
  // rows four pairs per evaluation (particles/pair_forces.hpp), or `cluster`, 4 x 4 tiles of
  // particle clusters for every pair with a fluid end (particles/cluster_pairs.hpp): the
  // same law, another summation order. README "Pair kernels".
  enum class PairKernel { rows4, cluster };
  PairKernel pair_kernel = PairKernel::rows4;

  std::uint64_t seed = 1;
  int threads = 1;
};

// Quantities at the resolution N (eq. 8) and of the constructed system.
struct Derived : engine::ChannelScale {  // eq. (8): engine/channel_scale.hpp
  double initial_viscosity = 0;     // mu0 used for the initial profile
  double temperature = 0;           // T0 = (T/fa) f a
};

Derived derive(const Parameters& p);

// The built-in estimate of the pure-fluid viscosity at resolution N, in paper units
// (README: measured once at N = 1e4 with the default parameters, scaled by eq. 8):
// 0.34 sqrt(N0/N).
double estimated_viscosity(const Parameters& p);

}  // namespace suspension::pd
