// The error-against-run-time report (report.hpp) on stored result files.
#include <suspension/channel/report.hpp>
#include <suspension/common/error.hpp>
#include <suspension/common/hdf5.hpp>
#include <suspension/common/plot.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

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

ErrorVsTimeEntry read_entry(const std::filesystem::path& path) {
  auto f = h5::File::open_read(path);
  if (!f.has_attribute("/", "format") || f.attribute_string("/", "format") != result_format) {
    throw Error(path.string() + " is not a result file of 'suspension run'");
  }
  ErrorVsTimeEntry e;
  e.file = path;
  e.method = f.attribute_string("/parameters/driver", "method");
  e.fluid_particles = f.attribute_int("/parameters/channel", "fluid_particles");
  e.discs = f.attribute_int("/parameters/channel", "discs");
  const std::string method_group = "/parameters/" + e.method;
  if (f.exists(method_group) && f.has_attribute(method_group, "concentration")) {
    e.concentration = f.attribute_double(method_group, "concentration");
  }
  const auto series = Series::read(f, "/series");
  const auto start = static_cast<std::size_t>(f.attribute_int("/profile", "first_sample"));
  e.steady_start_time = f.read_scalar("/result/steady_start_time");
  e.steady_start_wall = f.read_scalar("/result/steady_start_wall_time");
  e.relaxation_time = f.read_scalar("/result/relaxation_time");
  e.viscosity = f.read_scalar("/result/viscosity");
  const std::size_t n = series.size();
  if (start >= n || n - start < 64) {
    throw Error(path.string() + ": the steady window has " + std::to_string(start < n ? n - start : 0) +
                " samples; the report needs at least 64");
  }
  const std::span<const double> steady(series.v_av.data() + start, n - start);
  const double sample_time = series.time[start + 1] - series.time[start];
  e.steady_wall_seconds = series.wall_time.back() - series.wall_time[start];
  e.wall_seconds_per_sample = e.steady_wall_seconds / static_cast<double>(n - start - 1);
  if (!(e.wall_seconds_per_sample > 0)) throw Error(path.string() + ": the series has no wall time");
  static constexpr double fractions[] = {1.0 / 32, 1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 1.0};
  e.table = analysis::error_against_run_time(steady, sample_time, e.wall_seconds_per_sample, fractions);
  e.mean_velocity = e.table.rows.empty() ? nan : e.table.rows.back().estimate.mean;
  return e;
}

// The fitted law for the relative error: err_rel(t) = (A / |v|) t^-p.
double relative_error_at(const ErrorVsTimeEntry& e, double wall_seconds) {
  if (e.table.fit.points < 2 || !(std::abs(e.mean_velocity) > 0)) return nan;
  return e.table.fit.prefactor / std::abs(e.mean_velocity) * std::pow(wall_seconds, -e.table.fit.exponent);
}

double wall_for_relative_error(const ErrorVsTimeEntry& e, double target) {
  if (e.table.fit.points < 2 || !(e.table.fit.exponent > 0)) return nan;
  return e.table.fit.time_for_error(target * std::abs(e.mean_velocity));
}

}  // namespace

ErrorVsTimeReport error_vs_time(const std::vector<std::filesystem::path>& results, double target_error) {
  if (results.empty()) throw Error("error-vs-time: no result files given");
  ErrorVsTimeReport report;
  report.target_error = target_error;
  for (const auto& path : results) report.entries.push_back(read_entry(path));
  report.common_wall_seconds = std::numeric_limits<double>::infinity();
  for (const auto& e : report.entries) report.common_wall_seconds = std::min(report.common_wall_seconds, e.steady_wall_seconds);
  for (auto& e : report.entries) {
    e.error_at_common_time = relative_error_at(e, report.common_wall_seconds);
    e.wall_for_target = wall_for_relative_error(e, target_error);
  }
  return report;
}

