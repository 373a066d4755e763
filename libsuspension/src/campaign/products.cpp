// The products of a campaign: NAME.h5, NAME.csv, NAME-closure.yaml, NAME.png (table.hpp).
#include <suspension/campaign/table.hpp>
#include <suspension/campaign/mu0_from.hpp>
#include <suspension/run/parameter_attributes.hpp>
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/version.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <sstream>

#include "products_detail.hpp"

namespace suspension::campaign {
using detail::g;
using detail::sample_curve;

namespace {

const char* viscosity_units = "model mass/time (2D dynamic viscosity, paper units at the campaign's N)";

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}


template <class F>
std::vector<double> column(const MethodTable& mt, F f) {
  std::vector<double> out;
  for (const auto& row : mt.rows) out.push_back(f(row));
  return out;
}

void write_scene_parameters(h5::File& f, const CampaignScene& s) {
  const std::string p = "/campaign";
  f.create_group(p);
  f.write_string(p + "/scene", s.text);
  f.set_attribute(p + "/scene", "file", s.file);
  // The described keys (scene_parameters.cpp), then the structured ones.
  channel::write_parameter_attributes(f, p, scene_parameters(), s);
  channel::write_parameter_attributes(f, p, fit_parameters(), s.fit);
  const auto joined = [](const std::vector<std::string>& names) {
    std::string text;
    for (const auto& n : names) text += (text.empty() ? "" : ",") + n;
    return text;
  };
  f.set_attribute(p, "methods", joined(s.methods));
  f.set_attribute(p, "concentrations", s.concentrations);
  f.set_attribute(p, "concentrations_units", "1 (area fraction c = pi R^2 N_p / L^2)");
  f.set_attribute(p, "seed_rule", "seed + (r - 1) + 100 round(1000 c), realization r = 1 ...");
  for (const auto& [m, n] : s.steps_per_method) f.set_attribute(p, "steps_" + m, n);
  f.set_attribute(p, "base", s.base_yaml);
  for (const auto& [m, text] : s.per_method_yaml) f.set_attribute(p, "per_method_" + m, text);
  f.set_attribute(p, "fit_models", joined(s.fit.models));
}

void write_runs(h5::File& f, const std::vector<RunRecord>& records) {
  f.create_group("/runs");
  std::vector<double> c, mu, mu_err, mu_prof, mu_prof_err, cpu, wall, temperature, reynolds, relax, corr, neff;
  std::vector<double> corr_estimate, corr_floor;
  std::vector<std::int64_t> realization, seed, steps, finished, discs, threads, steady;
  std::string files;
  for (const auto& r : records) {
    const std::string g_ = "/runs/" + std::filesystem::path(r.file).stem().string();
    f.create_group(g_);
    f.set_attribute(g_, "file", r.file);
    f.set_attribute(g_, "method", r.method);
    f.set_attribute(g_, "status", r.status);
    f.set_attribute(g_, "message", r.message);
    f.set_attribute(g_, "concentration", r.concentration);
    f.set_attribute(g_, "realization", static_cast<std::int64_t>(r.realization));
    f.set_attribute(g_, "seed", static_cast<std::int64_t>(r.seed));
    // mu0_from: the lender's c = 0 run, its file in OUTPUT/<borrowed_from>.runs/ ("" = this campaign's)
    f.set_attribute(g_, "borrowed_from", r.borrowed_from);
    if (r.status != "finished") continue;
    const auto put = [&](const std::string& name, double v, const std::string& units) {
      f.set_attribute(g_, name, v);
      f.set_attribute(g_, name + "_units", units);
    };
    put("viscosity", r.viscosity, viscosity_units);
    put("viscosity_stderr", r.viscosity_stderr, "model mass/time (within-run, blocking)");
    put("viscosity_profile", r.viscosity_profile, "model mass/time (profile curvature)");
    put("viscosity_profile_stderr", r.viscosity_profile_stderr, "model mass/time");
    put("v_av", r.v_av, "model length/time (steady mean)");
    put("v_av_stderr", r.v_av_stderr, "model length/time");
    put("v_av_std", r.v_av_std, "model length/time (standard deviation of the steady series)");
    put("v_av_min", r.v_av_min, "model length/time");
    put("v_av_max", r.v_av_max, "model length/time");
    put("density", r.density, "model mass/length^2 (rho_s)");
    put("body_force", r.body_force, "model length/time^2 (g)");
    put("length", r.length, "model length (L)");
    put("temperature", r.temperature, "model energy");
    put("reynolds_number", r.reynolds, "1");
    put("steady_start_time", r.steady_start_time, "model time");
    put("relaxation_time", r.relaxation_time, "model time");
    put("correlation_time", r.correlation_time, "model time (tau_int of v_av used: max of the two below)");
    put("correlation_time_estimate", r.correlation_time_estimate, "model time (the run file's estimate)");
    put("correlation_time_hydrodynamic", r.correlation_time_hydrodynamic,
        "model time (rho_s L^2 / (12 mu_s): the flux mode's floor)");
    put("error_scale", r.error_scale, "1 (stderr of the run file x this = the stderr used)");
    put("effective_samples", r.effective_samples, "1");
    put("simulated_time", r.simulated_time, "model time");
    put("time_step", r.time_step, "model time");
    put("wall_seconds", r.wall_seconds, "s (wall clock of computing, all segments)");
    put("cpu_seconds", r.cpu_seconds(), "s (wall x OpenMP threads)");
    f.set_attribute(g_, "steps", r.steps);
    f.set_attribute(g_, "steady_samples", r.steady_samples);
    f.set_attribute(g_, "fluid_particles", r.fluid_particles);
    f.set_attribute(g_, "discs", r.discs);
    f.set_attribute(g_, "threads", static_cast<std::int64_t>(r.threads));
    f.set_attribute(g_, "segments", r.segments);
    f.set_attribute(g_, "steady_state_reliable", static_cast<std::int64_t>(r.steady));
    f.set_attribute(g_, "error_reliable", static_cast<std::int64_t>(r.error_reliable));
  }
  // The same as columns, for plotting and spreadsheets (finished runs, in plan order).
  for (const auto& r : records) {
    if (r.status != "finished") continue;
    c.push_back(r.concentration);
    mu.push_back(r.viscosity);
    mu_err.push_back(r.viscosity_stderr);
    mu_prof.push_back(r.viscosity_profile);
    mu_prof_err.push_back(r.viscosity_profile_stderr);
    cpu.push_back(r.cpu_seconds());
    wall.push_back(r.wall_seconds);
    temperature.push_back(r.temperature);
    reynolds.push_back(r.reynolds);
    relax.push_back(r.relaxation_time);
    corr.push_back(r.correlation_time);
    corr_estimate.push_back(r.correlation_time_estimate);
    corr_floor.push_back(r.correlation_time_hydrodynamic);
    neff.push_back(r.effective_samples);
    realization.push_back(r.realization);
    seed.push_back(static_cast<std::int64_t>(r.seed));
    steps.push_back(r.steps);
    discs.push_back(r.discs);
    threads.push_back(r.threads);
    steady.push_back(r.steady ? 1 : 0);
    files += (files.empty() ? "" : "\n") + r.method + " " +
             (r.borrowed_from.empty() ? r.file : "../" + r.borrowed_from + ".runs/" + r.file);
  }
  const std::string t = "/runs_table";
  f.write(t + "/concentration", c, "1");
  f.write(t + "/viscosity", mu, viscosity_units);
  f.write(t + "/viscosity_stderr", mu_err, "model mass/time (within-run)");
  f.write(t + "/viscosity_profile", mu_prof, "model mass/time");
  f.write(t + "/viscosity_profile_stderr", mu_prof_err, "model mass/time");
  f.write(t + "/cpu_seconds", cpu, "s");
  f.write(t + "/wall_seconds", wall, "s");
  f.write(t + "/temperature", temperature, "model energy");
  f.write(t + "/reynolds_number", reynolds, "1");
  f.write(t + "/relaxation_time", relax, "model time");
  f.write(t + "/correlation_time", corr, "model time (tau_int of v_av used: max of the two below)");
  f.write(t + "/correlation_time_estimate", corr_estimate, "model time (the run file's estimate)");
  f.write(t + "/correlation_time_hydrodynamic", corr_floor, "model time (rho_s L^2 / (12 mu_s))");
  f.write(t + "/effective_samples", neff, "1");
  f.write(t + "/realization", realization, "1");
  f.write(t + "/seed", seed, "1");
  f.write(t + "/steps", steps, "steps");
  f.write(t + "/discs", discs, "discs");
  f.write(t + "/threads", threads, "OpenMP threads");
  f.write(t + "/steady_state_reliable", steady, "1 = yes");
  f.write_string(t + "/runs", files);
  // Issue 12: acceptance (finished runs only, in the order above) and "what c means".
  std::vector<std::int64_t> accepted;
  std::vector<double> window, ceff, radius;
  std::string why;
  for (const auto& r : records) {
    if (r.status != "finished") continue;
    accepted.push_back(r.accepted ? 1 : 0);
    window.push_back(r.window_correlation_times);
    ceff.push_back(r.effective_concentration);
    radius.push_back(r.hydrodynamic_radius);
    why += (why.empty() ? "" : "\n") + r.file + " " + (r.accepted ? "accepted" : r.rejection);
  }
  f.write(t + "/accepted", accepted, "1 = enters the table and the fits");
  f.write(t + "/window_correlation_times", window, "tau_int of v_av (steady window / correlation time)");
  f.write(t + "/effective_concentration", ceff, "1 (N_p pi R_h^2 / L^2)");
  f.write(t + "/hydrodynamic_radius", radius, "a");
  f.write_string(t + "/acceptance", why);
}

void write_method_table(h5::File& f, const MethodTable& mt) {
  const std::string t = "/methods/" + mt.method + "/table";
  f.create_group(t);
  f.write(t + "/c", column(mt, [](const auto& r) { return r.concentration; }), "1");
  std::vector<std::int64_t> count;
  for (const auto& r : mt.rows) count.push_back(static_cast<std::int64_t>(r.mu_s.count));
  f.write(t + "/count", count, "runs");
  f.write(t + "/mu_s", column(mt, [](const auto& r) { return r.mu_s.mean; }), viscosity_units);
  f.write(t + "/mu_s_std", column(mt, [](const auto& r) { return r.mu_s.standard_deviation; }),
          "model mass/time (between realizations, 1/(n-1))");
  f.write(t + "/mu_s_stderr", column(mt, [](const auto& r) { return r.mu_s.standard_error; }),
          "model mass/time (std / sqrt(n); within-run error when n = 1)");
  f.write(t + "/mu_s_within_run_error", column(mt, [](const auto& r) { return r.mu_s.within_run_error; }),
          "model mass/time (sqrt(sum se_i^2)/n: share of the error of the mean from the runs' own noise)");
  f.write(t + "/mu_s_within_run_rms", column(mt, [](const auto& r) { return r.mu_s.within_run_rms; }),
          "model mass/time (typical within-run error of one run)");
  f.write(t + "/mu_s_placement_spread", column(mt, [](const auto& r) { return r.mu_s.placement_spread; }),
          "model mass/time (sqrt(max(0, s^2 - mean se_i^2)): between placements beyond run noise)");
  f.write(t + "/mu_s_placement_error", column(mt, [](const auto& r) { return r.mu_s.placement_error; }),
          "model mass/time (placement_spread / sqrt(n))");
  f.write(t + "/heterogeneity_p_value", column(mt, [](const auto& r) { return r.mu_s.heterogeneity_p_value; }),
          "1 (Cochran's Q test of no placement spread)");
  f.write(t + "/mu_s_profile", column(mt, [](const auto& r) { return r.mu_s_profile; }),
          "model mass/time (mean of the profile-curvature estimates)");
  f.write(t + "/mu_s_profile_stderr", column(mt, [](const auto& r) { return r.mu_s_profile_stderr; }),
          "model mass/time");
  f.write(t + "/mu_r", column(mt, [](const auto& r) { return r.mu_r; }), "1 (mu_s / mu0)");
  f.write(t + "/mu_r_std", column(mt, [](const auto& r) { return r.mu_r_std; }), "1 (std of mu_s / mu0)");
  f.write(t + "/mu_r_stderr", column(mt, [](const auto& r) { return r.mu_r_stderr; }),
          "1 (stderr of the ratio of means, mu0's error propagated)");
  f.write(t + "/mu_r_within_run_error", column(mt, [](const auto& r) { return r.mu_r_within_run; }), "1");
  f.write(t + "/mu_r_placement_error", column(mt, [](const auto& r) { return r.mu_r_placement; }), "1");
  f.write(t + "/reynolds_number", column(mt, [](const auto& r) { return r.reynolds; }), "1 (mean over runs)");
  f.write(t + "/temperature", column(mt, [](const auto& r) { return r.temperature; }), "model energy");
  f.write(t + "/cpu_seconds", column(mt, [](const auto& r) { return r.cpu_seconds; }), "s");
  std::vector<std::int64_t> accepted, finished;
  for (const auto& r : mt.rows) {
    accepted.push_back(static_cast<std::int64_t>(r.accepted));
    finished.push_back(static_cast<std::int64_t>(r.finished));
  }
  f.write(t + "/accepted", accepted, "runs (steady state reliable, window >= min_window tau_int)");
  f.write(t + "/finished", finished, "runs (accepted or not)");
  f.write(t + "/half_difference", column(mt, [](const auto& r) { return r.half_difference; }),
          "1 (mean over accepted runs of (mu_2nd half - mu_1st half) / mu_s)");
  f.write(t + "/half_difference_stderr", column(mt, [](const auto& r) { return r.half_difference_stderr; }), "1");
  f.write(t + "/c_eff", column(mt, [](const auto& r) { return r.effective_concentration; }),
          "1 (mean N_p pi R_h^2 / L^2 of the accepted runs)");
  f.write(t + "/c_eff_stderr", column(mt, [](const auto& r) { return r.effective_concentration_stderr; }), "1");
  f.write(t + "/syst_definition", column(mt, [](const auto& r) { return r.syst_definition; }),
          "1 (|mu_r from the profile curvature - mu_r from eq. 5|, same windows)");
  f.write(t + "/syst_window", column(mt, [](const auto& r) { return r.syst_window; }),
          "1 (mu_r |half_difference| / 2: drift left in the windows)");
  f.write(t + "/syst_total", column(mt, [](const auto& r) { return r.syst_total; }),
          "1 (quadrature sum of every systematic of the row: definition, window and fit.systematics)");
  f.write(t + "/syst_total_eq5", column(mt, [](const auto& r) { return r.syst_total_eq5; }),
          "1 (syst_total without the definition kind: the systematics of mu_r as eq. (5) defines it)");
  f.write(t + "/shear_weight", column(mt, [](const auto& r) { return r.shear_weight; }),
          "1 (<w>: mean over the discs of 12 ((y_c - L/2)^2 + R_r^2/4) / L^2; 1 for discs spread evenly)");
  f.write(t + "/shear_weight_stderr", column(mt, [](const auto& r) { return r.shear_weight_stderr; }), "1");
  f.write(t + "/einstein_mu_r", column(mt, [](const auto& r) { return r.einstein_mu_r; }),
          "1 (dilute limit of eq. 5 at the runs' disc distribution: 1 + 2 c_eff <w>)");
  f.set_attribute("/methods/" + mt.method, "mu0", mt.mu0);
  f.set_attribute("/methods/" + mt.method, "mu0_stderr", mt.mu0_stderr);
  f.set_attribute("/methods/" + mt.method, "mu0_units", viscosity_units);
  // Where mu0 (the c = 0 row) came from: "" = this campaign's own runs; else the campaign of
  // mu0_from (its files: /mu0_from), and why mu0 is NaN while one of them is not finished.
  f.set_attribute("/methods/" + mt.method, "mu0_from", mt.mu0_from);
  f.set_attribute("/methods/" + mt.method, "mu0_problem", mt.mu0_problem);
  f.set_attribute(t, "mu0_from", mt.mu0_from);
}

// /mu0_from: the borrowed c = 0 run files (mu0_from.hpp) and how they were checked.
void write_mu0_from(h5::File& f, const CampaignScene& scene, const std::vector<RunRecord>& records) {
  if (scene.mu0_from.empty()) return;
  const std::string g0 = "/mu0_from";
  f.create_group(g0);
  f.set_attribute(g0, "campaign", scene.mu0_from);
  std::string ignored;
  for (const auto& k : disc_only_run_keys()) ignored += (ignored.empty() ? "" : ",") + k;
  f.set_attribute(g0, "ignored_keys", ignored + ",checkpoint_interval,plots");
  f.set_attribute(g0, "how",
                  "the c = 0 rows are built from campaign " + scene.mu0_from +
                      "'s c = 0 run files, read as this campaign's own runs (read_run_record, this campaign's "
                      "acceptance); each file's stored /scene equals this campaign's composed c = 0 run but for "
                      "ignored_keys (no effect without discs, or on no result); while one is not finished no "
                      "borrowed run enters and mu0, mu_r are NaN. mu0 is shared with " + scene.mu0_from +
                      ": a comparison of the two campaigns' mu_r has correlated mu0 errors");
  std::string files;
  for (const auto& r : records) {
    if (r.borrowed_from.empty()) continue;
    files += (files.empty() ? "" : "\n") + r.borrowed_from + ".runs/" + r.file + " " + r.status +
             (r.status == "finished" ? " step " + std::to_string(r.steps) + (r.accepted ? " accepted" : " " + r.rejection)
                                     : " (" + r.message + ")");
  }
  f.write_string(g0 + "/files", files);
  f.set_attribute(g0 + "/files", "paths_relative_to", "the output directory (of NAME.h5)");
}

void write_fits(h5::File& f, const FitSet& set) {
  const std::string base = "/fits/" + set.name;
  f.create_group(base);
  f.set_attribute(base, "source", set.data.source);
  f.set_attribute(base, "problem", set.problem);
  f.write(base + "/c", set.data.c, "1");
  f.write(base + "/mu_r", set.data.mu_r, "1");
  f.write(base + "/sigma", set.data.sigma, "1 (absolute 1-sigma error of mu_r)");
  for (const auto& fit : set.fits) {
    const std::string m = base + "/" + fit.model();
    const auto& s = fit.statistics;
    f.create_group(m);
    f.set_attribute(m, "rank", static_cast<std::int64_t>(s.rank));
    f.set_attribute(m, "criterion", s.criterion);
    f.set_attribute(m, "chi2", s.chi2);
    f.set_attribute(m, "chi2_per_dof", s.chi2_per_dof);
    f.set_attribute(m, "aic", s.aic);
    f.set_attribute(m, "aicc", s.aicc);
    f.set_attribute(m, "bic", s.bic);
    f.set_attribute(m, "points", static_cast<std::int64_t>(s.points));
    f.set_attribute(m, "dof", static_cast<std::int64_t>(s.dof));
    f.set_attribute(m, "converged", static_cast<std::int64_t>(fit.converged));
    f.set_attribute(m, "at_bound", static_cast<std::int64_t>(fit.at_bound));
    f.set_attribute(m, "bootstrap_samples", static_cast<std::int64_t>(s.bootstrap_samples));
    f.set_attribute(m, "confidence", s.confidence);
    for (std::size_t j = 0; j < s.parameter_names.size(); ++j) {
      const auto& n = s.parameter_names[j];
      f.set_attribute(m, n, s.parameter_values[j]);
      f.set_attribute(m, n + "_stderr", s.parameter_stderr[j]);
      if (j < s.parameter_systematic.size()) f.set_attribute(m, n + "_systematic", s.parameter_systematic[j]);
      if (j < s.ci_low.size()) {
        f.set_attribute(m, n + "_ci_low", s.ci_low[j]);
        f.set_attribute(m, n + "_ci_high", s.ci_high[j]);
      }
    }
    // The fitted curve on a fine grid, for plots.
    std::vector<double> cs, mus;
    sample_curve(*fit.closure, std::min(0.65, fit.closure->critical_concentration() * 0.999), 130, cs, mus);
    f.write(m + "/curve_c", cs, "1");
    f.write(m + "/curve_mu_r", mus, "1");
  }
}

}  // namespace

