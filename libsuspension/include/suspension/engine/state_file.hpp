// Checkpoints of the channel system, the same for PD and SPH (one layout, one reader):
// a group with the attributes method, step, particles, discs, threads and the datasets
// x, y, vx, vy, fx, fy, kind, body, tag (particles/checkpoint.hpp: every kind checked on
// reading), list_x, list_y (the positions of the last list build: the list, hence the
// summation order, is rebuilt from them, which makes a continuation bit-identical),
// rng_state, and with discs disc_x ... disc_torque (rigid/checkpoint.hpp). A method adds
// its own attributes and datasets to the same group (SPH: reference_density,
// equilibration). This is I/O: the physics headers do not include it.
#pragma once

#include <suspension/io/hdf5.hpp>
#include <suspension/engine/channel_system.hpp>
#include <suspension/engine/parameter_table.hpp>
#include <suspension/rigid/placement.hpp>

#include <cstdint>

#include <functional>
#include <string>
#include <vector>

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

// The attributes of the scene parameters of `table` (parameter_table.hpp) that have one:
// a number as `<attribute>` and `<attribute>_units`, an integer or flag as an integer, a
// choice as its name.
template <class P>
void write_parameter_attributes(const AttributeWriter& w, const std::vector<Parameter<P>>& table, const P& p) {
  for (const auto& e : table) {
    if (e.attribute.empty() || e.type == ParameterType::structured) continue;
    const std::string name(e.attribute);
    if (e.type == ParameterType::text) {
      w.file.set_attribute(w.object, name, e.get_text(p));
      continue;
    }
    const double v = e.get(p);
    switch (e.type) {
      case ParameterType::number: w.put(name, v, std::string(e.units)); break;
      case ParameterType::integer:
        if (e.written_as_number) {
          w.put(name, v, std::string(e.units));
        } else {
          w.put_int(name, e.get_integer ? e.get_integer(p) : static_cast<std::int64_t>(v));
          if (!e.units.empty()) w.file.set_attribute(w.object, name + "_units", std::string(e.units));
        }
        break;
      case ParameterType::flag:
      case ParameterType::named_flag: w.put_int(name, v != 0.0 ? 1 : 0); break;
      case ParameterType::choice:
        w.file.set_attribute(w.object, name, std::string(e.choices.at(static_cast<std::size_t>(v))));
        break;
      case ParameterType::text:
      case ParameterType::structured: break;  // above
    }
  }
}

// The parameters of the channel that PD and SPH write alike into /parameters/<method>:
// method, units, every scene parameter of the method's `table`, placement_used,
// wall_rows, seed, threads, eq. (8) at N (lattice_columns, distance, mass, force,
// lattice_spacing, length, sound_speed, time_unit, time_step), suspension_density,
// body_force_c0, radius, ring_radius, the particle counts and the disc shape. The method
// writes the rest (its derived quantities).
template <class P>
void write_channel_parameters(const AttributeWriter& w, const std::string& method,
                              const std::vector<Parameter<P>>& table, const P& p, const ChannelSystem& s) {
  const ChannelScale& d = s.scale;
  w.file.set_attribute(w.object, "method", method);
  w.file.set_attribute(w.object, "units",
                       "paper units of the seed paper (Kuzkin et al., section 3): m = 0.09, a = 0.3, f = 0.3 at N0");
  write_parameter_attributes(w, table, p);
  w.file.set_attribute(w.object, "placement_used",
                       rigid::placement_name(rigid::resolve_placement(p.placement, p.concentration)));
  w.put_int("wall_rows", p.wall_rows);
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
  w.put("suspension_density", s.suspension_density, "mass/length^2 (rho_s, eq. 5)");
  w.put("body_force_c0", d.reference_body_force, "length/time^2 (g at c = 0)");
  w.put("radius", d.radius, "length (R)");
  w.put("ring_radius", d.ring_radius, "length (R_r = R + ring_offset a, the outer ring)");
  write_count_parameters(w, s);
}

}  // namespace suspension::engine
