// Checkpoint and parameter attributes of the SPH channel simulation (sph_simulation.hpp).
// A checkpoint holds the complete state: positions, velocities, the forces of the last
// step (the first half kick and the velocity estimate of the next step use them), the
// positions of the last list build (the list, hence the summation order, is rebuilt
// from them), the disc bodies, the RNG, the EOS reference density and the equilibration
// report. Densities and pressures are recomputed from the positions on reading: the
// continuation is bit-identical to an uninterrupted run.
#include <suspension/common/error.hpp>
#include <suspension/sph/sph_simulation.hpp>

#include <array>
#include <bit>

namespace suspension::sph {

using particles::Kind;

namespace {
int thread_count(const Parameters& p) { return p.threads < 1 ? 1 : p.threads; }
std::vector<std::int64_t> to_int64(const std::vector<std::int32_t>& v) { return {v.begin(), v.end()}; }
std::vector<std::int64_t> kinds_to_int64(const std::vector<Kind>& v) {
  std::vector<std::int64_t> out;
  out.reserve(v.size());
  for (Kind k : v) out.push_back(static_cast<std::int64_t>(k));
  return out;
}
}  // namespace

void SphSimulation::write_checkpoint(h5::File& file, const std::string& group) const {
  ensure_ready();
  const auto& p = particles_;
  const std::string g = group + "/";
  file.create_group(group);
  file.set_attribute(group, "method", "sph");
  file.set_attribute(group, "step", static_cast<std::int64_t>(step_));
  file.set_attribute(group, "particles", static_cast<std::int64_t>(p.size()));
  file.set_attribute(group, "discs", static_cast<std::int64_t>(discs_ ? discs_->count() : 0));
  file.set_attribute(group, "threads", static_cast<std::int64_t>(thread_count(params_)));
  file.set_attribute(group, "reference_density", eos_.reference_density());
  file.write(g + "x", p.x, "length");
  file.write(g + "y", p.y, "length");
  file.write(g + "vx", p.vx, "length/time");
  file.write(g + "vy", p.vy, "length/time");
  file.write(g + "fx", p.fx, "force");
  file.write(g + "fy", p.fy, "force");
  file.write(g + "kind", kinds_to_int64(p.kind));
  file.write(g + "body", to_int64(p.body));
  file.write(g + "tag", to_int64(p.tag));
  file.write(g + "list_x", list_.build_x(), "length");
  file.write(g + "list_y", list_.build_y(), "length");
  std::vector<std::int64_t> rng;
  for (std::uint64_t w : random_.state()) rng.push_back(std::bit_cast<std::int64_t>(w));
  file.write(g + "rng_state", rng);
  const auto& r = report_;
  file.write(g + "equilibration",
             std::vector<double>{r.wall_seconds, r.reference_density, r.mean_pressure, r.density_mean,
                                 r.density_spread, r.density_max_deviation, r.minimum_pair_distance},
             "see write_parameters");
  file.set_attribute(group, "equilibration_steps", static_cast<std::int64_t>(r.steps));
  if (discs_) {
    const auto& d = *discs_;
    file.write(g + "disc_x", d.x, "length");
    file.write(g + "disc_y", d.y, "length");
    file.write(g + "disc_angle", d.angle, "rad");
    file.write(g + "disc_vx", d.vx, "length/time");
    file.write(g + "disc_vy", d.vy, "length/time");
    file.write(g + "disc_omega", d.omega, "rad/time");
    file.write(g + "disc_fx", d.fx, "force");
    file.write(g + "disc_fy", d.fy, "force");
    file.write(g + "disc_torque", d.torque, "force*length");
  }
}

void SphSimulation::read_checkpoint(const h5::File& file, const std::string& group) {
  const std::string g = group + "/";
  const std::string where = file.path().string() + ":" + group;
  if (!file.exists(group) || file.attribute_string(group, "method") != "sph") {
    throw Error(where + ": not an SPH checkpoint");
  }
  const auto n = static_cast<std::size_t>(file.attribute_int(group, "particles"));
  const auto nd = static_cast<std::size_t>(file.attribute_int(group, "discs"));
  if (n != particles_.size() || nd != (discs_ ? discs_->count() : 0)) {
    throw Error(where + ": checkpoint has " + std::to_string(n) + " particles and " + std::to_string(nd) +
                " discs, the scene builds " + std::to_string(particles_.size()) + " and " +
                std::to_string(discs_ ? discs_->count() : 0) + " (different scene?)");
  }
  auto doubles = [&](const std::string& name, std::size_t size) {
    auto v = file.read_doubles(g + name);
    if (v.size() != size) throw Error(where + "/" + name + ": wrong size");
    return v;
  };
  auto ints = [&](const std::string& name, std::size_t size) {
    auto v = file.read_ints(g + name);
    if (v.size() != size) throw Error(where + "/" + name + ": wrong size");
    return v;
  };
  auto& p = particles_;
  p.x = doubles("x", n);
  p.y = doubles("y", n);
  p.vx = doubles("vx", n);
  p.vy = doubles("vy", n);
  p.fx = doubles("fx", n);
  p.fy = doubles("fy", n);
  const auto kind = ints("kind", n), body = ints("body", n), tag = ints("tag", n);
  for (std::size_t i = 0; i < n; ++i) {
    p.kind[i] = static_cast<Kind>(kind[i]);
    p.body[i] = static_cast<std::int32_t>(body[i]);
    p.tag[i] = static_cast<std::int32_t>(tag[i]);
  }
  const auto rng = ints("rng_state", 4);
  std::array<std::uint64_t, 4> state{};
  for (std::size_t w = 0; w < 4; ++w) state[w] = std::bit_cast<std::uint64_t>(rng[w]);
  random_.set_state(state);
  eos_.set_reference_density(file.attribute_double(group, "reference_density"));
  const auto e = doubles("equilibration", 7);
  report_.done = true;
  report_.steps = file.attribute_int(group, "equilibration_steps");
  report_.wall_seconds = e[0];
  report_.reference_density = e[1];
  report_.mean_pressure = e[2];
  report_.density_mean = e[3];
  report_.density_spread = e[4];
  report_.density_max_deviation = e[5];
  report_.minimum_pair_distance = e[6];
  if (discs_) {
    auto& d = *discs_;
    d.x = doubles("disc_x", nd);
    d.y = doubles("disc_y", nd);
    d.angle = doubles("disc_angle", nd);
    d.vx = doubles("disc_vx", nd);
    d.vy = doubles("disc_vy", nd);
    d.omega = doubles("disc_omega", nd);
    d.fx = doubles("disc_fx", nd);
    d.fy = doubles("disc_fy", nd);
    d.torque = doubles("disc_torque", nd);
    d.index_members(p);
  }
  step_ = file.attribute_int(group, "step");
  // Rebuild the list exactly as it was built, from the positions of its build, then the
  // density and pressure fields of the current positions (the forces are the stored ones).
  const auto lx = doubles("list_x", n), ly = doubles("list_y", n);
  std::vector<double> keep_x = p.x, keep_y = p.y;
  p.x = lx;
  p.y = ly;
  rebuild_list(false);
  p.x = std::move(keep_x);
  p.y = std::move(keep_y);
  compute_fields();
}

void SphSimulation::write_parameters(h5::File& file, const std::string& object) const {
  ensure_ready();
  const auto& p = params_;
  const auto& d = derived_;
  auto put = [&](const std::string& name, double value, const std::string& units) {
    file.set_attribute(object, name, value);
    file.set_attribute(object, name + "_units", units);
  };
  auto put_int = [&](const std::string& name, std::int64_t value) { file.set_attribute(object, name, value); };
  file.set_attribute(object, "method", "sph");
  file.set_attribute(object, "units",
                     "paper units of the seed paper (Kuzkin et al., section 3): m = 0.09, a = 0.3, f = 0.3 at N0");
  // Scene parameters (as given).
  put_int("fluid_particles", p.fluid_particles);
  put("concentration", p.concentration, "1 (area fraction)");
  put("radius_over_length", p.radius_over_length, "1");
  put("density_ratio", p.density_ratio, "1");
  file.set_attribute(object, "placement", rigid::placement_name(p.placement));
  file.set_attribute(object, "placement_used",
                     rigid::placement_name(rigid::resolve_placement(p.placement, p.concentration)));
  put("reference_particles", p.reference_particles, "1");
  put("reference_mass", p.mass, "mass");
  put("reference_distance", p.distance, "length");
  put("reference_force", p.force, "force");
  put("body_force_ratio", p.body_force, "1 (m g / f at N0, c = 0)");
  put("eos_stiffness", p.stiffness, "1 (B / (rho0 v_s^2))");
  put_int("eos_gamma", p.gamma);
  put("viscosity_alpha", p.alpha, "1");
  put("viscosity_beta", p.beta, "a_cut v_s (added kinematic viscosity; 0 = literal eq. 9)");
  put("viscosity_epsilon", p.epsilon, "1 (times a^2)");
  put("cutoff_ratio", p.cutoff_ratio, "1 (a_cut / a)");
  put("disc_fluid_cutoff_ratio", p.disc_fluid_cutoff > 0.0 ? p.disc_fluid_cutoff : p.cutoff_ratio,
      "1 (a_cut / a of eq. 6 between ring and fluid/wall particles; 1 = repulsive branch only)");
  put("time_step_ratio", p.time_step, "t*");
  put("lattice_ratio", p.lattice_ratio, "1 (a0 / a)");
  put("random_velocity_ratio", p.random_velocity, "v_s");
  put("core_force_ratio", p.core_force, "f");
  put("core_cutoff_ratio", p.core_cutoff, "a");
  file.set_attribute(object, "wall_velocity", p.wall_velocity == WallVelocity::mirror ? "mirror" : "rest");
  put("wall_mirror_limit", p.mirror_limit, "1");
  put_int("wall_rows", p.wall_rows);
  put_int("equilibrate", p.equilibrate ? 1 : 0);
  put("equilibration_compression", p.compression, "rho0");
  put("equilibration_target_pressure", p.target_pressure, "K");
  put("equilibration_hold", p.hold, "L/v_s");
  put("equilibration_ramp", p.ramp, "L/v_s");
  put("equilibration_settle", p.settle, "L/v_s");
  put_int("initial_flow", p.initial_flow ? 1 : 0);
  file.set_attribute(object, "viscous_velocity", p.extrapolate_velocity ? "extrapolated" : "half_step");
  put("skin", p.skin, "a");
  put("disc_gap", p.disc_gap, "a");
  put("wall_clearance", p.wall_clearance, "a");
  put("fluid_exclusion", p.fluid_exclusion, "a");
  put("ring_offset", p.ring_offset, "a (outer ring at R_r = R + ring_offset)");
  put_int("fill_voids", p.fill_voids ? 1 : 0);
  put_int("seed", static_cast<std::int64_t>(p.seed));
  put_int("threads", thread_count(p));
  // Derived at resolution N (eq. 8).
  put_int("lattice_columns", d.columns);
  put("distance", d.distance, "length (a)");
  put("mass", d.mass, "mass (m)");
  put("force", d.force, "force (f)");
  put("lattice_spacing", d.spacing, "length (a0)");
  put("length", d.length, "length (L)");
  put("sound_speed", d.sound_speed, "length/time (v_s)");
  put("time_unit", d.time_unit, "time (t*)");
  put("time_step", d.time_step, "time (dt)");
  put("cutoff", d.cutoff, "length (a_cut, kernel support)");
  put("fluid_density", d.fluid_density, "mass/length^2 (rho0 = m / a0^2)");
  put("eos_coefficient", d.eos_coefficient, "mass/time^2 (B, 2D pressure)");
  put("bulk_modulus", d.bulk_modulus, "mass/time^2 (K = gamma B = rho0 v_s^2)");
  put("kinematic_viscosity", d.kinematic_viscosity, "length^2/time (nu = (alpha/8 + beta) a_cut v_s)");
  put("model_viscosity", model_viscosity(), "mass/time (mu = nu rho0)");
  put("suspension_density", density_s_, "mass/length^2 (rho_s, eq. 5)");
  put("body_force_c0", d.reference_body_force, "length/time^2 (g at c = 0)");
  put("body_force", body_force_, "length/time^2 (g(c) = g0 rho0 / rho_s)");
  put("poiseuille_mach", 1.5 * d.reference_body_force * d.length * d.length / (12.0 * d.kinematic_viscosity) / d.sound_speed,
      "1 (peak Poiseuille velocity of the pure fluid / v_s)");
  put("radius", d.radius, "length (R)");
  put("ring_radius", d.ring_radius, "length (R_r = R + ring_offset a, the outer ring)");
  put("core_force", d.core_force, "force (f_core)");
  put("core_cutoff", d.core_cutoff, "length (a_core)");
  put_int("discs", discs_ ? static_cast<std::int64_t>(discs_->count()) : 0);
  put_int("fluid_particles_used", static_cast<std::int64_t>(particles_.count(Kind::fluid)));
  put_int("wall_particles", static_cast<std::int64_t>(particles_.count(Kind::wall)));
  put("reference_density", eos_.reference_density(), "mass/length^2 (rho_ref of the EOS after equilibration)");
  const auto& r = report_;
  put_int("equilibration_steps", r.steps);
  put("equilibration_wall_seconds", r.wall_seconds, "s");
  put("equilibration_reference_density", r.reference_density, "rho0");
  put("equilibration_mean_pressure", r.mean_pressure, "K");
  put("equilibration_density_mean", r.density_mean, "rho0");
  put("equilibration_density_spread", r.density_spread, "1 (std of rho_i / mean)");
  put("equilibration_density_max_deviation", r.density_max_deviation, "1 (max |rho_i / mean - 1|)");
  put("equilibration_minimum_pair_distance", r.minimum_pair_distance, "a");
  if (discs_) {
    put("disc_mass", discs_->shape().mass, "mass (m_p)");
    put("disc_inertia", discs_->shape().inertia, "mass*length^2 (Theta_p)");
    put_int("disc_outer_ring", discs_->shape().outer);
    put_int("disc_inner_ring", discs_->shape().inner);
    put_int("disc_members", discs_->shape().members());
  }
}

}  // namespace suspension::sph