const closure::ModelFit* best_valid_fit(const FitSet& set) {
  for (const auto& fit : set.fits) {
    if (fit.converged && !fit.at_bound) return &fit;
  }
  return nullptr;
}

CampaignProducts products_of(const CampaignScene& scene) {
  CampaignProducts p;
  const auto& d = scene.output_directory;
  p.h5 = d / (scene.name + ".h5");
  p.csv = d / (scene.name + ".csv");
  p.closure = d / (scene.name + "-closure.yaml");
  p.png = d / (scene.name + ".png");
  p.fits = d / (scene.name + "-fits.txt");
  p.error_vs_cost_csv = d / (scene.name + "-error-vs-cost.csv");
  p.error_vs_cost_png = d / (scene.name + "-error-vs-cost.png");
  p.runs = runs_directory(scene);
  return p;
}

void write_campaign_file(const CampaignScene& scene, const std::vector<RunRecord>& records,
                         const CampaignTable& table, bool complete, const std::filesystem::path& path) {
  AtomicFile out(path);
  {
    auto f = h5::File::create(out.temp_path());
    h5::write_provenance(f, "suspension campaign: mu_s(c) ensembles, mu_s/mu0 table, closure fits (Fig. 3)");
    f.set_attribute("/", "format", "suspension-campaign");
    f.set_attribute("/", "format_version", std::int64_t{1});
    f.set_attribute("/", "commit", suspension::git_commit);
    f.set_attribute("/", "written", utc_now());
    f.write_string("/status", complete ? "complete" : "incomplete");
    f.set_attribute("/status", "runs_planned", static_cast<std::int64_t>(table.runs_planned));
    f.set_attribute("/status", "runs_finished", static_cast<std::int64_t>(table.runs_finished));
    f.set_attribute("/status", "runs_failed", static_cast<std::int64_t>(table.runs_failed));
    f.create_group("/compute");
    f.write_scalar("/compute/cpu_seconds", table.cpu_seconds, "s (sum over finished runs of wall x threads)");
    f.write_scalar("/compute/cpu_hours", table.cpu_seconds / 3600.0, "h");
    write_scene_parameters(f, scene);
    write_runs(f, records);
    write_mu0_from(f, scene, records);
    for (const auto& mt : table.methods) write_method_table(f, mt);
    // /table: the points every fit set "all" (or the single method) used, readable by
    // `suspension closure fit NAME.h5` (closure::read_table, group /table).
    if (const FitSet* best = table.best_set()) {
      std::vector<double> c = {0.0}, mu = {1.0}, sigma = {0.0};
      c.insert(c.end(), best->data.c.begin(), best->data.c.end());
      mu.insert(mu.end(), best->data.mu_r.begin(), best->data.mu_r.end());
      sigma.insert(sigma.end(), best->data.sigma.begin(), best->data.sigma.end());
      f.write("/table/c", c, "1");
      f.write("/table/mu_r", mu, "1 (mu_s / mu0)");
      f.write("/table/mu_r_stderr", sigma, "1");
      f.set_attribute("/table", "fit_set", best->name);
      f.set_attribute("/table", "concentration_axis", table.concentration_axis);
    }
    for (const auto& set : table.fit_sets) write_fits(f, set);
    write_budget(f, scene, table);
    f.close();
  }
  out.commit();
}

