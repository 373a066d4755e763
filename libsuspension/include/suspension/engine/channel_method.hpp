// The common base of the channel methods (pd::ParticleDynamics, sph::SphSimulation): a
// channel::Simulation that owns the one ChannelSystem (channel_system.hpp) and answers
// what is the same for every method from it (step, time, and the accessors for tests
// and tools). A method adds its force model, its measurements' potential energy and its
// own parameters.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/engine/channel_system.hpp>

namespace suspension::engine {

class ChannelMethod : public channel::Simulation {
 public:
  // channel::Simulation
  std::int64_t step_count() const override { return system_.step; }
  double time() const override { return system_.time(); }
  double time_step() const override { return system_.scale.time_step; }

  // For tests, tools and diagnostics.
  const particles::ChannelBox& box() const { return system_.box; }
  const particles::ParticleArrays& particles() const { return system_.particles; }
  particles::ParticleArrays& mutable_particles() { return system_.particles; }
  const rigid::RigidDiscs* discs() const { return system_.discs ? &*system_.discs : nullptr; }
  rigid::RigidDiscs* mutable_discs() { return system_.discs ? &*system_.discs : nullptr; }
  const ListStats& list_stats() const { return system_.stats; }
  double body_force() const { return system_.body_force; }        // g(c) = g0 rho_f / rho_s
  double suspension_density() const { return system_.suspension_density; }   // rho_s, eq. (5)

 protected:
  explicit ChannelMethod(std::uint64_t seed) : system_(seed) {}

  ChannelSystem system_;  // box, particles, discs, RNG, list, sort, step, rho_s, g
};

}  // namespace suspension::engine
