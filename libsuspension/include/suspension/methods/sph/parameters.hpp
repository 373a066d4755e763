// Parameters of an SPH channel simulation (§2.2 and §3 of the seed paper) as a plain
// struct with the paper's values as defaults, and the quantities derived from them at the
// resolution N by the scaling relations (8). The physics never sees YAML: the scene is
// read into this struct by sph/scene.cpp (keys and units: src/methods/sph/README.md).
//
// Units: the paper's unit system, in which the reference system (N0 = 4e4 particles) has
// m = 0.09, a = 0.3, f = 0.3 (v_s = sqrt(6 f a / m) = 2.449, t* = 2 pi sqrt(m a / 6 f) =
// 0.7695, rho0 = m / a0^2 = 1). Ratios marked (a), (t*), (v_s), (K) are in those units of
// the simulated resolution N.
#pragma once

#include <suspension/engine/channel_scale.hpp>
#include <suspension/rigid/placement.hpp>

#include <cstdint>

namespace suspension::sph {

enum class WallVelocity {
  mirror,  // no-slip by the linear extrapolation of Morris et al. (1997) (default)
  rest     // wall particles at rest in the viscous term (the paper's literal walls)
};

// How the fluid meets the solids (walls and discs; README "Solid boundary: no-slip").
enum class SolidBoundary {
  paper,   // the paper's model: walls by extrapolated pressure and mirrored velocity, discs by eq. (6)
  no_slip  // walls and disc members as SPH boundary particles (Adami, Hu & Adams 2012): pressure
           // extrapolated from the fluid, velocity 2 v_w - v~_w in S_ij; no eq. (6) fluid-solid
};

// How the fluid particles start (README "Disordered start").
enum class FluidStart {
  lattice,  // the perfect square lattice of §2 (default)
  random    // the lattice melted by hard-disc Monte Carlo (fluid_filling.hpp melt_fluid); pure fluid only
};

struct Parameters {
  // Resolution and suspension (as PD).
  std::int64_t fluid_particles = 40000;  // N: fluid lattice n x n, n = round(sqrt(N))
  double concentration = 0.0;            // c = pi R^2 N_p / L^2, in [0, 0.7]
  double radius_over_length = 0.05;      // R / L (§3: 1/20)
  double density_ratio = 2.0;            // rho_p / rho_f (§3: 2)
  rigid::Placement placement = rigid::Placement::automatic;

  // Reference system of §3 at N0 (scaled to N by eq. 8).
  double reference_particles = 4e4;  // N0
  double mass = 0.09;                // m at N0
  double distance = 0.3;             // a at N0
  double force = 0.3;                // f at N0 (eq. 6 for the discs; the core potential)
  double body_force_ratio = 6e-5;    // m g / f at N0 and c = 0 (g scales as N0/N, eq. 8)
  bool body_force_on = true;

  // SPH parameters of §3.
  double stiffness = 1.0 / 7.0;   // B / (rho0 v_s^2)
  int gamma = 7;                  // Tait exponent
  double alpha = 0.5;             // viscosity (9): mu_i = (alpha / 8 + beta) a_cut v_s rho_i
  double beta = 0.23;             // beta / (a_cut v_s) of §3 (README: why it is added here; 0: literal (9))
  double epsilon = 0.001;         // regulariser eps of S_ij (times a^2)
  double cutoff_ratio = 2.5;      // a_cut / a: Lucy kernel support, and the cut-off of (6)
  // a_cut / a of (6) between ring particles and fluid/wall particles; 0 = cutoff_ratio (the
  // paper: "described by (6)"), 1 = only the repulsive branch (r < a; README "disc-fluid
  // coupling": the experiment that shows what the attraction of (6) does without thermal motion).
  double disc_fluid_cutoff = 0.0;
  double time_step_ratio = 0.02;  // dt / t*
  double lattice_ratio = 1.0;     // a0 / a
  double random_velocity = 0.01;  // v0 / v_s: random velocities at the start of the equilibration
  FluidStart fluid_start = FluidStart::lattice;  // scene key `fluid_start: lattice | random`

  // Core potential (README: the paper's a_core; our choice a_core = a, f_core = f).
  double core_force = 5.0;   // f_core / f (README: weaker cores let pairs merge next to discs)
  double core_cutoff = 1.0;  // a_core / a

  // Walls: two rows of fixed fluid particles (§2); their pressure is extrapolated from the
  // fluid (Adami et al. 2012), their velocity in S_ij mirrored (Morris et al. 1997).
  WallVelocity wall_velocity = WallVelocity::mirror;
  double mirror_limit = 2.0;  // cap of Morris' beta (README: 4 is unstable at c = 0.6)
  int wall_rows = 2;
  SolidBoundary solid_boundary = SolidBoundary::paper;  // scene key `solid_boundary: paper | no-slip`
  // Hold every disc at its placed centre and angle (velocity and spin zero) and record the
  // force and torque on it (fixed_discs.hpp; README "Fixed discs": the drag of a fixed disc).
  bool fixed_discs = false;

  // Equilibration of §2.2: rho_ref = compression rho0, held for `hold`, then raised at a
  // constant rate (reaching rho0 after `ramp`) until the mean pressure reaches
  // target_pressure K, then held for `settle`; times in acoustic crossing times L / v_s.
  bool equilibrate = true;
  double compression = 0.8;
  double target_pressure = 0.01;  // (K)
  double hold = 1.0, ramp = 4.0, settle = 1.0;  // (L / v_s)

  // Initial flow after the equilibration: the Poiseuille profile of the pure fluid,
  // u = g0 y (L - y) / (2 nu).
  bool initial_flow = true;

  // Velocity in S_ij at the force time t + dt: the half-step velocity v(t + dt/2) (default;
  // the explicit viscous term is then stable to lambda dt = 4) or its extrapolation
  // v(t + dt/2) + (F/m + g) dt/2 (second order, stable to lambda dt = 2; README "stability").
  bool extrapolate_velocity = false;

  // Construction details (as PD, see README).
  double skin = 0.3;             // (a): Verlet-list skin
  double disc_gap = 1.0;         // (a): minimum gap between disc surfaces at placement
  double wall_clearance = 1.0;   // (a): minimum gap between a disc surface and a wall
  bool fill_voids = true;        // fill the free space at rho0 (fluid_filling.hpp); false: plain removal
  double fluid_exclusion = 1.0;  // (a): plain removal only: sites within R_r + this of a disc centre go
  double ring_offset = 0.0;      // (a): the outer ring at R_r = R + ring_offset (issue 12; paper: 0)

  std::uint64_t seed = 1;
  int threads = 1;
};

// Quantities at the resolution N (eq. 8) and of the constructed system.
// The channel at N (eq. 8, engine/channel_scale.hpp) and the SPH quantities.
struct Derived : engine::ChannelScale {
  double eos_coefficient = 0;       // B
  double bulk_modulus = 0;          // K = gamma B = rho0 v_s^2
  double kinematic_viscosity = 0;   // nu = (alpha / 8 + beta) a_cut v_s (continuum limit, README)
  double core_force = 0, core_cutoff = 0;  // f_core, a_core
  double acoustic_time = 0;         // L / v_s
};

// Throws suspension::Error if N gives fewer than 3 columns.
Derived derive(const Parameters& p);

}  // namespace suspension::sph
