// The error-against-run-time report (report.hpp) on stored result files.
#include <suspension/analysis/autocorrelation.hpp>
#include <suspension/analysis/blocking.hpp>
#include <suspension/run/report.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <span>
#include <tuple>

#include "result_file.hpp"
#include "series.hpp"

namespace suspension::channel {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// " t^-0.50" for a falling law, " t^+0.25" for a rising one (no double sign).
std::string power_text(double exponent) {
  return exponent >= 0 ? "^-" + fmt("%.3f", exponent) : "^+" + fmt("%.3f", -exponent);
}

double mean_of(std::span<const double> x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

// Standard deviation (1/(B-1)) of the means of the `blocks` disjoint blocks of length w of
// x (the tail beyond blocks * w dropped): the standard error of one w-sample mean.
double block_mean_scatter(std::span<const double> x, std::size_t blocks, std::size_t w) {
  std::vector<double> means(blocks);
  for (std::size_t b = 0; b < blocks; ++b) means[b] = mean_of(x.subspan(b * w, w));
  const double m = mean_of(means);
  double s = 0;
  for (double v : means) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(blocks - 1));
}

double attribute_or(const h5::File& f, const std::string& object, const std::string& name, double fallback) {
  return f.exists(object) && f.has_attribute(object, name) ? f.attribute_double(object, name) : fallback;
}

ErrorVsTimeEntry read_entry(const std::filesystem::path& path, const ErrorVsTimeOptions& o) {
  auto f = h5::File::open_read(path);
  if (!f.has_attribute("/", "format") || f.attribute_string("/", "format") != result_format) {
    throw Error(path.string() + " is not a result file of 'suspension run'");
  }
  ErrorVsTimeEntry e;
  e.file = path;
  e.method = f.attribute_string("/parameters/driver", "method");
  e.fluid_particles = f.attribute_int("/parameters/channel", "fluid_particles");
  e.discs = f.attribute_int("/parameters/channel", "discs");
  e.commit = f.has_attribute("/", "commit") ? f.attribute_string("/", "commit") : "unknown";
  const std::string method_group = "/parameters/" + e.method;
  e.scene_particles = e.fluid_particles;
  if (f.exists(method_group)) {
    if (f.has_attribute(method_group, "concentration")) e.concentration = f.attribute_double(method_group, "concentration");
    if (f.has_attribute(method_group, "fluid_particles")) e.scene_particles = f.attribute_int(method_group, "fluid_particles");
    if (f.has_attribute(method_group, "reference_particles")) {
      e.reference_particles = std::llround(f.attribute_double(method_group, "reference_particles"));
    }
  }
  const auto series = Series::read(f, "/series");
  const auto start = static_cast<std::size_t>(f.attribute_int("/profile", "first_sample"));
  e.steady_start_time = f.read_scalar("/result/steady_start_time");
  e.steady_start_wall = f.read_scalar("/result/steady_start_wall_time");
  e.relaxation_time = f.read_scalar("/result/relaxation_time");
  e.relaxation_fit_valid = f.has_attribute("/result", "relaxation_fit_valid") &&
                           f.attribute_int("/result", "relaxation_fit_valid") != 0;
  e.viscosity = f.read_scalar("/result/viscosity");
  e.viscosity_stderr_file = f.read_scalar("/result/viscosity_stderr");
  e.temperature = f.exists("/result/temperature") ? f.read_scalar("/result/temperature") : nan;
  // T0 of PD's thermostat: thermostat_temperature (in f a) times f a at this N.
  const double t_ratio = attribute_or(f, method_group, "thermostat_temperature", nan);
  const double force = attribute_or(f, method_group, "force", nan), distance = attribute_or(f, method_group, "distance", nan);
  const bool thermostat = attribute_or(f, method_group, "thermostat", 0) > 0;  // int attribute read as double
  e.temperature_ratio = thermostat ? e.temperature / (t_ratio * force * distance) : nan;

  const std::size_t n = series.size();
  if (start >= n || n - start < 64) {
    throw Error(path.string() + ": the steady window has " + std::to_string(start < n ? n - start : 0) +
                " samples; the report needs at least 64");
  }
  const std::span<const double> steady(series.v_av.data() + start, n - start);
  e.steady_samples = steady.size();
  e.sample_interval = series.time[start + 1] - series.time[start];
  e.sample_steps = series.step[start + 1] - series.step[start];
  e.steady_model_time = e.sample_interval * static_cast<double>(e.steady_samples);
  e.steady_wall_seconds = series.wall_time.back() - series.wall_time[start];
  if (!(e.steady_wall_seconds > 0)) throw Error(path.string() + ": the series has no wall time");
  const double steady_cpu = series.cpu_time.back() - series.cpu_time[start];
  if (std::isfinite(steady_cpu) && steady_cpu > 0) {
    e.time_basis = "cpu";
    e.steady_seconds = steady_cpu;
    e.steady_start_seconds = series.cpu_time[start] - series.cpu_time.front();
    e.cpu_per_wall = steady_cpu / e.steady_wall_seconds;
  } else {
    e.time_basis = "wall";
    e.steady_seconds = e.steady_wall_seconds;
    e.steady_start_seconds = e.steady_start_wall;
    e.cpu_per_wall = nan;
  }
  e.seconds_per_sample = e.steady_seconds / static_cast<double>(e.steady_samples - 1);

  // The whole window: mean, variance, tau_int (the larger of Sokal and blocking).
  const auto sokal = analysis::autocorrelation_analysis(steady);
  const auto blocking = analysis::blocking_analysis(steady);
  e.mean_velocity = sokal.estimate.mean;
  e.variance = sokal.estimate.variance;
  e.tau_int_sokal = sokal.estimate.tau_int;
  e.tau_int_sokal_uncertainty = sokal.tau_int_uncertainty;
  e.tau_int_blocking = blocking.estimate.tau_int;
  e.tau_int = std::max(e.tau_int_sokal, e.tau_int_blocking);
  const double mean_abs = std::abs(e.mean_velocity);
  if (!(mean_abs > 0)) throw Error(path.string() + ": the steady mean of v_av is 0; no relative error");
  const double sigma = std::sqrt(e.variance);
  auto model_error = [&](double w) { return std::sqrt(2 * e.tau_int * e.variance / w) / mean_abs; };

  // k = 0: the whole window; its error's uncertainty from the uncertainty of tau_int
  // (relative error of se = half that of tau), or of the blocking plateau if that was used.
  {
    ErrorVsTimeRow row;
    row.blocks = 1;
    row.samples = e.steady_samples;
    row.effective_samples = static_cast<double>(row.samples) / (2 * e.tau_int);
    row.model_relative_error = model_error(static_cast<double>(row.samples));
    row.relative_error = row.model_relative_error;
    const double rel = e.tau_int_sokal >= e.tau_int_blocking
                           ? 0.5 * e.tau_int_sokal_uncertainty / e.tau_int_sokal
                           : blocking.estimate.standard_error_uncertainty / blocking.estimate.standard_error;
    row.relative_error_uncertainty = row.relative_error * rel;
    row.reliable = static_cast<double>(row.samples) >= o.min_length_in_tau * e.tau_int;
    e.rows.push_back(row);
  }
  // k >= 1: w = n / 2^k, measured by the scatter of the 2^k block means.
  for (std::size_t blocks = 2; blocks <= e.steady_samples / 2; blocks *= 2) {
    ErrorVsTimeRow row;
    row.blocks = blocks;
    row.samples = e.steady_samples / blocks;
    const double w = static_cast<double>(row.samples);
    row.effective_samples = w / (2 * e.tau_int);
    row.model_relative_error = model_error(w);
    row.relative_error = sigma > 0 ? block_mean_scatter(steady, blocks, row.samples) / mean_abs : 0.0;
    row.relative_error_uncertainty = row.relative_error / std::sqrt(2.0 * static_cast<double>(blocks - 1));
    // Only with a trusted tau_int (the whole window reliable) can a window be judged long.
    row.reliable = e.rows.front().reliable && row.effective_samples >= o.min_effective_samples && blocks >= o.min_blocks;
    e.rows.push_back(row);
  }
  for (auto& row : e.rows) {
    const double w = static_cast<double>(row.samples);
    row.model_time = w * e.sample_interval;
    row.seconds = w * e.seconds_per_sample;
    row.wall_seconds = w * e.steady_wall_seconds / static_cast<double>(e.steady_samples - 1);
  }
  e.relative_error = e.rows.front().relative_error;
  return e;
}

// Weighted least squares of log err on log t over the reliable windows.
void fit_reliable(ErrorVsTimeEntry& e) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t points = 0;
  std::vector<std::array<double, 3>> used;
  for (const auto& row : e.rows) {
    if (!row.reliable || !(row.relative_error > 0) || !(row.relative_error_uncertainty > 0) || !(row.seconds > 0)) continue;
    const double s = row.relative_error_uncertainty / row.relative_error, w = 1 / (s * s);
    const double x = std::log(row.seconds), y = std::log(row.relative_error);
    sw += w, sx += w * x, sy += w * y, sxx += w * x * x, sxy += w * x * y;
    used.push_back({x, y, s});
    ++points;
  }
  e.fit = {};
  e.fit.points = points;
  const double det = sw * sxx - sx * sx;
  if (points < 2 || !(det > 0)) {
    e.fit.points = std::min<std::size_t>(points, 1);
    return;
  }
  const double slope = (sw * sxy - sx * sy) / det, intercept = (sxx * sy - sx * sxy) / det;
  e.fit.exponent = -slope;
  e.fit.exponent_stderr = std::sqrt(sw / det);
  e.fit.prefactor = std::exp(intercept);
  double chi2 = 0;
  for (const auto& [x, y, s] : used) chi2 += std::pow((y - intercept - slope * x) / s, 2);
  e.fit.reduced_chi_squared = points > 2 ? chi2 / static_cast<double>(points - 2) : nan;
}