std::string table_csv(const CampaignScene& scene, const CampaignTable& table) {
  std::ostringstream out;
  out << "# suspension campaign " << scene.name << ": mu_s(c) by eq. (5), N = " << scene.fluid_particles << ", "
      << scene.realizations << (scene.realizations == 1 ? " realization" : " realizations") << " per c, " << scene.steps_text()
      << (scene.target_error > 0 ? " (cap; target_error " + g(scene.target_error) + ")" : "") << "\n";
  out << "# mu_s in model mass/time; mu_r = mu_s/mu0 (mu0: c = 0 of the same method); std: between realizations;"
         " stderr: of the mean; within_run/placement: the two parts of the error of the mean\n";
  out << "# commit " << suspension::git_commit << "; runs finished " << table.runs_finished << " of "
      << table.runs_planned << "\n";
  out << "c,method,count,mu_s,mu_s_std,mu_s_stderr,mu_s_within_run_error,mu_s_placement_spread,"
         "heterogeneity_p,mu_r,mu_r_std,mu_r_stderr,mu_r_within_run_error,mu_r_placement_error,"
         "mu_s_profile,mu_s_profile_stderr,reynolds,temperature,c_eff,c_eff_stderr,accepted,finished,"
         "half_difference,half_difference_stderr,syst_definition,syst_window,";
  const auto kinds = systematic_kinds(scene);
  for (std::size_t k = 2; k < kinds.size(); ++k) out << "syst_" << kinds[k] << ",";
  out << "syst_total,c_fit,c_fit_stderr,shear_weight,shear_weight_stderr,einstein_mu_r,syst_total_eq5\n";
  for (const auto& mt : table.methods) {
    for (const auto& r : mt.rows) {
      char line[1024];
      std::snprintf(line, sizeof line,
                    "%.4g,%s,%zu,%.10g,%.6g,%.6g,%.6g,%.6g,%.4g,%.10g,%.6g,%.6g,%.6g,%.6g,%.8g,%.6g,%.6g,%.6g,"
                    "%.6g,%.4g,%zu,%zu,%.4g,%.4g,%.4g,%.4g,",
                    r.concentration, mt.method.c_str(), r.mu_s.count, r.mu_s.mean, r.mu_s.standard_deviation,
                    r.mu_s.standard_error, r.mu_s.within_run_error, r.mu_s.placement_spread,
                    r.mu_s.heterogeneity_p_value, r.mu_r, r.mu_r_std, r.mu_r_stderr, r.mu_r_within_run,
                    r.mu_r_placement, r.mu_s_profile, r.mu_s_profile_stderr, r.reynolds, r.temperature,
                    r.effective_concentration, r.effective_concentration_stderr, r.accepted, r.finished,
                    r.half_difference, r.half_difference_stderr, r.syst_definition, r.syst_window);
      out << line;
      for (std::size_t k = 2; k < kinds.size(); ++k) {
        const double shift = r.concentration > 0 ? std::abs(r.systematic(kinds[k])) : 0.0;
        std::snprintf(line, sizeof line, "%.4g,", shift);
        out << line;
      }
      std::snprintf(line, sizeof line, "%.4g,%.6g,%.4g,%.5g,%.3g,%.5g,%.4g\n", r.syst_total, r.axis_c,
                    r.axis_c_stderr, r.shear_weight, r.shear_weight_stderr, r.einstein_mu_r, r.syst_total_eq5);
      out << line;
    }
  }
  // mu0_from: where the c = 0 rows came from, and why mu_r is NaN while a borrowed run is missing.
  for (const auto& mt : table.methods) {
    if (mt.mu0_from.empty()) continue;
    out << "# " << mt.method << " c = 0 (mu0): mu0_from " << mt.mu0_from << ", the c = 0 runs of campaign "
        << mt.mu0_from << " (" << mt.mu0_from << ".runs/" << mt.method << "-c0.000-rK.h5), not run here\n";
    if (!mt.mu0_problem.empty()) out << "# " << mt.method << ": " << mt.mu0_problem << "; mu_r is NaN until it is\n";
  }
  // Concentrations whose finished runs were all rejected (issue 12: counted, not used).
  for (const auto& mt : table.methods) {
    for (const auto& [c, count] : table.rejected_only(mt.method)) {
      out << "# " << mt.method << " c = " << g(c) << ": 0 of " << count << " finished runs accepted\n";
    }
  }
  return out.str();
}

