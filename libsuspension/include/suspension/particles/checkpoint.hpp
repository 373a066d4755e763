// Checkpoint I/O of the shared particle state (PD and SPH write the same datasets):
// every per-particle array of ParticleArrays in its current order, and the state of the
// random generator. Reading checks that the sizes match the state being restored and
// throws suspension::Error naming the file, group and dataset otherwise.
//   <group>/x, y (length), vx, vy (length/time), fx, fy (force), kind, body, tag
//   <dataset> for the generator: its 4 state words (as int64 bit patterns)
#pragma once

#include <suspension/common/hdf5.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/random.hpp>

#include <string>
#include <vector>

namespace suspension::particles {

void write_particles(h5::File& file, const std::string& group, const ParticleArrays& particles);
// `particles` must already have the checkpoint's size (the scene built the same system).
void read_particles(const h5::File& file, const std::string& group, ParticleArrays& particles);

void write_random(h5::File& file, const std::string& dataset, const Random& random);
void read_random(const h5::File& file, const std::string& dataset, Random& random);

// A dataset of doubles that must have `size` elements.
std::vector<double> read_doubles_sized(const h5::File& file, const std::string& dataset, std::size_t size);

}  // namespace suspension::particles
