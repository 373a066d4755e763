// Error against run time and the power-law fit (run_time_scaling.hpp).
#include <suspension/analysis/run_time_scaling.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {

double PowerLawFit::time_for_error(double error) const {
  detail::require(error > 0.0 && prefactor > 0.0 && exponent > 0.0, "time_for_error",
                  "need error > 0 and a decreasing fitted law");
  return std::pow(prefactor / error, 1.0 / exponent);
}

PowerLawFit fit_power_law(std::span<const double> t, std::span<const double> error,
                          std::span<const double> sigma_log_error) {
  constexpr const char* who = "fit_power_law";
  detail::require(t.size() == error.size() && t.size() == sigma_log_error.size(), who,
                  "t, error and sigma_log_error must have the same length");
  detail::require(t.size() >= 2, who, "need at least 2 points");
  // log err = log A - p log t, weights 1 / sigma_log^2.
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    detail::require(t[i] > 0.0 && error[i] > 0.0 && sigma_log_error[i] > 0.0, who,
                    "point " + std::to_string(i) + ": t, error and sigma must be > 0");
    const double w = 1.0 / (sigma_log_error[i] * sigma_log_error[i]);
    const double x = std::log(t[i]), y = std::log(error[i]);
    sw += w;
    sx += w * x;
    sy += w * y;
    sxx += w * x * x;
    sxy += w * x * y;
  }
  const double determinant = sw * sxx - sx * sx;
  detail::require(determinant > 0.0, who, "all points are at the same t");
  const double slope = (sw * sxy - sx * sy) / determinant;
  const double intercept = (sxx * sy - sx * sxy) / determinant;
  PowerLawFit fit;
  fit.exponent = -slope;
  fit.exponent_stderr = std::sqrt(sw / determinant);
  fit.prefactor = std::exp(intercept);
  fit.points = t.size();
  double chi2 = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double r = (std::log(error[i]) - intercept - slope * std::log(t[i])) / sigma_log_error[i];
    chi2 += r * r;
  }
  fit.reduced_chi_squared = t.size() > 2 ? chi2 / static_cast<double>(t.size() - 2)
                                         : std::numeric_limits<double>::quiet_NaN();
  return fit;
}

RunTimeTable error_against_run_time(std::span<const double> steady_series, double sample_interval,
                                    double wall_seconds_per_sample,
                                    std::span<const double> fractions, ErrorMethod method) {
  constexpr const char* who = "error_against_run_time";
  detail::check_series(steady_series, 4, who);
  detail::require(sample_interval > 0.0 && wall_seconds_per_sample > 0.0, who,
                  "sample_interval and wall_seconds_per_sample must be > 0");
  static constexpr double default_fractions[] = {1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 1.0};
  if (fractions.empty()) fractions = default_fractions;
  double previous = 0.0;
  for (double f : fractions) {
    detail::require(f > previous && f <= 1.0, who,
                    "fractions must increase within (0, 1], got " + std::to_string(f));
    previous = f;
  }
  RunTimeTable table;
  const double n = static_cast<double>(steady_series.size());
  for (double f : fractions) {
    const auto samples = static_cast<std::size_t>(std::llround(f * n));
    if (samples < 4) continue;
    RunTimeRow row;
    row.fraction = f;
    row.samples = samples;
    row.simulated_time = static_cast<double>(samples) * sample_interval;
    row.wall_seconds = static_cast<double>(samples) * wall_seconds_per_sample;
    row.estimate = estimate_mean(steady_series.first(samples), method);
    row.relative_error = row.estimate.mean != 0.0
                             ? row.estimate.standard_error / std::abs(row.estimate.mean)
                             : std::numeric_limits<double>::infinity();
    table.rows.push_back(row);
  }
  // Fit on the reliable rows with a positive error (all usable rows if < 2 are reliable).
  auto collect = [&](bool reliable_only) {
    std::vector<double> t, e, s;
    for (const RunTimeRow& row : table.rows) {
      if (reliable_only && !row.estimate.reliable) continue;
      if (!(row.estimate.standard_error > 0.0 && row.estimate.standard_error_uncertainty > 0.0))
        continue;
      t.push_back(row.wall_seconds);
      e.push_back(row.estimate.standard_error);
      s.push_back(row.estimate.standard_error_uncertainty / row.estimate.standard_error);
    }
    return std::array<std::vector<double>, 3>{t, e, s};
  };
  auto points = collect(true);
  if (points[0].size() < 2) points = collect(false);
  if (points[0].size() >= 2) table.fit = fit_power_law(points[0], points[1], points[2]);
  return table;
}

}  // namespace suspension::analysis