void write_closure_file(const CampaignScene& scene, const CampaignTable& table, const std::filesystem::path& path) {
  const FitSet* set = table.best_set();
  if (!set) throw Error("campaign " + scene.name + ": no closure was fitted (too few points); no " + path.string());
  const closure::ModelFit* chosen = best_valid_fit(*set);
  if (!chosen) {
    throw Error("campaign " + scene.name + ": no model fit converged inside its bounds (see " + scene.name +
                "-fits.txt); no " + path.string());
  }
  const auto& best = *chosen;
  closure::ClosureFile file;
  file.closure = best.closure->clone();
  // mu0: the pure-fluid viscosity of the (first) method of the set, in model units.
  const MethodTable* mt = &table.methods.front();
  for (const auto& m : table.methods) {
    if (m.method == set->name) mt = &m;
  }
  file.mu0 = mt->mu0;
  file.mu0_units = "model mass/time (" + mt->method + ", 2D, N = " + std::to_string(scene.fluid_particles) +
                   "; a fracture code uses its own fluid's mu0 with this mu_r)";
  file.dimension = closure::Dimension::two;
  file.concentration_axis = table.concentration_axis == "effective" ? closure::ConcentrationAxis::effective
                                                                     : closure::ConcentrationAxis::nominal;
  if (!set->data.c.empty()) {
    file.valid_range = closure::ValidRange{*std::min_element(set->data.c.begin(), set->data.c.end()),
                                           *std::max_element(set->data.c.begin(), set->data.c.end())};
  }
  file.fit = best.statistics;
  file.provenance.table = scene.name + ".h5:/table (fit set '" + set->name + "')";
  file.provenance.commit = suspension::git_commit;
  file.provenance.date = utc_now();
  std::string methods;
  for (const auto& m : scene.methods) methods += (methods.empty() ? "" : "+") + m;
  file.provenance.notes = "suspension campaign " + scene.name + ": " + methods + ", N = " +
                          std::to_string(scene.fluid_particles) + ", " + std::to_string(scene.realizations) +
                          " realizations x " + std::to_string(scene.concentrations.size()) + " concentrations, " +
                          scene.steps_text() + "; best of " +
                          std::to_string(set->fits.size()) + " models by " + scene.fit.criterion +
                          (table.runs_finished + table.runs_failed < table.runs_planned ? " (campaign incomplete)" : "") +
                          (mt->mu0_from.empty() ? "" : "; mu0 (c = 0) from campaign " + mt->mu0_from + "'s runs");
  closure::save(file, path);
}

