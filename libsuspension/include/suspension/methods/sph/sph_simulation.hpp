// The SPH channel simulation of the seed paper (§2.2): fluid particles with the Lucy
// kernel, the Tait equation of state and the Monaghan viscous term (9), the repulsive core
// potential, walls of two rows of fixed fluid particles, rigid proppant discs of ring
// particles (Fig. 1, eq. 7) coupled to the fluid and to each other by the pair force (6)
// (disc-disc truncated at r = a), body force g along x on every mobile particle, the
// equilibration procedure of §2.2, then the Poiseuille profile. Implements
// channel::Simulation, so the run driver (src/run) measures mu_s from v_av by eq. (5).
// An SPH scene builds no thermostat (the viscous heat has nowhere to go: the barotropic
// EOS has no energy equation); a pure-fluid scene builds no rigid bodies.
//
// One step (kick-drift-kick, as PD):
//   v += (F/m + g) dt/2;  x += v dt          (fluid; discs: V, omega, centre, angle)
//   members placed rigidly; Verlet list rebuilt (spatial sort) if a particle moved more
//   than skin/2; u = v (the half-step velocity, in S_ij; README "stability")
//   phases: density -> equation of state -> wall extrapolation -> forces (pair_loops.hpp,
//   eq. 6 via interactions::SplinePair / interactions::RepulsivePair); disc force and torque;
//   v += (F/m + g) dt/2.
// Pair classes of the Verlet list: 0 fluid-fluid (SPH + core), 1 fluid-wall (SPH + core,
// wall values extrapolated), 2 fluid-member and wall-member (eq. 6; members also add
// their mass to the fluid density sum, README), 3 member-member of different discs
// (eq. 6 truncated at r = a).
//
// The equilibration runs lazily, before the first step or measurement (not in the
// constructor), so that a resumed run, whose state comes from its checkpoint, does not
// repeat it.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/engine/channel_method.hpp>
#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/pair_forces.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/random.hpp>
#include <suspension/particles/verlet_list.hpp>
#include <suspension/interactions/spline_pair.hpp>
#include <suspension/rigid/rigid_discs.hpp>
#include <suspension/methods/sph/accumulator.hpp>
#include <suspension/methods/sph/fixed_discs.hpp>
#include <suspension/methods/sph/pair_loops.hpp>
#include <suspension/methods/sph/parameters.hpp>
#include <suspension/methods/sph/solid_boundary.hpp>
#include <suspension/methods/sph/tait_equation_of_state.hpp>

#include <array>
#include <functional>
#include <optional>

namespace suspension::sph {

// What the equilibration did and the state it left (README: "equilibration").
struct EquilibrationReport {
  bool done = false;
  std::int64_t steps = 0;          // steps of the procedure (not counted in step_count())
  double wall_seconds = 0;
  double reference_density = 0;    // rho_ref at the end / rho0
  double mean_pressure = 0;        // mean fluid pressure at the end / K
  double density_mean = 0;         // mean summation density of the fluid / rho0
  double density_spread = 0;       // standard deviation of rho_i / mean
  double density_max_deviation = 0;  // max |rho_i / mean - 1|
  double minimum_pair_distance = 0;  // smallest fluid-fluid distance / a
};

// The pair classes of the Verlet list (the class comment above).
enum PairClass : int { fluid_fluid = 0, fluid_wall = 1, with_member = 2, member_member = 3 };

using ListStats = engine::ListStats;  // neighbour-list counters (diagnostics, benchmark)

class SphSimulation final : public engine::ChannelMethod {
 public:
  // Builds the initial state (lattice, walls, discs); throws suspension::Error if the
  // discs cannot be placed.
  explicit SphSimulation(const Parameters& params);

  // channel::Simulation
  std::string method() const override { return "sph"; }
  void advance(std::int64_t steps) override;
  channel::Sample sample() const override;
  void add_to_profile(channel::ProfileBins& bins) const override;
  channel::ChannelConstants constants() const override;
  channel::Snapshot snapshot() const override;
  void check_health() const override;
  void write_checkpoint(h5::File& file, const std::string& group) const override;
  void read_checkpoint(const h5::File& file, const std::string& group) override;
  void write_parameters(h5::File& file, const std::string& object) const override;

  // Run the equilibration now if it has not run (a no-op after read_checkpoint).
  void prepare();