std::string format_table(const ErrorVsTimeReport& r) {
  std::string s = "Relative standard error of mu_s (eq. 5) against wall-clock seconds after the steady state\n";
  for (const auto& e : r.entries) {
    s += "\n" + e.file.string() + ": " + e.method + ", N = " + std::to_string(e.fluid_particles) + " fluid particles, " +
         std::to_string(e.discs) + " discs" + (e.concentration >= 0 ? ", c = " + fmt("%.3g", e.concentration) : "") +
         "\n  steady from t = " + fmt("%.5g", e.steady_start_time) + " (" + fmt("%.1f", e.steady_start_wall) +
         " wall s), relaxation time " + fmt("%.4g", e.relaxation_time) + "; mu_s = " + fmt("%.6g", e.viscosity) + "\n";
    s += "   samples   model time   wall s     rel. error   +-         reliable\n";
    for (const auto& row : e.table.rows) {
      char line[160];
      std::snprintf(line, sizeof line, "  %8zu  %11.5g  %9.4g  %10.4g  %10.3g  %s\n", row.samples, row.simulated_time,
                    row.wall_seconds, row.relative_error,
                    row.estimate.standard_error_uncertainty / std::abs(row.estimate.mean),
                    row.estimate.reliable ? "yes" : "no");
      s += line;
    }
    if (e.table.fit.points >= 2) {
      s += "  fit: rel. error = " + fmt("%.4g", e.table.fit.prefactor / std::abs(e.mean_velocity)) + " (wall s)^-" +
           fmt("%.3f", e.table.fit.exponent) + " +- " + fmt("%.3f", e.table.fit.exponent_stderr) + "; " +
           fmt("%.3g", 100 * r.target_error) + "% needs " + fmt("%.4g", e.wall_for_target) + " wall s\n";
    }
  }
  s += "\nAgainst N, at the common wall time " + fmt("%.4g", r.common_wall_seconds) + " s after steady state:\n";
  s += "  N         discs  rel. error   wall s for " + fmt("%.3g", 100 * r.target_error) + "%   relaxation (wall s)\n";
  auto entries = r.entries;
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.fluid_particles < b.fluid_particles; });
  for (const auto& e : entries) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-9lld %-6lld %-12.4g %-17.4g %.4g\n", static_cast<long long>(e.fluid_particles),
                  static_cast<long long>(e.discs), e.error_at_common_time, e.wall_for_target, e.steady_start_wall);
    s += line;
  }
  return s;
}

std::string format_csv(const ErrorVsTimeReport& r) {
  std::string s =
      "file,method,fluid_particles,discs,concentration,steady_start_time,steady_start_wall_s,relaxation_time,"
      "samples,model_time,wall_s,relative_error,relative_error_uncertainty,reliable,fit_exponent,"
      "fit_relative_prefactor,error_at_common_wall_s,common_wall_s,wall_s_for_target,target_error\n";
  for (const auto& e : r.entries) {
    for (const auto& row : e.table.rows) {
      char line[512];
      std::snprintf(line, sizeof line,
                    "%s,%s,%lld,%lld,%.6g,%.9g,%.6g,%.6g,%zu,%.9g,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                    e.file.string().c_str(), e.method.c_str(), static_cast<long long>(e.fluid_particles),
                    static_cast<long long>(e.discs), e.concentration, e.steady_start_time, e.steady_start_wall,
                    e.relaxation_time, row.samples, row.simulated_time, row.wall_seconds, row.relative_error,
                    row.estimate.standard_error_uncertainty / std::abs(row.estimate.mean), row.estimate.reliable ? 1 : 0,
                    e.table.fit.exponent, e.table.fit.prefactor / std::abs(e.mean_velocity), e.error_at_common_time,
                    r.common_wall_seconds, e.wall_for_target, r.target_error);
      s += line;
    }
  }
  return s;
}

void plot_report(const ErrorVsTimeReport& r, const std::filesystem::path& png) {
  plot::Figure t;
  t.title = "relative standard error of mu_s against run time after steady state";
  t.x_label = "wall-clock seconds after steady state";
  t.y_label = "stderr(mu_s) / mu_s";
  t.log_x = t.log_y = true;
  for (const auto& e : r.entries) {
    const std::string name = e.method + " N=" + std::to_string(e.fluid_particles) +
                             (e.concentration >= 0 ? " c=" + fmt("%.3g", e.concentration) : "");
    plot::Series points{name, {}, {}, {}, "yerrorbars", "pt 7 ps 0.8"};
    for (const auto& row : e.table.rows) {
      points.x.push_back(row.wall_seconds);
      points.y.push_back(row.relative_error);
      points.y_error.push_back(row.estimate.standard_error_uncertainty / std::abs(row.estimate.mean));
    }
    t.series.push_back(points);
    if (e.table.fit.points >= 2 && !e.table.rows.empty()) {
      plot::Series law{name + " fit t^-" + fmt("%.2f", e.table.fit.exponent), {}, {}, {}, "lines", "dt 2"};
      const double t0 = e.table.rows.front().wall_seconds, t1 = e.table.rows.back().wall_seconds;
      for (int k = 0; k <= 20; ++k) {
        const double w = t0 * std::pow(t1 / t0, k / 20.0);
        law.x.push_back(w);
        law.y.push_back(relative_error_at(e, w));
      }
      t.series.push_back(law);
    }
  }
  plot::Figure n;
  n.title = "error after " + fmt("%.3g", r.common_wall_seconds) + " wall s of steady averaging, against N";
  n.x_label = "N (fluid particles)";
  n.y_label = "stderr(mu_s) / mu_s";
  n.log_x = n.log_y = true;
  plot::Series against{"runs", {}, {}, {}, "points", "pt 7 ps 1.2"};
  for (const auto& e : r.entries) {
    if (!std::isfinite(e.error_at_common_time)) continue;
    against.x.push_back(static_cast<double>(e.fluid_particles));
    against.y.push_back(e.error_at_common_time);
  }
  n.series.push_back(against);
  plot::to_png(std::vector<plot::Figure>{t, n}, 2, 1, png);
}

}  // namespace suspension::channel
