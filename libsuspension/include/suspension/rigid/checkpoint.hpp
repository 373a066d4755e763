// Checkpoint I/O of the rigid discs' body state (PD and SPH write the same datasets):
//   <group>/disc_x, disc_y (length), disc_angle (rad), disc_vx, disc_vy (length/time),
//   disc_omega (rad/time), disc_fx, disc_fy (force), disc_torque (force*length).
// Reading requires the same disc count and re-indexes the members of `particles`.
#pragma once

#include <suspension/io/hdf5.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/rigid/rigid_discs.hpp>

#include <string>

namespace suspension::rigid {

void write_discs(h5::File& file, const std::string& group, const RigidDiscs& discs);
void read_discs(const h5::File& file, const std::string& group, RigidDiscs& discs,
                const particles::ParticleArrays& particles);

}  // namespace suspension::rigid
