// The thermal motion of the fluid: the velocity minus the instantaneous flow of equal bins
// across the channel (§3's temperature T: thermal kinetic energy per fluid particle). The
// PD strip thermostat measures its strip with it, both methods the whole channel.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/particle_arrays.hpp>

#include <vector>

namespace suspension::particles {

// Per bin: n, sum vx, sum vy, sum |v|^2 of the fluid particles with wrapped x < x_width, in
// `bins` equal bins across y in [0, length]; `members` (optional) receives pairs (particle
// index, bin). `subset` (optional): the candidate particle indices, in increasing order
// (the sums are then accumulated in the same order as a full scan: the same bits).
void bin_sums(const ParticleArrays& particles, const ChannelBox& box, double x_width, int bins, double length,
              std::vector<double>& sums, std::vector<int>* members, const std::vector<int>* subset = nullptr);

// Thermal kinetic energy per particle from the bin sums (2(n_b - 1) degrees of freedom per bin).
double temperature_from_sums(const std::vector<double>& sums, int bins, double mass);

// Thermal kinetic energy per fluid particle of the fluid with wrapped x in [0, x_width),
// with the instantaneous flow of `bins` equal bins across y in [0, length] removed
// (unbiased: 2(n_b - 1) degrees of freedom per bin).
double thermal_temperature(const ParticleArrays& particles, const ChannelBox& box, double x_width, int bins,
                           double length, double mass);

}  // namespace suspension::particles