// Files without CPU times: CPU seconds from the CPU cost per (scene-N particle) step of a
// file of the same method that records them (nearest concentration, then nearest N).
void estimate_missing_cpu(std::vector<ErrorVsTimeEntry>& entries) {
  for (auto& e : entries) {
    if (e.time_basis != "wall") continue;
    const ErrorVsTimeEntry* best = nullptr;
    auto distance = [&](const ErrorVsTimeEntry& o) {
      return std::make_pair(std::abs(o.concentration - e.concentration),
                            std::abs(std::log(static_cast<double>(o.scene_particles) / static_cast<double>(e.scene_particles))));
    };
    for (const auto& o : entries) {
      if (o.time_basis != "cpu" || o.method != e.method) continue;
      if (!best || distance(o) < distance(*best)) best = &o;
    }
    if (!best) continue;
    const double per_particle_step = best->seconds_per_sample / (static_cast<double>(best->sample_steps) *
                                                                 static_cast<double>(best->scene_particles));
    const double factor = per_particle_step * static_cast<double>(e.sample_steps) *
                          static_cast<double>(e.scene_particles) / (e.steady_seconds / static_cast<double>(e.steady_samples - 1));
    e.time_basis = "cpu estimated: " + fmt("%.3g", 1e9 * per_particle_step) + " ns per particle-step of " +
                   best->file.filename().string() + " (wall s x " + fmt("%.3g", factor) + ")";
    e.steady_seconds *= factor;
    e.seconds_per_sample *= factor;
    e.steady_start_seconds *= factor;
    for (auto& row : e.rows) row.seconds *= factor;
  }
}

