// Measurements and snapshots of the channel system, the same for PD and SPH: what the run
// driver (src/run) takes every sample_interval steps (channel::Sample: v_av of eq. 5,
// energies, T, momentum), the profile contribution, the constants of eq. (5), the frames
// of pictures and H5MD files. A method adds only its potential energy and its choice of
// the temperature bins (below).
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/engine/channel_system.hpp>

namespace suspension::engine {

// Kinetic energy of the mobile particles: fluid 1/2 m |v|^2, discs with their rotation.
double kinetic_energy(const ChannelSystem& system);

// The temperature T of §3 over the whole channel: the thermal kinetic energy per fluid
// particle, the flow of bins of width `bin_width` across y removed (their number is
// round(L / bin_width), at least 1). PD uses the thermostat's strip width (5 a by
// default), SPH a fixed 5 a: the two methods' numbers as they were before the engine
// was shared (README, "Temperature bins").
double channel_temperature(const ChannelSystem& system, double bin_width);

// One sample: time, v_av (centre-of-mass x-velocity of fluid and discs, eq. 5), momentum,
// kinetic energy, the given potential energy, T with bins of `bin_width`.
channel::Sample measure_sample(const ChannelSystem& system, double potential_energy, double bin_width);

// Each mobile fluid particle's (y, vx, unbiased thermal kinetic energy about its bin's
// mean velocity) into the driver's bins.
void add_to_profile(const ChannelSystem& system, channel::ProfileBins& bins);

// The constants of eq. (5) and the disc geometry; `reference_viscosity`: the method's
// input viscosity (SPH) or 0 (PD: unknown a priori).
channel::ChannelConstants channel_constants(const ChannelSystem& system, double reference_viscosity);

// Positions of all particles (x wrapped), their kinds and permanent ids, and the discs.
channel::Snapshot snapshot(const ChannelSystem& system);

}  // namespace suspension::engine
