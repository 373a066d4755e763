// Checkpoints of the channel system, the same for PD and SPH (one layout, one reader):
// a group with the attributes method, step, particles, discs, threads and the datasets
// x, y, vx, vy, fx, fy, kind, body, tag (particles/checkpoint.hpp: every kind checked on
// reading), list_x, list_y (the positions of the last list build: the list, hence the
// summation order, is rebuilt from them, which makes a continuation bit-identical),
// rng_state, and with discs disc_x ... disc_torque (rigid/checkpoint.hpp). A method adds
// its own attributes and datasets to the same group (SPH: reference_density,
// equilibration). This is I/O: the physics headers do not include it.
#pragma once

#include <suspension/common/hdf5.hpp>
#include <suspension/engine/channel_system.hpp>
#include <suspension/rigid/placement.hpp>

#include <cstdint>

#include <functional>
#include <string>

namespace suspension::engine {

// Writes the state of `system` into `group` (created), with method = `method`.
void write_state(h5::File& file, const std::string& group, const ChannelSystem& system, const std::string& method);

// Reads a state written by write_state into a system built from the same scene; throws
// suspension::Error naming file and group if the group is not a `method` checkpoint
// ("<file>:<group>: not <label> checkpoint", label e.g. "a PD") or holds another number of
// particles or discs. Then rebuilds the list exactly as it was built: `rebuild(false)` is
// called with the particles at the positions of the last build, then the current
// positions are put back.
void read_state(const h5::File& file, const std::string& group, ChannelSystem& system, const std::string& method,
                const std::string& label, const std::function<void(bool)>& rebuild);

// Parameter attributes of a group (`object`): a value and its units as `<name>` and
// `<name>_units`, or an integer.
struct AttributeWriter {
  h5::File& file;
  std::string object;
  void put(const std::string& name, double value, const std::string& units) const;
  void put_int(const std::string& name, std::int64_t value) const;
};

// discs, fluid_particles_used, wall_particles and the disc shape (mass, inertia, rings).
void write_count_parameters(const AttributeWriter& w, const ChannelSystem& s);

// The parameters of the channel that PD and SPH write alike into /parameters/<method>:
// method, units, the shared scene parameters (fluid_particles, concentration, R/L,
// density_ratio, placement, reference system, body_force_ratio, lattice_ratio,
// cutoff_ratio, time_step_ratio, random_velocity_ratio, initial_flow, wall_rows, skin,
// disc_gap, wall_clearance, ring_offset, seed, threads), eq. (8) at N (lattice_columns,
// distance, mass, force, lattice_spacing, length, sound_speed, time_unit, time_step),
// suspension_density, body_force_c0, radius, ring_radius, the particle counts and the disc
// shape. The method writes the rest (its own keys, and those whose units text differs).
template <class P>
void write_channel_parameters(const AttributeWriter& w, const std::string& method, const P& p,
                              const ChannelSystem& s) {
  const ChannelScale& d = s.scale;
  w.file.set_attribute(w.object, "method", method);
  w.file.set_attribute(w.object, "units",
                       "paper units of the seed paper (Kuzkin et al., section 3): m = 0.09, a = 0.3, f = 0.3 at N0");
  w.put_int("fluid_particles", p.fluid_particles);
  w.put("concentration", p.concentration, "1 (area fraction)");
  w.put("radius_over_length", p.radius_over_length, "1");
  w.put("density_ratio", p.density_ratio, "1");
  w.file.set_attribute(w.object, "placement", rigid::placement_name(p.placement));
  w.file.set_attribute(w.object, "placement_used",
                       rigid::placement_name(rigid::resolve_placement(p.placement, p.concentration)));
  w.put("reference_particles", p.reference_particles, "1");
  w.put("reference_mass", p.mass, "mass");
  w.put("reference_distance", p.distance, "length");
  w.put("reference_force", p.force, "force");
  w.put("body_force_ratio", p.body_force, "1 (m g / f at N0, c = 0)");
  w.put("lattice_ratio", p.lattice_ratio, "1 (a0 / a)");
  w.put("cutoff_ratio", p.cutoff_ratio, "1 (a_cut / a)");
  w.put("time_step_ratio", p.time_step, "t*");
  w.put("random_velocity_ratio", p.random_velocity, "v_s");
  w.put_int("initial_flow", p.initial_flow ? 1 : 0);
  w.put_int("wall_rows", p.wall_rows);
  w.put("skin", p.skin, "a");
  w.put("disc_gap", p.disc_gap, "a");
  w.put("wall_clearance", p.wall_clearance, "a");
  w.put("ring_offset", p.ring_offset, "a (outer ring at R_r = R + ring_offset)");
  w.put_int("seed", static_cast<std::int64_t>(p.seed));
  w.put_int("threads", s.threads);
  // Derived at resolution N (eq. 8).
  w.put_int("lattice_columns", d.columns);
  w.put("distance", d.distance, "length (a)");
  w.put("mass", d.mass, "mass (m)");
  w.put("force", d.force, "force (f)");
  w.put("lattice_spacing", d.spacing, "length (a0)");
  w.put("length", d.length, "length (L)");
  w.put("sound_speed", d.sound_speed, "length/time (v_s)");
  w.put("time_unit", d.time_unit, "time (t*)");
  w.put("time_step", d.time_step, "time (dt)");
  w.put("suspension_density", s.density, "mass/length^2 (rho_s, eq. 5)");
  w.put("body_force_c0", d.reference_body_force, "length/time^2 (g at c = 0)");
  w.put("radius", d.radius, "length (R)");
  w.put("ring_radius", d.ring_radius, "length (R_r = R + ring_offset a, the outer ring)");
  write_count_parameters(w, s);
}

}  // namespace suspension::engine
