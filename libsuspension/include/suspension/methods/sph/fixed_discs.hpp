// `fixed_discs: true` (README "Fixed discs"): every disc is held at the centre and angle it
// was placed at, with velocity and spin zero, and the force and torque exerted on it are
// recorded: the drag of a disc held in the channel's Poiseuille flow (issue 16: "a disc
// fixed at the channel centre gives a drag that converges with resolution").
//
// How the hold works inside the engine's leap-frog step (engine/leapfrog.hpp, unchanged):
// the step kicks and drifts the discs as usual; the SPH force model puts them back
// (`restore`: held centre and angle, V = omega = 0, members placed) before the force
// evaluation, and again after the second kick. So every force is evaluated with the disc
// exactly at its held place and at rest, and the state between steps (samples, snapshots,
// checkpoints) is the held one. The boundary particles of a held disc get the acceleration
// a_b = 0 in the pressure extrapolation (solid_boundary: no-slip).
//
// What is recorded, per disc, after every step: the force (F_x, F_y) and the torque about
// the centre gathered from its members (rigid::RigidDiscs::gather_forces: every pair term on
// a member; for a disc away from walls and other discs, the hydrodynamic force and torque).
// Units: the paper's (2D: force per unit length in mass length / time^2, torque in
// mass length^2 / time^2). They are kept as means over blocks of `block_steps` steps.
#pragma once

#include <suspension/particles/particle_arrays.hpp>
#include <suspension/rigid/rigid_discs.hpp>

#include <cstdint>
#include <vector>

namespace suspension::sph {

struct FixedDiscRecord {
  static constexpr std::int64_t block_steps = 100;

  // The held body state (set when the discs are placed, and from a checkpoint).
  std::vector<double> x, y, angle;
  // The block being summed: per disc, and how many steps it holds.
  std::vector<double> sum_fx, sum_fy, sum_torque;
  std::int64_t in_block = 0;
  std::int64_t recorded_steps = 0;  // steps recorded (= the step count: recording starts at step 0)
  // The series: block end times (steps * dt) and block means, row-major [block][disc].
  std::vector<double> time, fx, fy, torque;

  std::size_t discs() const { return x.size(); }
  std::size_t blocks() const { return time.size(); }
  // Remember the discs' current centres and angles as the held state; an empty record.
  void hold(const rigid::RigidDiscs& discs);
  // The discs back to the held state: centre and angle, V = omega = 0, members placed.
  void restore(rigid::RigidDiscs& discs, particles::ParticleArrays& particles) const;
  // Add the force and torque of the last gather_forces(); close a block every block_steps.
  void record(const rigid::RigidDiscs& discs, double time_step);
  // Mean of a series (fx, fy or torque) of disc d over blocks [first, blocks()).
  double mean(const std::vector<double>& series, std::size_t d, std::size_t first) const;
};

}  // namespace suspension::sph
