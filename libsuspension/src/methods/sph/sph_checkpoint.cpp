// Checkpoint and parameter attributes of the SPH channel simulation (sph_simulation.hpp).
// A checkpoint holds the complete state: positions, velocities, the forces of the last
// step (the first half kick and the velocity estimate of the next step use them), the
// positions of the last list build (the list, hence the summation order, is rebuilt
// from them), the disc bodies, the RNG, the EOS reference density and the equilibration
// report. Densities and pressures are recomputed from the positions on reading: the
// continuation is bit-identical to an uninterrupted run.
#include <suspension/core/error.hpp>
#include <suspension/engine/state_file.hpp>
#include <suspension/particles/checkpoint.hpp>
#include <suspension/methods/sph/parameter_table.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <iterator>
#include <string>
#include <vector>


namespace suspension::sph {

namespace {

// fixed_discs: true (fixed_discs.hpp): the held state, the open block and the series of block
// means, with units; the means over the second half of the blocks as attributes (a quick
// look: the drag analysis takes the steady window of the run, README "Fixed discs").
void write_fixed_discs(h5::File& file, const std::string& g, const FixedDiscRecord& r) {
  file.create_group(g);
  const std::size_t n = r.discs(), blocks = r.blocks();
  file.set_attribute(g, "discs", static_cast<std::int64_t>(n));
  file.set_attribute(g, "block_steps", FixedDiscRecord::block_steps);
  file.set_attribute(g, "recorded_steps", r.recorded_steps);
  file.set_attribute(g, "steps_in_open_block", r.in_block);
  file.write(g + "/held_x", r.x, "length (held centres)");
  file.write(g + "/held_y", r.y, "length");
  file.write(g + "/held_angle", r.angle, "rad");
  file.write(g + "/open_block_sums",
             [&] {
               std::vector<double> v(r.sum_fx);
               v.insert(v.end(), r.sum_fy.begin(), r.sum_fy.end());
               v.insert(v.end(), r.sum_torque.begin(), r.sum_torque.end());
               return v;
             }(),
             "F_x, F_y, torque summed over the steps of the open block (per disc, in that order)");
  file.write(g + "/time", r.time, "time (end of each block of block_steps steps)");
  const std::string force_units = "mass length/time^2 (force per unit length, 2D; block means, [block][disc])";
  file.write(g + "/force_x", r.fx, force_units);
  file.write(g + "/force_y", r.fy, force_units);
  file.write(g + "/torque", r.torque, "mass length^2/time^2 (about the disc centre; block means, [block][disc])");
  const std::size_t first = blocks / 2;
  for (std::size_t d = 0; d < n; ++d) {
    const std::string s = n > 1 ? "_" + std::to_string(d) : "";
    file.set_attribute(g, "second_half_mean_force_x" + s, r.mean(r.fx, d, first));
    file.set_attribute(g, "second_half_mean_force_y" + s, r.mean(r.fy, d, first));
    file.set_attribute(g, "second_half_mean_torque" + s, r.mean(r.torque, d, first));
  }
  file.set_attribute(g, "second_half_mean_units", "force: mass length/time^2; torque: mass length^2/time^2");
}

void read_fixed_discs(const h5::File& file, const std::string& g, FixedDiscRecord& r) {
  if (!file.exists(g)) {
    throw Error(file.path().string() + ": " + g + " is missing: the checkpoint was not written with fixed_discs: true");
  }
  const auto n = static_cast<std::size_t>(file.attribute_int(g, "discs"));
  if (n != r.discs()) {
    throw Error(file.path().string() + ": " + g + " holds " + std::to_string(n) + " discs, the scene builds " +
                std::to_string(r.discs()));
  }
  r.recorded_steps = file.attribute_int(g, "recorded_steps");
  r.in_block = file.attribute_int(g, "steps_in_open_block");
  r.x = particles::read_doubles_sized(file, g + "/held_x", n);
  r.y = particles::read_doubles_sized(file, g + "/held_y", n);
  r.angle = particles::read_doubles_sized(file, g + "/held_angle", n);
  const auto sums = particles::read_doubles_sized(file, g + "/open_block_sums", 3 * n);
  r.sum_fx.assign(sums.begin(), sums.begin() + static_cast<std::ptrdiff_t>(n));
  r.sum_fy.assign(sums.begin() + static_cast<std::ptrdiff_t>(n), sums.begin() + static_cast<std::ptrdiff_t>(2 * n));
  r.sum_torque.assign(sums.begin() + static_cast<std::ptrdiff_t>(2 * n), sums.end());
  r.time = file.read_doubles(g + "/time");
  r.fx = particles::read_doubles_sized(file, g + "/force_x", r.time.size() * n);
  r.fy = particles::read_doubles_sized(file, g + "/force_y", r.time.size() * n);
  r.torque = particles::read_doubles_sized(file, g + "/torque", r.time.size() * n);
}

// The equilibration report's numbers, described once: their order in the checkpoint's
// `equilibration` dataset, and the /parameters/sph attribute (prefix "equilibration_") with units.
struct ReportField {
  const char* name;
  double EquilibrationReport::*member;
  const char* units;
};
constexpr ReportField report_fields[] = {
    {"wall_seconds", &EquilibrationReport::wall_seconds, "s"},
    {"reference_density", &EquilibrationReport::reference_density, "rho0"},
    {"mean_pressure", &EquilibrationReport::mean_pressure, "K"},
    {"density_mean", &EquilibrationReport::density_mean, "rho0"},
    {"density_spread", &EquilibrationReport::density_spread, "1 (std of rho_i / mean)"},
    {"density_max_deviation", &EquilibrationReport::density_max_deviation, "1 (max |rho_i / mean - 1|)"},
    {"minimum_pair_distance", &EquilibrationReport::minimum_pair_distance, "a"},
};
constexpr std::size_t report_field_count = std::size(report_fields);

// An attribute of /parameters/sph derived from the parameters and the built system.
struct DerivedAttribute {
  const char* name;
  double value;
  const char* units;
};

}  // namespace

void SphSimulation::write_checkpoint(h5::File& file, const std::string& group) const {
  ensure_ready();
  engine::write_state(file, group, system_, "sph");
  file.set_attribute(group, "reference_density", eos_.reference_density());
  std::vector<double> report;
  for (const auto& f : report_fields) report.push_back(report_.*f.member);
  file.write(group + "/equilibration", report, "see write_parameters");
  file.set_attribute(group, "equilibration_steps", static_cast<std::int64_t>(report_.steps));
  if (fixed_) write_fixed_discs(file, group + "/fixed_discs", *fixed_);
}

void SphSimulation::read_checkpoint(const h5::File& file, const std::string& group) {
  // The list is rebuilt exactly as it was built, from the positions of its build (engine);
  // then the density and pressure fields of the current positions (the forces are the
  // stored ones).
  engine::read_state(file, group, system_, "sph", "an SPH", [&](bool sort) { rebuild_list(sort); });
  eos_.set_reference_density(file.attribute_double(group, "reference_density"));
  const auto e = particles::read_doubles_sized(file, group + "/equilibration", report_field_count);
  report_.done = true;
  report_.steps = file.attribute_int(group, "equilibration_steps");
  for (std::size_t k = 0; k < report_field_count; ++k) report_.*report_fields[k].member = e[k];
  if (fixed_) read_fixed_discs(file, group + "/fixed_discs", *fixed_);
  compute_fields();
}

void SphSimulation::write_parameters(h5::File& file, const std::string& object) const {
  ensure_ready();
  const auto& d = derived_;
  const engine::AttributeWriter w{file, object};
  engine::write_channel_parameters(w, "sph", parameter_table(), params_, system_);  // the scene keys and the shared rest
  // Derived at resolution N (eq. 8) and of the SPH model.
  const double poiseuille_mach =
      1.5 * d.reference_body_force * d.length * d.length / (12.0 * d.kinematic_viscosity) / d.sound_speed;
  const DerivedAttribute derived[] = {
      {"cutoff", d.cutoff, "length (a_cut, kernel support)"},
      {"fluid_density", d.fluid_density, "mass/length^2 (rho0 = m / a0^2)"},
      {"eos_coefficient", d.eos_coefficient, "mass/time^2 (B, 2D pressure)"},
      {"bulk_modulus", d.bulk_modulus, "mass/time^2 (K = gamma B = rho0 v_s^2)"},
      {"kinematic_viscosity", d.kinematic_viscosity, "length^2/time (nu = (alpha/8 + beta) a_cut v_s)"},
      {"model_viscosity", model_viscosity(), "mass/time (mu = nu rho0)"},
      {"body_force", system_.body_force, "length/time^2 (g(c) = g0 rho0 / rho_s)"},
      {"poiseuille_mach", poiseuille_mach, "1 (peak Poiseuille velocity of the pure fluid / v_s)"},
      {"core_force", d.core_force, "force (f_core)"},
      {"core_cutoff", d.core_cutoff, "length (a_core)"},
      {"reference_density", eos_.reference_density(), "mass/length^2 (rho_ref of the EOS after equilibration)"},
  };
  for (const auto& a : derived) w.put(a.name, a.value, a.units);
  w.put_int("equilibration_steps", report_.steps);
  for (const auto& f : report_fields) w.put(std::string("equilibration_") + f.name, report_.*f.member, f.units);
}

}  // namespace suspension::sph
