// Checkpoint I/O of the shared particle state (PD and SPH write the same datasets):
// every per-particle array of ParticleArrays in its current order, and the state of the
// random generator. Reading checks that the sizes match the state being restored and
// throws suspension::Error naming the file, group and dataset otherwise.
//   <group>/x, y (length), vx, vy (length/time), fx, fy (force), kind, body, tag
//   <dataset> for the generator: its 4 state words (as int64 bit patterns)
#pragma once

#include <suspension/io/hdf5.hpp>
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

// One per-element array of a state object, its dataset name and units: a class's table of
// columns gives both its writer and its reader (each name and unit written once).
template <class T>
struct Column {
  const char* name;
  std::vector<double> T::*member;
  const char* units;
};
template <class T, std::size_t N>
void write_columns(h5::File& file, const std::string& group, const Column<T> (&columns)[N], const T& object) {
  for (const auto& c : columns) file.write(group + "/" + c.name, object.*c.member, c.units);
}
// Every column must have `size` elements.
template <class T, std::size_t N>
void read_columns(const h5::File& file, const std::string& group, const Column<T> (&columns)[N], T& object,
                  std::size_t size) {
  for (const auto& c : columns) object.*c.member = read_doubles_sized(file, group + "/" + c.name, size);
}

}  // namespace suspension::particles