  // For tests, tools and diagnostics (box, particles, discs, list_stats, body_force,
  // suspension_density: engine::ChannelMethod).
  const Parameters& params() const { return params_; }
  const Derived& derived() const { return derived_; }
  const std::vector<double>& density() const { return density_; }     // per particle (fluid, wall)
  const std::vector<double>& pressure() const { return pressure_; }
  const TaitEquationOfState& equation_of_state() const { return eos_; }
  const SphPairLaw& law() const { return law_; }
  const EquilibrationReport& equilibration() const { return report_; }
  // The dynamic viscosity of the model fluid, nu rho0 (the "known SPH viscosity").
  double model_viscosity() const { return derived_.kinematic_viscosity * derived_.fluid_density; }
  double kinetic_energy() const;
  double potential_energy() const;  // EOS internal energy + core + eq. (6) energies
  double mean_fluid_pressure() const;
  double minimum_fluid_distance() const;  // smallest fluid-fluid (and fluid-wall) distance
  // After editing positions/velocities by hand (tests): rebuild the list and the forces.
  void refresh();
  // Set the fluid and disc velocities to the Poiseuille profile of the pure fluid.
  void set_poiseuille_velocities();
  // Move the reference density of the EOS (tests; the equilibration does it itself).
  void set_reference_density(double rho_ref) { eos_.set_reference_density(rho_ref); }
  // solid_boundary: no-slip (solid_boundary.hpp): the ghost velocities u^_b of the boundary
  // particles used in the last force evaluation (fluid particles: their own velocity of S_ij),
  // and the velocities of S_ij themselves.
  const std::vector<double>& ghost_vx() const { return gvx_; }
  const std::vector<double>& ghost_vy() const { return gvy_; }
  const std::vector<double>& viscous_vx() const { return ux_; }
  const std::vector<double>& viscous_vy() const { return uy_; }
  // The total pair force of the last force evaluation on the frozen wall particles (which
  // the step drops): with it the momentum of the mobile particles is accounted for (tests).
  std::array<double, 2> wall_reaction() const;
  // fixed_discs: true (fixed_discs.hpp): the held state and the record of force and torque;
  // nullptr without it (or without discs).
  const FixedDiscRecord* fixed_discs() const { return fixed_ ? &*fixed_ : nullptr; }

 private:
  void build_initial_state();
  void equilibrate();
  // The *_team functions are called by every thread of one parallel region (a step, or a
  // whole advance(), runs in one region: src/methods/sph/README.md "Speed"); the others open one.
  void ensure_buffers();                    // size the per-particle and per-chunk buffers
  void rebuild_list(bool sort);
  void rebuild_team(bool sort);             // (sort: wrap, re-sort by cell), list; ends with a barrier
  void compute_fields();                    // phases 1-3: density, EOS, wall extrapolation
  void fields_team(double g);               // the same (g: the body force, for no-slip); ends with a barrier
  void boundary_fields_team(double g);      // phase 3 of solid_boundary: no-slip
  void compute_forces();                    // phases 1-4, with velocities ux_, uy_
  void pair_forces_team();                  // phase 4 into the per-chunk buffers (no barrier)
  void step_team(double g);                 // one kick-drift-kick step
  void step(double g);
  // The SPH force model inside engine::leapfrog_step_team (leapfrog.hpp: the Model contract).
  friend struct SphForceModel;
  void in_team(const std::function<void()>& f);  // f() on every thread of one region (TeamBarrier)
  void ensure_ready() const;  // lazily equilibrate (see the class comment)
  std::string step_text() const;

  Parameters params_;
  Derived derived_;
  SphPairLaw law_;
  TaitEquationOfState eos_;
  WallPlanes walls_;
  interactions::SplinePair disc_law_;        // eq. (6), fluid/wall - member
  bool disc_law_repulsive_ = false;  // disc_fluid_cutoff = 1: contact_law_ for fluid/wall - member too
  interactions::RepulsivePair contact_law_;  // eq. (6) truncated at r = a, member - member
  particles::ForceAccumulator forces_;
  ScalarAccumulator density_acc_, wall_acc_;
  std::vector<double> density_, pressure_, pressure_term_, ux_, uy_;
  bool no_slip_ = false;           // solid_boundary: no-slip
  BoundarySums boundary_acc_;      // its boundary sums (solid_boundary.hpp)
  std::vector<double> gvx_, gvy_;  // its ghost velocities (fluid: ux_, uy_)
  std::optional<FixedDiscRecord> fixed_;  // fixed_discs: true (with discs only)
  std::optional<particles::TeamBarrier> barrier_;  // the barriers of every region (in_team)
  int barrier_size_ = 0;
  int fluid_columns_ = 0;  // columns of the fluid lattice laid (n, or up to 10% more)
  EquilibrationReport report_;
};

}  // namespace suspension::sph
