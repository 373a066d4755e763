// Ensemble statistics over realizations, within-run and placement parts apart
// (ensemble.hpp).
#include <suspension/analysis/ensemble.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <suspension/analysis/distributions.hpp>
#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {

EnsembleStatistics ensemble_statistics(std::span<const double> values,
                                       std::span<const double> within_run_errors,
                                       EnsembleWeighting weighting) {
  constexpr const char* who = "ensemble_statistics";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  detail::check_series(values, 1, who);
  const bool have_errors = !within_run_errors.empty();
  detail::require(!have_errors || within_run_errors.size() == values.size(), who,
                  "within_run_errors must be empty or have one entry per run (" +
                      std::to_string(values.size()) + "), got " +
                      std::to_string(within_run_errors.size()));
  if (have_errors)
    for (double e : within_run_errors)
      detail::require(std::isfinite(e) && e >= 0.0, who,
                      "within-run errors must be finite and >= 0, got " + std::to_string(e));
  detail::require(weighting == EnsembleWeighting::equal || have_errors, who,
                  std::string("weighting '") + to_string(weighting) + "' needs within-run errors");

  const std::size_t n = values.size();
  const double nd = static_cast<double>(n);
  const detail::MeanVariance moments = detail::mean_variance(values);
  EnsembleStatistics s;
  s.count = n;
  s.mean = moments.mean;
  s.standard_deviation = n > 1 ? std::sqrt(moments.variance) : nan;
  s.standard_error = n > 1 ? s.standard_deviation / std::sqrt(nd) : nan;
  s.within_run_rms = nan;
  s.within_run_error = nan;
  s.placement_spread = nan;
  s.placement_error = nan;
  s.heterogeneity_chi_squared = nan;
  s.heterogeneity_p_value = nan;
  s.random_effects_variance = nan;
  s.weighting = weighting;
  s.weighted_mean = s.mean;
  s.weighted_standard_error = s.standard_error;

  if (!have_errors) return s;
  double sum_squares = 0.0;
  for (double e : within_run_errors) sum_squares += e * e;
  s.within_run_rms = std::sqrt(sum_squares / nd);
  s.within_run_error = std::sqrt(sum_squares) / nd;
  if (n > 1) {
    s.placement_spread = std::sqrt(std::max(0.0, moments.variance - sum_squares / nd));
    s.placement_error = s.placement_spread / std::sqrt(nd);
  }

  const bool all_positive = std::all_of(within_run_errors.begin(), within_run_errors.end(),
                                        [](double e) { return e > 0.0; });
  detail::require(weighting == EnsembleWeighting::equal || all_positive, who,
                  "weighted means need within-run errors > 0");
  if (!all_positive) return s;

  // Inverse-variance (fixed-effect) mean and Cochran's Q.
  double s1 = 0.0, s2 = 0.0, swx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 1.0 / (within_run_errors[i] * within_run_errors[i]);
    s1 += w;
    s2 += w * w;
    swx += w * values[i];
  }
  const double fixed_mean = swx / s1;
  double q = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = (values[i] - fixed_mean) / within_run_errors[i];
    q += r * r;
  }
  if (n > 1) {
    s.heterogeneity_chi_squared = q;
    s.heterogeneity_p_value = chi_squared_survival(q, nd - 1.0);
    // DerSimonian-Laird between-run variance.
    s.random_effects_variance = std::max(0.0, (q - (nd - 1.0)) / (s1 - s2 / s1));
  } else {
    s.random_effects_variance = 0.0;
  }

  switch (weighting) {
    case EnsembleWeighting::equal:
      break;
    case EnsembleWeighting::inverse_variance:
      s.weighted_mean = fixed_mean;
      s.weighted_standard_error = 1.0 / std::sqrt(s1);
      break;
    case EnsembleWeighting::random_effects: {
      double sw = 0.0, sx = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double w = 1.0 / (within_run_errors[i] * within_run_errors[i] +
                                s.random_effects_variance);
        sw += w;
        sx += w * values[i];
      }
      s.weighted_mean = sx / sw;
      s.weighted_standard_error = 1.0 / std::sqrt(sw);
      break;
    }
  }
  return s;
}

std::vector<ConcentrationStatistics> statistics_by_concentration(
    std::span<const double> concentrations, std::span<const double> values,
    std::span<const double> within_run_errors, EnsembleWeighting weighting, double tolerance) {
  constexpr const char* who = "statistics_by_concentration";
  detail::require(concentrations.size() == values.size(), who,
                  "concentrations and values must have the same length");
  detail::require(within_run_errors.empty() || within_run_errors.size() == values.size(), who,
                  "within_run_errors must be empty or have one entry per run");
  detail::require(tolerance >= 0.0, who, "tolerance must be >= 0");
  detail::check_series(concentrations, 1, who);
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return concentrations[a] < concentrations[b];
  });
  std::vector<ConcentrationStatistics> groups;
  for (std::size_t index : order) {
    // Compare with the group's first member so that a chain of near-equal values does not
    // merge distinct concentrations.
    if (groups.empty() ||
        std::abs(concentrations[index] - groups.back().concentration) > tolerance) {
      groups.emplace_back();
      groups.back().concentration = concentrations[index];
    }
    groups.back().runs.push_back(index);
  }
  std::vector<double> v, e;
  for (ConcentrationStatistics& group : groups) {
    v.clear();
    e.clear();
    for (std::size_t index : group.runs) {
      v.push_back(values[index]);
      if (!within_run_errors.empty()) e.push_back(within_run_errors[index]);
    }
    group.statistics = ensemble_statistics(v, e, weighting);
  }
  return groups;
}

const char* to_string(EnsembleWeighting weighting) {
  switch (weighting) {
    case EnsembleWeighting::equal:
      return "equal";
    case EnsembleWeighting::inverse_variance:
      return "inverse_variance";
    case EnsembleWeighting::random_effects:
      return "random_effects";
  }
  return "unknown";
}

EnsembleWeighting ensemble_weighting_from_string(std::string_view name) {
  if (name == "equal") return EnsembleWeighting::equal;
  if (name == "inverse_variance") return EnsembleWeighting::inverse_variance;
  if (name == "random_effects") return EnsembleWeighting::random_effects;
  throw Error(std::string("ensemble weighting '") + std::string(name) +
              "' is not known; allowed: equal, inverse_variance, random_effects");
}

}  // namespace suspension::analysis
