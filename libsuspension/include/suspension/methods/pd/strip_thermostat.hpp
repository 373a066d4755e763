// Berendsen thermostat on a strip at the left boundary of the channel (§2.1 of the seed
// paper: "applied to a narrow fluid strip (of 5a width) near the left boundary"; the
// fluid heated by the shear flow is cooled after it crosses the periodic seam).
//
// It acts on the thermal part of the velocity only. The strip x in [0, w) is cut into
// square-ish bins across the channel (height ~ w); in each bin b the instantaneous mean
// velocity (ux_b, uy_b) of its fluid particles is the local flow, and only the deviation
// is scaled:
//   v <- u_b + lambda (v - u_b),   lambda = sqrt(1 + (dt/tau)(T0/T - 1))   (Berendsen 1984),
// with T the thermal kinetic energy per particle of the strip,
//   T = sum_b sum_{i in b} m |v_i - u_b|^2 / 2  /  (DOF/2),  DOF = sum_b 2 (n_b - 1),
// (two velocity components per particle, minus the two bin means removed: unbiased).
// Consequences: the momentum of every bin is unchanged to rounding (the thermostat never
// drags the mean flow), and in equilibrium T relaxes to T0 at the rate 1/tau (for
// T0/T - 1 small, dT/dt = (T0 - T)/tau).
// lambda is clamped to [0.8, 1.25] per step as a guard against a nearly empty strip.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/thermal_motion.hpp>

#include <vector>

namespace suspension::pd {

class StripThermostat {
 public:
  struct Params {
    double width = 1;        // w (length units), strip x in [0, w)
    double time_constant = 1;// tau (time units)
    double temperature = 1;  // T0: thermal kinetic energy per particle (energy units)
    double mass = 1;         // m of a fluid particle
    double length = 1;       // L (channel width, for the bins)
  };
  StripThermostat() = default;
  explicit StripThermostat(const Params& p);

  const Params& params() const { return p_; }
  int bins() const { return bins_; }
  // Restrict the search for strip particles to the fluid particles with wrapped x in
  // [-margin, w + margin) at positions x (the simulation calls it at every neighbour-list
  // rebuild with the build positions and margin = skin/2, the most a particle moves
  // before the next rebuild): the strip set is then found exactly without scanning all
  // particles every step. Invalidated by any reordering of the arrays (call it again).
  void select_candidates(const particles::ParticleArrays& particles, const std::vector<double>& x,
                         const particles::ChannelBox& box, double margin);
  // Apply one thermostat step of length dt to the fluid particles in the strip.
  // Returns the strip temperature before scaling (0 if the strip has < 2 particles per bin).
  double apply(particles::ParticleArrays& particles, const particles::ChannelBox& box, double dt);

  // apply() split for a parallel region whose per-particle loops cut the particles into
  // `chunks` (particles::chunk_range): prepare(chunks) outside the region; in it, chunk
  // c selects its candidates (select_candidates_team, at a list rebuild), sums its strip
  // particles per bin (partial_sums), and after a barrier every thread combines the
  // partial sums in chunk order (the same bits on every thread) and scales the strip
  // particles of its own chunks (scale). Between partial_sums and scale of one step and
  // the partial_sums of the next there must be a barrier. With chunks = 1 the result is
  // bit-identical to apply().
  void prepare(int chunks);
  void select_candidates_team(const particles::ParticleArrays& particles, const std::vector<double>& x,
                              const particles::ChannelBox& box, double margin, int c);
  void partial_sums(const particles::ParticleArrays& particles, const particles::ChannelBox& box, int c);
  void scale(particles::ParticleArrays& particles, double dt, int c);
  // Strip temperature without changing anything.
  double measure(const particles::ParticleArrays& particles, const particles::ChannelBox& box) const;
  double last_lambda() const { return lambda_; }
  double last_temperature() const { return temperature_; }

 private:
  Params p_;
  int bins_ = 1;
  double lambda_ = 1, temperature_ = 0;
  int chunks_ = 0;
  // Per chunk of particles: candidates (select_candidates*), (particle, bin) of the strip
  // particles and the bin sums of the last partial_sums, the combined sums (scratch).
  std::vector<std::vector<int>> candidates_, strip_;
  std::vector<std::vector<double>> partial_, combined_;
  bool selected_ = false;
};

// The measurement the thermostat uses (particles/thermal_motion.hpp), also as pd::.
using particles::thermal_temperature;

}  // namespace suspension::pd