// The dilute limit (2D Einstein at the measured disc distribution, run/disc_density.hpp) against
// the measured mu_r, per c up to 0.25: a check of the table against an analytic target, not a fit.
static std::string dilute_report(const CampaignTable& table) {
  std::ostringstream out;
  bool any = false;
  for (const auto& mt : table.methods) {
    for (const auto& r : mt.rows) {
      any = any || (r.concentration > 0 && r.concentration <= 0.25 + 1e-9 && std::isfinite(r.einstein_mu_r));
    }
  }
  if (!any) return "";
  out << "\ndilute limit: mu_r against 1 + 2 c_eff <w> (2D Einstein, [mu] = 2, at the runs' disc distribution across\n"
         "the channel; <w> = 1 for discs spread evenly; O(c^2) terms not included, so only the smallest c test it;\n"
         "z = diff / sqrt(stderr(mu_r)^2 + (2 c_eff stderr(<w>))^2))\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-6s %6s %7s %9s %9s %8s %7s %10s %9s %7s\n", "method", "c", "c_eff", "mu_r",
                "stderr", "<w>", "stderr", "einstein", "diff", "z");
  out << line;
  for (const auto& mt : table.methods) {
    for (const auto& r : mt.rows) {
      if (!(r.concentration > 0 && r.concentration <= 0.25 + 1e-9) || !std::isfinite(r.einstein_mu_r)) continue;
      const double diff = r.mu_r - r.einstein_mu_r;
      // z against both errors: mu_r's and the limit's through <w> (c_eff's is far smaller)
      const double limit_err = 2.0 * r.effective_concentration * r.shear_weight_stderr;
      const double err = std::hypot(r.mu_r_stderr, std::isfinite(limit_err) ? limit_err : 0.0);
      std::snprintf(line, sizeof line, "  %-6s %6.3f %7.4f %9.4g %9.3g %8.4f %7.2g %10.4g %+9.3g %+7.2g\n",
                    mt.method.c_str(), r.concentration, r.effective_concentration, r.mu_r, r.mu_r_stderr,
                    r.shear_weight, r.shear_weight_stderr, r.einstein_mu_r, diff,
                    err > 0 ? diff / err : std::numeric_limits<double>::quiet_NaN());
      out << line;
    }
  }
  return out.str();
}