void make_groups(ErrorVsTimeReport& r) {
  std::map<std::tuple<std::string, long long, std::int64_t>, std::vector<std::size_t>> by_key;
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    const auto& e = r.entries[i];
    by_key[{e.method, std::llround(e.concentration * 1e6), e.scene_particles}].push_back(i);
  }
  for (const auto& [key, members] : by_key) {
    ErrorVsTimeGroup g;
    const auto& first = r.entries[members.front()];
    g.method = first.method;
    g.concentration = first.concentration;
    g.scene_particles = first.scene_particles;
    g.reference_particles = first.reference_particles;
    g.members = members;
    const double k = static_cast<double>(members.size());
    double internal = 0, t_ratio = 0;
    for (std::size_t i : members) {
      const auto& e = r.entries[i];
      g.discs += static_cast<double>(e.discs) / k;
      g.viscosity += e.viscosity / k;
      internal += std::pow(e.relative_error * e.viscosity, 2);
      t_ratio += e.temperature_ratio / k;
      g.error_at_common_time += e.error_at_common_time / k;
      g.seconds_for_target += e.seconds_for_target / k;
      g.relaxation_time += e.relaxation_time / k;
      g.relaxation_fits_valid = g.relaxation_fits_valid && e.relaxation_fit_valid;
      g.steady_start_time += e.steady_start_time / k;
      g.steady_start_seconds += e.steady_start_seconds / k;
      g.tau_int_model_time += e.tau_int * e.sample_interval / k;
      g.all_reliable = g.all_reliable && e.rows.front().reliable;
    }
    g.viscosity_internal_error = std::sqrt(internal) / k;
    g.viscosity_scatter_error = nan;
    if (members.size() >= 2) {
      double s = 0;
      for (std::size_t i : members) s += std::pow(r.entries[i].viscosity - g.viscosity, 2);
      g.viscosity_scatter_error = std::sqrt(s / (k - 1) / k);
    }
    g.viscosity_error = std::isfinite(g.viscosity_scatter_error)
                            ? std::max(g.viscosity_internal_error, g.viscosity_scatter_error)
                            : g.viscosity_internal_error;
    const double scale = std::sqrt(static_cast<double>(g.scene_particles) / static_cast<double>(g.reference_particles));
    g.scaled_viscosity = g.viscosity * scale;
    g.scaled_viscosity_error = g.viscosity_error * scale;
    g.temperature_ratio = t_ratio;
    r.groups.push_back(g);
  }
}

