// Writing the result file (result_file.hpp). Units: the paper's model units, "model ...".
#include "result_file.hpp"

#include <suspension/run/parameter_attributes.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <cmath>
#include <numbers>

namespace suspension::channel {
namespace {

// An attribute and its units ("<name>_units") on a parameter group.
void parameter(h5::File& f, const std::string& group, const std::string& name, double value,
               const std::string& units) {
  f.set_attribute(group, name, value);
  if (!units.empty()) f.set_attribute(group, name + "_units", units);
}
void parameter(h5::File& f, const std::string& group, const std::string& name, std::int64_t value,
               const std::string& units) {
  f.set_attribute(group, name, value);
  if (!units.empty()) f.set_attribute(group, name + "_units", units);
}

void write_parameters(h5::File& f, const ResultContent& c) {
  const std::string d = "/parameters/driver";
  f.create_group(d);
  // The driver's keys as run: the thread count used (after -t), the last step (after a
  // continuation), no snapshot file without snapshots.
  RunOptions run = c.options;
  run.threads = c.threads;
  if (run.snapshot_interval <= 0) run.snapshot_file.clear();
  write_parameter_attributes(f, d, run_option_parameters(), run);
  parameter(f, d, "profile_block_samples", ProfileAccumulator::default_block_samples, "samples");
  f.set_attribute(d, "steady_state_method", "max_effective_samples (Chodera 2016)");
  f.set_attribute(d, "error_method", "blocking (Flyvbjerg-Petersen, Jonsson plateau)");

  const auto& k = c.constants;
  const std::string ch = "/parameters/channel";
  f.create_group(ch);
  parameter(f, ch, "length", k.length, "model length (L)");
  parameter(f, ch, "body_force", k.body_force, "model length/time^2 (g, per unit mass)");
  parameter(f, ch, "density", k.density, "model mass/length^2 (rho_s, eq. 5)");
  parameter(f, ch, "fluid_mass", k.fluid_mass, "model mass (m)");
  parameter(f, ch, "sound_speed", k.sound_speed, "model length/time (v_s)");
  parameter(f, ch, "time_unit", k.time_unit, "model time (t* = 2 pi sqrt(m a / 6 f))");
  parameter(f, ch, "reference_viscosity", k.reference_viscosity,
            "model mass/time (SPH input viscosity; 0 for PD)");
  parameter(f, ch, "fluid_particles", k.fluid_particles, "particles (mobile fluid)");
  parameter(f, ch, "discs", k.discs, "discs (proppant particles)");
  parameter(f, ch, "time_step", c.simulation.time_step(), "model time");

  const std::string m = "/parameters/" + c.simulation.method();
  f.create_group(m);
  c.simulation.write_parameters(f, m);
}

void write_profile(h5::File& f, const ResultContent& c) {
  if (!c.profile_estimate) return;
  const auto& pe = *c.profile_estimate;
  const auto& p = pe.profile;
  f.write("/profile/y", p.y, "model length (bin centre; walls at 0 and L)");
  f.write("/profile/vx", p.vx, "model length/time");
  f.write("/profile/vx_stderr", p.vx_stderr, "model length/time");
  f.write("/profile/temperature", p.temperature, "model energy (thermal kinetic energy per particle)");
  f.write("/profile/temperature_stderr", p.temperature_stderr, "model energy");
  f.write("/profile/particles", p.particles, "particles per bin per sample");
  std::vector<std::int64_t> used(pe.used.begin(), pe.used.end());
  f.write("/profile/used_in_fit", used, "1 = bin used in the curvature fit");
  f.set_attribute("/profile", "blocks", p.blocks);
  f.set_attribute("/profile", "samples", p.samples);
  f.set_attribute("/profile", "first_sample", c.estimates.steady_start_sample);
  if (pe.fit) {
    std::vector<double> fitted(p.y.size());
    for (std::size_t i = 0; i < p.y.size(); ++i) fitted[i] = pe.fit->evaluate(p.y[i]);
    f.write("/profile/vx_fit", fitted, "model length/time (fitted parabola c0 + c1 y + c2 y^2)");
    f.set_attribute("/profile", "fit_coefficients",
                    std::vector<double>{pe.fit->coefficients[0], pe.fit->coefficients[1],
                                        pe.fit->coefficients[2]});
    f.set_attribute("/profile", "fit_reduced_chi_squared", pe.fit->reduced_chi_squared);
    f.set_attribute("/profile", "fit_p_value", pe.fit->p_value);
    f.set_attribute("/profile", "fit_degrees_of_freedom", static_cast<std::int64_t>(pe.fit->degrees_of_freedom));
  }
}

// "What c means" (issue 12): the nominal c of the discs' count and radius beside the
// effective c_eff = N_p pi R_h^2 / L^2 of the measured hydrodynamic radius R_h.
void write_hydrodynamic(h5::File& f, const ResultContent& c) {
  const auto& k = c.constants;
  const std::string r = "/result";
  const double area = k.length * k.length;
  const double nominal = k.discs > 0 ? static_cast<double>(k.discs) * std::numbers::pi * k.disc_radius * k.disc_radius / area : 0.0;
  f.write_scalar(r + "/concentration", nominal, "1 (nominal area fraction N_p pi R^2 / L^2)");
  if (k.discs == 0 || !c.hydrodynamic) {
    f.write_scalar(r + "/effective_concentration", 0.0, "1 (N_p pi R_h^2 / L^2; no discs)");
    return;
  }
  const auto& h = *c.hydrodynamic;
  const double a = k.particle_distance;
  const double ceff = static_cast<double>(k.discs) * std::numbers::pi * h.radius * h.radius / area;
  f.write_scalar(r + "/hydrodynamic_radius", h.radius / a,
                 "a (Gibbs dividing radius of the fluid density around the disc centres)");
  f.write_scalar(r + "/hydrodynamic_radius_stderr", h.radius_stderr / a, "a (jackknife over blocks)");
  f.write_scalar(r + "/effective_concentration", ceff, "1 (N_p pi R_h^2 / L^2)");
  f.write_scalar(r + "/effective_concentration_stderr", 2.0 * ceff * h.radius_stderr / h.radius, "1");
  f.set_attribute(r, "hydrodynamic_radius_reliable", static_cast<std::int64_t>(h.reliable));
  f.set_attribute(r, "hydrodynamic_radius_note", h.note);
  // Where the discs are, and the dilute limit at this run's distribution (disc_density.hpp).
  f.write_scalar(r + "/shear_weight", h.shear_weight,
                 "1 (<w>: mean over discs of 12 ((y_c - L/2)^2 + R_r^2/4) / L^2; 1 for discs spread evenly)");
  f.write_scalar(r + "/shear_weight_stderr", h.shear_weight_stderr, "1 (jackknife over blocks)");
  f.write_scalar(r + "/einstein_mu_r", 1.0 + 2.0 * ceff * h.shear_weight,
                 "1 (dilute limit of eq. 5 at this run's discs: 1 + 2 c_eff <w>, 2D Einstein [mu] = 2)");
  const std::string d = "/disc_density";
  f.create_group(d);
  if (!h.centre_y.empty()) {
    f.write(d + "/centre_y", h.centre_y, "model length (bin centre across the channel; walls at 0 and L)");
    f.write(d + "/centre_density", h.centre_density,
            "1/model length (probability density of the disc centres over the window; integrates to 1)");
  }
  parameter(f, d, "centre_measurements", h.centre_measurements, "disc centres counted (discs x measurements)");
  std::vector<double> r_in_a(h.r.size());
  for (std::size_t i = 0; i < h.r.size(); ++i) r_in_a[i] = h.r[i] / a;
  f.write(d + "/r", r_in_a, "a (distance from a disc centre, bin centre)");
  f.write(d + "/g", h.g, "1 (fluid number density / bulk density, pooled over discs, Voronoi cells, out of the wall bands)");
  const auto& g = c.disc_density->geometry();
  parameter(f, d, "bulk_density", h.bulk_density, "fluid particles per model length^2 (n_b, far region)");
  parameter(f, d, "bulk_area_fraction", h.bulk_area_fraction, "1 (far region / L^2)");
  parameter(f, d, "measurements", h.measurements, "density measurements in the window");
  parameter(f, d, "jackknife_groups", h.groups, "groups of consecutive blocks");
  parameter(f, d, "ring_radius", g.ring_radius / a, "a (outer ring R + ring_offset)");
  parameter(f, d, "nominal_radius", k.disc_radius / a, "a (R)");
  parameter(f, d, "integration_radius", g.ring_radius / a + g.window, "a (r_max = ring radius + window)");
  parameter(f, d, "average_from", g.ring_radius / a + g.average_from,
            "a (pi R_h^2 = mean running Gibbs area over (this, r_max])");
  parameter(f, d, "wall_band", g.wall_band, "a (points this close to a wall plane left out)");
  parameter(f, d, "bin_width", g.bin_width, "a");
  parameter(f, d, "ghost_spacing", g.ghost_spacing, "a (ghost grid measuring the accessible areas)");
  parameter(f, d, "interval", c.disc_density->interval(), "samples between density measurements");
  parameter(f, d, "block_samples", c.disc_density->block_samples(), "samples per block");
  f.set_attribute(d, "first_sample", c.estimates.steady_start_sample);
  f.set_attribute(d, "estimator",
                  "pi R_h^2 n_b = integral_0^r_max (n_b - n(r)) 2 pi r dr; n(r)/n_b = g(r) per bin from the fluid "
                  "count over a ghost-grid (ideal gas) count in each disc's Voronoi cell out of the wall bands; "
                  "n_b in the region farther than r_max from every disc; error: delete-one-group jackknife");
}

void write_results(h5::File& f, const ResultContent& c) {
  const auto& e = c.estimates;
  const std::string r = "/result";
  f.create_group(r);
  f.write_scalar(r + "/viscosity", e.viscosity, "model mass/time (eq. 5: rho_s g L^2 / (12 v_av))");
  f.write_scalar(r + "/viscosity_stderr", e.viscosity_stderr, "model mass/time");
  f.write_scalar(r + "/viscosity_relative_stderr", e.relative_error(), "1");
  f.write_scalar(r + "/viscosity_profile", e.viscosity_profile, "model mass/time (-rho_s g / v_x'')");
  f.write_scalar(r + "/viscosity_profile_stderr", e.viscosity_profile_stderr,
                 "model mass/time (scaled by max(1, sqrt(chi^2/dof)))");
  f.write_scalar(r + "/slip_length", e.slip_length,
                 "model length (Navier slip length v/|v'| of the fitted parabola at y = 0 and L, mean of the two walls; "
                 "negative: the no-slip plane inside the fluid; mu_eq5 = mu_profile / (1 + 6 b / L))");
  f.write_scalar(r + "/slip_length_stderr", e.slip_length_stderr, "model length (scaled by max(1, sqrt(chi^2/dof)))");
  f.write_scalar(r + "/density", e.density, "model mass/length^2 (rho_s, eq. 5)");
  f.write_scalar(r + "/v_av", e.v_av, "model length/time");
  f.write_scalar(r + "/v_av_stderr", e.v_av_stderr, "model length/time");
  f.write_scalar(r + "/temperature", e.temperature, "model energy (thermal kinetic energy per fluid particle)");
  f.write_scalar(r + "/temperature_stderr", e.temperature_stderr, "model energy");
  f.write_scalar(r + "/reynolds_number", e.reynolds, "1 (rho_s v_av L / mu_s)");
  f.write_scalar(r + "/reynolds_number_stderr", e.reynolds_stderr, "1");
  f.write_scalar(r + "/steady_start_time", e.steady_start_time, "model time");
  f.write_scalar(r + "/steady_start_time_v_av", e.steady_start_time_v_av, "model time (detected in v_av)");
  f.write_scalar(r + "/steady_start_time_temperature", e.steady_start_time_temperature,
                 "model time (detected in T)");
  f.write_scalar(r + "/steady_start_wall_time", e.steady_start_wall, "s (wall clock of computing)");
  f.write_scalar(r + "/relaxation_time", e.relaxation_time,
                 "model time (tau of v_av = v_inf + A exp(-t/tau))");
  f.write_scalar(r + "/correlation_time", e.correlation_time,
                 "model time (integrated autocorrelation time of v_av: max(blocking estimate, flux-mode floor))");
  f.write_scalar(r + "/correlation_time_estimate", e.correlation_time_estimate,
                 "model time (blocking estimate of the integrated autocorrelation time of v_av)");
  f.write_scalar(r + "/correlation_time_floor", e.correlation_time_floor,
                 "model time (flux-mode floor rho_s L^2 / (12 mu_s); NaN: none)");
  f.write_scalar(r + "/error_scale", e.error_scale,
                 "1 (sqrt(floor / estimate) by which the errors of v_av, mu_s, Re were raised; 1: not raised)");
  f.write_scalar(r + "/effective_samples", e.effective_samples, "1");
  f.write_scalar(r + "/steady_samples", static_cast<double>(e.steady_samples), "samples");
  const double reference = c.constants.reference_viscosity;
  if (reference > 0) {
    f.write_scalar(r + "/reference_viscosity", reference, "model mass/time (the model's input viscosity)");
    f.write_scalar(r + "/viscosity_over_reference", e.viscosity / reference, "1");
    f.write_scalar(r + "/viscosity_over_reference_stderr", e.viscosity_stderr / reference, "1");
  }
  f.set_attribute(r, "steady_state_reliable", static_cast<std::int64_t>(e.steady));
  f.set_attribute(r, "error_reliable", static_cast<std::int64_t>(e.error_reliable));
  f.set_attribute(r, "relaxation_fit_valid", static_cast<std::int64_t>(e.relaxation_fit_valid));
  f.set_attribute(r, "target_error", c.options.target_error);
  f.set_attribute(r, "target_reached", static_cast<std::int64_t>(c.target_reached));
  f.set_attribute(r, "analysis_error", c.analysis_error);
  f.set_attribute(r, "reynolds_definition", "Re = rho_s v_av L / mu_s (mu_s from eq. 5) = 12 v_av^2 / (g L)");

  write_hydrodynamic(f, c);

  const std::string pf = "/performance";
  f.create_group(pf);
  const double steps = static_cast<double>(c.simulation.step_count());
  f.write_scalar(pf + "/wall_seconds", c.wall_seconds, "s (computing, all segments)");
  const double rate = c.wall_seconds > 0 ? steps / c.wall_seconds : 0.0;
  f.write_scalar(pf + "/steps_per_second", rate, "steps/s");
  f.write_scalar(pf + "/particle_steps_per_second", rate * static_cast<double>(c.constants.fluid_particles),
                 "fluid-particle steps/s");
  f.write_scalar(pf + "/cpu_seconds", c.cpu_seconds,
                 "s (CPU time of computing, all segments: the run's thread at 1 thread, else the process)");
  f.set_attribute(pf, "segments", c.segments);
  f.set_attribute(pf, "threads", static_cast<std::int64_t>(c.threads));
}

void write_checkpoint(h5::File& f, const ResultContent& c) {
  const std::string d = "/checkpoint/driver";
  f.create_group(d);
  f.set_attribute(d, "step", c.simulation.step_count());
  f.set_attribute(d, "time", c.simulation.time());
  f.set_attribute(d, "samples", static_cast<std::int64_t>(c.series.size()));
  f.set_attribute(d, "wall_seconds", c.wall_seconds);
  f.set_attribute(d, "cpu_seconds", c.cpu_seconds);
  f.set_attribute(d, "segments", c.segments);
  f.set_attribute(d, "snapshot_frames", c.snapshot_frames);
  f.set_attribute(d, "threads", static_cast<std::int64_t>(c.threads));
  f.set_attribute(d, "steps", c.options.steps);  // the last step (> the scene's when continued)
  c.profile.write(f, "/checkpoint/profile");
  if (c.disc_density) c.disc_density->write(f, "/checkpoint/disc_density");
  f.create_group("/checkpoint/simulation");
  c.simulation.write_checkpoint(f, "/checkpoint/simulation");
}

}  // namespace

void write_result_file(const std::filesystem::path& path, const ResultContent& c) {
  AtomicFile out(path);
  {
    auto f = h5::File::create(out.temp_path());
    h5::write_provenance(f, "suspension channel run: series, steady profile, viscosity (eq. 5), checkpoint");
    f.set_attribute("/", "format", result_format);
    f.set_attribute("/", "format_version", result_format_version);
    f.write_string("/status", c.status);
    f.set_attribute("/status", "message", c.message);
    f.set_attribute("/status", "step", c.simulation.step_count());
    f.write_string("/scene", c.scene_text);
    f.set_attribute("/scene", "file", c.scene_name);
    write_parameters(f, c);
    c.series.write(f, "/series");
    write_profile(f, c);
    write_results(f, c);
    write_checkpoint(f, c);
    f.close();
  }
  out.commit();
}

void mark_result_failed(const std::filesystem::path& path, const std::string& message, std::int64_t step) {
  if (!std::filesystem::exists(path)) return;
  AtomicFile out(path);
  {
    auto f = h5::File::open_copy(path, out.temp_path());
    f.write_string("/status", "failed");
    f.set_attribute("/status", "message", message);
    f.set_attribute("/status", "step", step);
    f.set_attribute("/status", "checkpoint_step", f.attribute_int("/checkpoint/driver", "step"));
    f.close();
  }
  out.commit();
}

}  // namespace suspension::channel
