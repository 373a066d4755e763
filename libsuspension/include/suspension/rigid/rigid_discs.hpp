// Rigid proppant discs, eq. (7) of the seed paper: each disc has two translational and
// one rotational degree of freedom,
//   m_p dv/dt = sum_{k in disc, j not in disc} F_kj + m_p g,
//   Theta_p d^2 phi/dt^2 = sum (r_k - r_c) x F_kj,
// where the forces on its member particles (Fig. 1) come from the pair loop. The members
// are ordinary entries of ParticleArrays (kind member, body = disc index, tag = member
// slot = disc * members + k); this class moves them rigidly with the body and reduces
// their forces to a force and a torque.
//
// Integration (kick / drift of the leap-frog, see methods/pd/README.md): in 2D a rotation is one
// angle, so the drift phi += omega dt is exact and the members keep their shape to
// rounding for ever (no re-orthogonalisation needed).
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/rigid/disc_shape.hpp>

#include <cstdint>
#include <vector>

namespace suspension::rigid {

class RigidDiscs {
 public:
  RigidDiscs() = default;
  explicit RigidDiscs(DiscShape shape) : shape_(std::move(shape)) {}

  const DiscShape& shape() const { return shape_; }
  std::size_t count() const { return x.size(); }
  std::size_t member_count() const { return count() * static_cast<std::size_t>(shape_.members()); }

  // Add a disc (centre, angle, velocity, angular velocity).
  void add(double cx, double cy, double phi, double ux, double uy, double w);
  // Append the members of all discs to `particles` (positions and velocities from the
  // body state) and index them.
  void add_members(particles::ParticleArrays& particles);
  // Re-index after the particle arrays were permuted (uses the member tags).
  void index_members(const particles::ParticleArrays& particles);
  // Member positions and velocities from the body state.
  void place_members(particles::ParticleArrays& particles) const;
  // Force and torque on every disc from its members' forces (fixed summation order).
  void gather_forces(const particles::ParticleArrays& particles);
  // v += (F / m_p + g) dt, omega += (torque / Theta_p) dt.
  void kick(double dt, double gx, double gy);
  // centre += v dt, angle += omega dt.
  void drift(double dt);
  // Centres into [0, L) along x (called at a neighbour-list rebuild).
  void wrap(const particles::ChannelBox& box);

  double kinetic_energy() const;   // translational + rotational
  double momentum_x() const;
  double momentum_y() const;
  // Angular momentum about the origin (no periodic wrap: use for a system without
  // crossing of the seam, e.g. in tests) plus spin.
  double angular_momentum() const;
  // Index of a member particle of disc d, member k.
  std::int32_t member_particle(std::size_t d, int k) const {
    return member_particle_[d * static_cast<std::size_t>(shape_.members()) + static_cast<std::size_t>(k)];
  }

  // Body state (public: the simulation writes and reads it in checkpoints).
  std::vector<double> x, y, angle, vx, vy, omega;  // centre, orientation, velocities
  std::vector<double> fx, fy, torque;              // from gather_forces()

 private:
  DiscShape shape_;
  std::vector<std::int32_t> member_particle_;  // slot -> particle index
};

}  // namespace suspension::rigid