std::string concentration_text(double c) { return c >= 0 ? fmt("%.3g", c) : "-"; }

}  // namespace

ErrorVsTimeReport error_vs_time(const std::vector<std::filesystem::path>& results, const ErrorVsTimeOptions& options) {
  if (results.empty()) throw Error("error-vs-time: no result files given");
  if (!(options.target_error > 0)) throw Error("error-vs-time: the target error must be > 0");
  ErrorVsTimeReport report;
  report.options = options;
  for (const auto& path : results) report.entries.push_back(read_entry(path, options));
  estimate_missing_cpu(report.entries);
  bool any_wall = false;
  for (const auto& e : report.entries) any_wall = any_wall || e.time_basis == "wall";
  report.time_basis = any_wall ? "wall seconds" : "CPU seconds";
  if (any_wall) {
    // One axis for all: a mix of CPU and wall seconds would not compare. Wall seconds
    // for every file (the CPU files' wall clock).
    for (auto& e : report.entries) {
      if (e.time_basis == "wall") continue;
      const double factor = e.steady_wall_seconds / e.steady_seconds;
      e.time_basis = "wall (this file has CPU times, but others of the report do not)";
      e.steady_seconds = e.steady_wall_seconds;
      e.seconds_per_sample *= factor;
      e.steady_start_seconds = e.steady_start_wall;
      for (auto& row : e.rows) row.seconds = row.wall_seconds;
    }
  }
  report.common_seconds = std::numeric_limits<double>::infinity();
  for (auto& e : report.entries) {
    fit_reliable(e);
    report.common_seconds = std::min(report.common_seconds, e.steady_seconds);
  }
  for (auto& e : report.entries) {
    // The t^-1/2 law from the whole window's error (valid for windows >> tau_int).
    e.error_at_common_time = e.relative_error * std::sqrt(e.steady_seconds / report.common_seconds);
    e.seconds_for_target = e.steady_seconds * std::pow(e.relative_error / options.target_error, 2);
  }
  make_groups(report);
  return report;
}

ErrorVsTimeReport error_vs_time(const std::vector<std::filesystem::path>& results, double target_error) {
  ErrorVsTimeOptions options;
  options.target_error = target_error;
  return error_vs_time(results, options);
}

