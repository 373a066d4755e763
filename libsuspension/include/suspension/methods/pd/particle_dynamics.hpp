// The PD channel simulation of the seed paper (§2.1): fluid particles interacting by the
// spline force (6), rigid proppant discs of ring particles (Fig. 1, eq. 7), walls of
// frozen fluid particles, body force g along x on every mobile particle, Berendsen strip
// thermostat, symplectic leap-frog with dt = 0.01 t*. Implements channel::Simulation,
// so the run driver (src/run) measures mu_s from v_av by eq. (5).
//
// One step (kick-drift-kick form of the leap-frog, see README):
//   v += (F/m + g) dt/2;  x += v dt         (fluid; discs: V, omega, centre, angle)
//   members placed rigidly; Verlet list rebuilt (with spatial sort) if a particle moved
//   more than skin/2; pair forces (6) and the disc-disc law; F, torque of the discs;
//   v += (F/m + g) dt/2;  thermostat on the strip.
// The pieces are separate classes (particles/, rigid/, pd/spline_pair, pd/strip_thermostat);
// this class only owns the state and the order of the phases.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/engine/channel_method.hpp>
#include <suspension/particles/cell_grid.hpp>
#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/cluster_pairs.hpp>
#include <suspension/particles/pair_forces.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/random.hpp>
#include <suspension/particles/team.hpp>
#include <suspension/particles/verlet_list.hpp>
#include <suspension/methods/pd/parameters.hpp>
#include <suspension/interactions/spline_pair.hpp>
#include <suspension/methods/pd/strip_thermostat.hpp>
#include <suspension/rigid/rigid_discs.hpp>

#include <functional>
#include <optional>

namespace suspension::pd {

// The relaxation of the initial fluid around the discs (ParticleDynamics::relax_fluid).
struct Relaxation {
  int iterations = 0;          // steepest-descent iterations used
  double initial_force = 0;    // largest force on a fluid particle before / after
  double final_force = 0;
  std::size_t removed = 0;     // sites still trapped closer than 0.75 a to a ring, removed
};

using ListStats = engine::ListStats;  // neighbour-list counters (diagnostics, benchmark)

class ParticleDynamics final : public engine::ChannelMethod {
 public:
  // Builds the initial state (lattice, discs, velocities) from the parameters.
  // Throws suspension::Error if the discs cannot be placed.
  explicit ParticleDynamics(const Parameters& params);

  // channel::Simulation
  std::string method() const override { return "pd"; }
  void advance(std::int64_t steps) override;
  channel::Sample sample() const override;
  void add_to_profile(channel::ProfileBins& bins) const override;
  channel::ChannelConstants constants() const override;
  channel::Snapshot snapshot() const override;
  void check_health() const override;
  void write_checkpoint(h5::File& file, const std::string& group) const override;
  void read_checkpoint(const h5::File& file, const std::string& group) override;
  void write_parameters(h5::File& file, const std::string& object) const override;

  // For tests and diagnostics (box, particles, discs, list_stats, body_force,
  // suspension_density: engine::ChannelMethod).
  const Parameters& params() const { return params_; }
  const Derived& derived() const { return derived_; }
  const StripThermostat* thermostat() const { return thermostat_ ? &*thermostat_ : nullptr; }
  const Relaxation& relaxation() const { return relaxation_; }
  double potential_energy() const;
  double kinetic_energy() const;
  // After editing positions/velocities by hand (tests): rebuild the list and forces.
  void refresh();
  // Remove the fluid particles for which keep(x, y) is false, then refresh() (tests:
  // e.g. a free droplet for angular-momentum conservation).
  void keep_fluid_if(const std::function<bool(double, double)>& keep);

 private:
  void build_initial_state();
  void relax_fluid();
  // The step and its parts run inside one parallel region per advance() (the *_team
  // methods are called by every thread of the team; see README "Performance").
  void ensure_buffers();
  void rebuild_list(bool sort);       // rebuild_team in its own region
  void rebuild_team(bool sort);
  void compute_forces();              // pair forces into particles.fx/fy, disc forces
  void pack_positions(std::size_t first, std::size_t last);  // xy_ (and the clusters' positions) from x, y
  void build_clusters();              // clusters_ from the positions (one thread)
  void step_team(bool with_energy);   // with_energy: the pair loop also sums U (step_energy_)
  // The PD force model inside engine::leapfrog_step_team (leapfrog.hpp: the Model contract).
  friend struct PdForceModel;

  Parameters params_;
  Derived derived_;
  std::optional<StripThermostat> thermostat_;
  interactions::SplinePair fluid_law_;
  interactions::RepulsivePair contact_law_;
  std::vector<double> xy_;             // positions interleaved for the pair loop (x0, y0, x1, ...)
  particles::PackedForces forces_;     // per-chunk interleaved force buffers
  std::optional<particles::TeamBarrier> barrier_;  // the barrier of advance()'s team
  // The potential energy summed by the last step of advance() (for sample()), valid while
  // system_.step == energy_step_; -1 after any change of the state outside advance().
  particles::PairEnergySums step_energy_;
  std::int64_t energy_step_ = -1;
  // pair_kernel: cluster (README "Pair kernels"): from the end of the construction on (the
  // initial state and its relaxation are rows4's, bit for bit), every pair with a fluid end
  // is a tile of clusters_; the Verlet list keeps the solid-solid pairs. clusters_ is
  // mutable: potential_energy() repacks its positions from the particles (the same values
  // the step packs), and cluster_scratch_ takes that pass's forces.
  bool cluster_mode_ = false;
  mutable particles::ClusterPairList clusters_;
  particles::ClusterForces cluster_forces_;
  mutable particles::ClusterForces cluster_scratch_;
  std::vector<double> cluster_energy_;  // per chunk: the last step's cluster pair energy (with step_energy_)
  double cluster_energy(const std::vector<double>& per_chunk) const;
  Relaxation relaxation_;
};

}  // namespace suspension::pd