std::string table_report(const CampaignScene& scene, const CampaignTable& table) {
  std::ostringstream out;
  out << "campaign " << scene.name << ": " << table.runs_finished << " of " << table.runs_planned << " runs finished";
  if (table.runs_failed) out << ", " << table.runs_failed << " failed";
  out << "; " << g(table.cpu_seconds / 3600.0, 4) << " CPU-hours\n";
  for (const auto& mt : table.methods) {
    out << "\n" << mt.method << ": mu0 = " << g(mt.mu0) << " +- " << g(mt.mu0_stderr, 3) << " (model units, N = "
        << scene.fluid_particles << ")\n";
    if (!mt.mu0_from.empty()) {
      out << "  mu0 from " << mt.mu0_from << ": the c = 0 row is campaign " << mt.mu0_from
          << "'s c = 0 runs (mu0_from; not run here; its mu0 errors are shared with " << mt.mu0_from << ")\n";
    }
    if (!mt.mu0_problem.empty()) out << "  " << mt.mu0_problem << ": mu_r is NaN until it is\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %6s %3s %11s %9s %9s %9s %9s %9s %9s %9s\n", "c", "n", "mu_s", "std",
                  "stderr", "within", "placement", "mu_r", "std", "stderr");
    out << line;
    for (const auto& r : mt.rows) {
      std::snprintf(line, sizeof line, "  %6.3f %3zu %11.5g %9.3g %9.3g %9.3g %9.3g %9.4g %9.3g %9.3g\n",
                    r.concentration, r.mu_s.count, r.mu_s.mean, r.mu_s.standard_deviation, r.mu_s.standard_error,
                    r.mu_s.within_run_error, r.mu_s.placement_spread, r.mu_r, r.mu_r_std, r.mu_r_stderr);
      out << line;
    }
  }
  for (const auto& set : table.fit_sets) {
    out << "\nfits to " << set.name << ":\n";
    if (!set.fits.empty()) {
      closure::FitOptions o;
      o.dimension = closure::Dimension::two;
      o.bootstrap_samples = scene.fit.bootstrap_samples;
      o.scale_errors = scene.fit.scale_errors;
      o.seed = scene.fit.seed;
      o.criterion = closure::criterion_from_string(set.fits.front().statistics.criterion);
      out << closure::fit_report(set.fits, set.data, o);
    }
    if (!set.problem.empty()) out << "  note: " << set.problem << "\n";
    for (const auto& fit : set.fits) {
      const auto& st = fit.statistics;
      out << "  " << fit.model() << " systematic:";
      for (std::size_t j = 0; j < st.parameter_names.size() && j < st.parameter_systematic.size(); ++j) {
        out << " " << st.parameter_names[j] << " " << g(st.parameter_values[j], 4) << " +- "
            << g(st.parameter_stderr[j], 2) << " (stat) +- " << g(st.parameter_systematic[j], 2) << " (syst)";
      }
      out << "\n";
    }
  }
  out << dilute_report(table);
  out << budget_report(table);
  return out.str();
}

}  // namespace suspension::campaign