std::string format_table(const ErrorVsTimeReport& r) {
  const auto& o = r.options;
  const std::string unit = r.time_basis == "CPU seconds" ? "CPU s" : "wall s";
  std::string s = "Relative standard error of mu_s (eq. 5) against " + r.time_basis + " of steady-state averaging\n";
  s += "Report by 'suspension report error-vs-time' of commit " + std::string(git_commit) +
       "; each run's commit is in its heading\n";
  s += "Time basis: " + r.time_basis +
       (r.time_basis == "CPU seconds"
            ? " (/series/cpu_time of each run, or estimated where a file says so; the wall clock of runs that share "
              "the CPU overstates their cost, its ratio is the cpu/wall column)\n"
            : " (some files record no CPU time and none of the same method does: the wall clock, which overstates "
              "the cost of runs that shared the CPU)\n");
  s += "Method: tau_int of v_av from the whole steady window (the larger of Sokal's windowed estimate and the "
       "blocking plateau);\n"
       "  a window of w samples (w = n/2^k) is measured by the scatter of the means of the 2^k disjoint w-windows "
       "of the steady series\n"
       "  (+- its uncertainty), beside the model sqrt(2 tau_int var/w)/|v_av|; k = 0 is the whole window (model "
       "value).\n"
       "  reliable: w/(2 tau_int) >= " +
       fmt("%g", o.min_effective_samples) + " independent samples (w >= " + fmt("%g", 2 * o.min_effective_samples) +
       " tau_int, where err ~ t^-1/2 holds within ~11%) and >= " + std::to_string(o.min_blocks) +
       " windows, and only when tau_int itself is (whole window: n >= " + fmt("%g", o.min_length_in_tau) +
       " tau_int; else every window is 'no' and the errors are lower bounds). The power law is fitted to the "
       "reliable windows only.\n";
  for (const auto& e : r.entries) {
    s += "\n" + e.file.string() + " (commit " + e.commit + "): " + e.method + ", N = " +
         std::to_string(e.scene_particles) + " (" + std::to_string(e.fluid_particles) + " fluid particles beside " +
         std::to_string(e.discs) + " discs), c = " + concentration_text(e.concentration) + "\n";
    s += "  time: " + e.time_basis + (std::isfinite(e.cpu_per_wall) ? ", cpu/wall = " + fmt("%.3f", e.cpu_per_wall) : "") +
         "\n";
    s += "  relaxation: steady from t = " + fmt("%.5g", e.steady_start_time) + " (" + fmt("%.4g", e.steady_start_seconds) +
         " " + unit + ", " + fmt("%.4g", e.steady_start_wall) + " wall s), relaxation time " +
         fmt("%.4g", e.relaxation_time) + " (model time; exponential fit " +
         (e.relaxation_fit_valid ? "valid" : "NOT valid") + ")\n";
    s += "  steady window: " + std::to_string(e.steady_samples) + " samples = " + fmt("%.5g", e.steady_model_time) +
         " model time = " + fmt("%.4g", e.steady_seconds) + " " + unit + "; tau_int = " + fmt("%.4g", e.tau_int) +
         " samples = " + fmt("%.4g", e.tau_int * e.sample_interval) + " model time (Sokal " +
         fmt("%.4g", e.tau_int_sokal) + " +- " + fmt("%.2g", e.tau_int_sokal_uncertainty) + ", blocking " +
         fmt("%.4g", e.tau_int_blocking) + "); n/tau_int = " + fmt("%.3g", static_cast<double>(e.steady_samples) / e.tau_int) +
         "\n";
    s += "  mu_s = " + fmt("%.6g", e.viscosity) + " +- " + fmt("%.3g", e.relative_error * e.viscosity) +
         " (this report; the run's own: +- " + fmt("%.3g", e.viscosity_stderr_file) + ")" +
         (std::isfinite(e.temperature_ratio) ? ", T/T0 = " + fmt("%.4f", e.temperature_ratio) : "") + "\n";
    s += "   windows  samples   model time   " + std::string(unit == "CPU s" ? " CPU s  " : " wall s ") +
         "  w/(2tau)   rel. error   +-          model       reliable\n";
    for (const auto& row : e.rows) {
      char line[200];
      std::snprintf(line, sizeof line, "  %7zu  %8zu  %11.5g  %9.4g  %9.3g  %10.4g  %10.3g  %10.4g   %s\n", row.blocks,
                    row.samples, row.model_time, row.seconds, row.effective_samples, row.relative_error,
                    row.relative_error_uncertainty, row.model_relative_error, row.reliable ? "yes" : "no");
      s += line;
    }
    if (e.fit.points >= 2) {
      s += "  fit on the " + std::to_string(e.fit.points) + " reliable windows: rel. error = " +
           fmt("%.4g", e.fit.prefactor) + " (" + unit + ")" + power_text(e.fit.exponent) + " +- " +
           fmt("%.3f", e.fit.exponent_stderr) + " (expected ^-0.5; chi2/dof " + fmt("%.2g", e.fit.reduced_chi_squared) +
           "; the windows share data: the +- is indicative)\n";
    } else {
      s += "  no fit: " + std::to_string(e.fit.points) + " reliable window(s); " +
           (e.rows.front().reliable ? "too few windows are >= 5 tau_int long with >= 4 of them\n"
                                    : "the steady window is shorter than " + fmt("%g", o.min_length_in_tau) +
                                          " tau_int, so tau_int (and every error here) is uncertain, typically "
                                          "underestimated\n");
    }
    s += "  " + fmt("%.3g", 100 * o.target_error) + "% needs " + fmt("%.4g", e.seconds_for_target) + " " + unit +
         " of steady averaging (whole-window error and the t^-1/2 law" +
         (e.rows.front().reliable ? ")\n" : "; the whole-window error is not reliable: a lower bound)\n");
  }
  s += "\nAgainst N (N = the scene's fluid_particles; N0 = " + std::to_string(r.groups.empty() ? 40000 : r.groups[0].reference_particles) +
       "; eq. 8 makes mu sqrt(N/N0) independent of N). Error after the common " + fmt("%.4g", r.common_seconds) + " " +
       unit + " of steady averaging, and the " + unit + " a " + fmt("%.3g", 100 * o.target_error) +
       "% error needs (per run, from the whole-window error and the t^-1/2 law):\n";
  s += "  method c      N       runs discs  mu_s        +-         mu_s*sqrt(N/N0) +-       T/T0     rel.err@common "
       "" + unit + " for target tau_int  steady from (t, " + unit + ")  relax. fit  reliable\n";
  for (const auto& g : r.groups) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "  %-6s %-6s %-7lld %-4zu %-6.1f %-11.5g %-10.3g %-15.5g %-8.3g %-8s %-14.4g %-13.4g %-8.4g %-8.4g "
                  "%-11.4g %-10s %s\n",
                  g.method.c_str(), concentration_text(g.concentration).c_str(),
                  static_cast<long long>(g.scene_particles), g.members.size(), g.discs, g.viscosity,
                  g.viscosity_error, g.scaled_viscosity, g.scaled_viscosity_error,
                  std::isfinite(g.temperature_ratio) ? fmt("%.4f", g.temperature_ratio).c_str() : "-",
                  g.error_at_common_time, g.seconds_for_target, g.tau_int_model_time, g.steady_start_time,
                  g.steady_start_seconds,
                  (fmt("%.4g", g.relaxation_time) + (g.relaxation_fits_valid ? "" : "*")).c_str(),
                  g.all_reliable ? "yes" : "no");
    s += line;
  }
  s += "  (mu_s +-: the larger of the runs' combined error and the scatter of the realizations; tau_int, the steady "
       "start t and the relaxation time of the exponential fit in model time, * = a fit the driver marked not valid; "
       "reliable: every run's whole window n >= " + fmt("%g", o.min_length_in_tau) + " tau_int)\n";
  return s;
}

std::string format_csv(const ErrorVsTimeReport& r) {
  std::string s =
      "file,commit,method,scene_particles,fluid_particles,discs,concentration,time_basis,cpu_per_wall,"
      "steady_start_time,steady_start_seconds,steady_start_wall_s,relaxation_time,relaxation_fit_valid,tau_int_samples,tau_int_model_time,"
      "steady_samples,viscosity,viscosity_stderr,temperature_ratio,windows,samples,model_time,seconds,wall_s,"
      "effective_samples,relative_error,relative_error_uncertainty,model_relative_error,reliable,fit_exponent,"
      "fit_exponent_stderr,fit_points,error_at_common_seconds,common_seconds,seconds_for_target,target_error\n";
  auto basis = [](const std::string& b) {  // no commas in a CSV field
    std::string out = b;
    std::replace(out.begin(), out.end(), ',', ';');
    return out;
  };
  for (const auto& e : r.entries) {
    for (const auto& row : e.rows) {
      char line[1024];
      std::snprintf(line, sizeof line,
                    "%s,%s,%s,%lld,%lld,%lld,%.6g,%s,%.6g,%.9g,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%zu,%.9g,%.6g,%.6g,%zu,%zu,%.9g,"
                    "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%zu,%.6g,%.6g,%.6g,%.6g\n",
                    e.file.string().c_str(), e.commit.c_str(), e.method.c_str(),
                    static_cast<long long>(e.scene_particles), static_cast<long long>(e.fluid_particles),
                    static_cast<long long>(e.discs), e.concentration, basis(e.time_basis).c_str(), e.cpu_per_wall,
                    e.steady_start_time, e.steady_start_seconds, e.steady_start_wall, e.relaxation_time,
                    e.relaxation_fit_valid ? 1 : 0, e.tau_int,
                    e.tau_int * e.sample_interval, e.steady_samples, e.viscosity, e.relative_error * e.viscosity,
                    e.temperature_ratio, row.blocks, row.samples, row.model_time, row.seconds, row.wall_seconds,
                    row.effective_samples, row.relative_error, row.relative_error_uncertainty, row.model_relative_error,
                    row.reliable ? 1 : 0, e.fit.points >= 2 ? e.fit.exponent : nan,
                    e.fit.points >= 2 ? e.fit.exponent_stderr : nan, e.fit.points, e.error_at_common_time,
                    r.common_seconds, e.seconds_for_target, r.options.target_error);
      s += line;
    }
  }
  return s;
}

void plot_report(const ErrorVsTimeReport& r, const std::filesystem::path& png) {
  const std::string unit = r.time_basis == "CPU seconds" ? "CPU s" : "wall s";
  plot::Figure t;
  t.title = "stderr(mu_s)/mu_s against " + unit + " of steady averaging (filled: reliable; lines: fit on reliable)";
  t.x_label = unit + " of steady averaging";
  t.y_label = "stderr(mu_s) / mu_s";
  t.log_x = t.log_y = true;
  t.width = 1100;
  t.extra_commands = "set key outside right top font ',8'";
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    const auto& e = r.entries[i];
    const std::string name = e.method + " N=" + std::to_string(e.scene_particles) + " c=" + concentration_text(e.concentration);
    const std::string colour = " lc " + std::to_string(i + 1);
    plot::Series good{name, {}, {}, {}, "yerrorbars", "pt 7 ps 0.8" + colour};
    plot::Series bad{"", {}, {}, {}, "points", "pt 6 ps 0.8" + colour};
    for (const auto& row : e.rows) {
      if (!(row.relative_error > 0)) continue;
      auto& target = row.reliable ? good : bad;
      target.x.push_back(row.seconds);
      target.y.push_back(row.relative_error);
      if (row.reliable) target.y_error.push_back(row.relative_error_uncertainty);
    }
    if (!good.x.empty()) t.series.push_back(good);
    if (!bad.x.empty()) {
      if (good.x.empty()) bad.title = name + " (none reliable)";
      t.series.push_back(bad);
    }
    if (e.fit.points >= 2) {
      plot::Series law{"", {}, {}, {}, "lines", "dt 2" + colour};
      double t0 = std::numeric_limits<double>::infinity(), t1 = 0;
      for (const auto& row : e.rows) {
        if (row.reliable) t0 = std::min(t0, row.seconds), t1 = std::max(t1, row.seconds);
      }
      for (int k = 0; k <= 20; ++k) {
        const double w = t0 * std::pow(t1 / t0, k / 20.0);
        law.x.push_back(w);
        law.y.push_back(e.fit.prefactor * std::pow(w, -e.fit.exponent));
      }
      t.series.push_back(law);
    }
  }
  plot::Figure n;
  n.title = "error after " + fmt("%.3g", r.common_seconds) + " " + unit + " of steady averaging, against N";
  n.x_label = "N (scene fluid particles)";
  n.y_label = "stderr(mu_s) / mu_s";
  n.log_x = n.log_y = true;
  plot::Figure m;
  m.title = "mu_s sqrt(N/N0) against N (eq. 8: independent of N)";
  m.x_label = "N (scene fluid particles)";
  m.y_label = "mu_s sqrt(N/N0)";
  m.log_x = true;
  bool several_n = false;
  std::map<std::pair<std::string, long long>, std::pair<plot::Series, plot::Series>> by_series;
  for (const auto& g : r.groups) {
    auto& [err, mu] = by_series[{g.method, std::llround(g.concentration * 1e6)}];
    const std::string name = g.method + " c=" + concentration_text(g.concentration);
    err.title = mu.title = name;
    err.style = "linespoints";
    err.extra = "pt 7 ps 1.2";
    mu.style = "yerrorlines";
    mu.extra = "pt 7 ps 1.2";
    err.x.push_back(static_cast<double>(g.scene_particles));
    err.y.push_back(g.error_at_common_time);
    mu.x.push_back(static_cast<double>(g.scene_particles));
    mu.y.push_back(g.scaled_viscosity);
    mu.y_error.push_back(g.scaled_viscosity_error);
    several_n = several_n || mu.x.size() > 1;
  }
  for (auto& [key, pair] : by_series) {
    n.series.push_back(pair.first);
    m.series.push_back(pair.second);
  }
  std::vector<plot::Figure> panels{t, n};
  if (several_n) panels.push_back(m);
  plot::to_png(panels, static_cast<int>(panels.size()), 1, png);
}

}  // namespace suspension::channel
