// Ensemble statistics over realizations (runs with different disc placements) of one
// concentration, keeping the two sources of scatter apart:
//   within-run error  se_i  of each run's value (from its time series, estimate.hpp);
//   placement spread  sigma_p  between placements (what changes with the seed).
// A run's value scatters about the ensemble mean with variance sigma_p^2 + se_i^2, so
//   sample variance s^2  estimates  sigma_p^2 + mean(se_i^2)
// and the method-of-moments placement spread is sqrt(max(0, s^2 - mean(se_i^2))).
// Cochran's Q = sum w_i (x_i - xbar_w)^2, w_i = 1/se_i^2, tests sigma_p = 0: under it
// Q ~ chi^2(n - 1); its p-value says whether the placements differ beyond run noise.
//
// Means (all reported; `weighting` selects the one in `weighted_mean`):
//   equal             plain mean, error s / sqrt(n)            (the paper's Fig. 3 bars are s)
//   inverse_variance  sum w x / sum w, error 1/sqrt(sum w)     (valid only if sigma_p = 0)
//   random_effects    DerSimonian & Laird 1986: w_i = 1/(se_i^2 + tau^2),
//                     tau^2 = max(0, (Q - (n-1)) / (S1 - S2/S1)), S1 = sum w, S2 = sum w^2.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace suspension::analysis {

enum class EnsembleWeighting { equal, inverse_variance, random_effects };

struct EnsembleStatistics {
  std::size_t count = 0;
  double mean = 0.0;                // unweighted mean
  double standard_deviation = 0.0;  // between runs, 1/(n-1); NaN for count 1
  double standard_error = 0.0;      // standard_deviation / sqrt(n): total error of mean
  // Within-run part (NaN when no within-run errors were given):
  double within_run_rms = 0.0;      // sqrt(mean se_i^2): typical error of one run
  double within_run_error = 0.0;    // sqrt(sum se_i^2) / n: its share of the error of mean
  // Placement part (NaN for count 1 or no within-run errors):
  double placement_spread = 0.0;        // sqrt(max(0, s^2 - mean se_i^2))
  double placement_error = 0.0;         // placement_spread / sqrt(n): its share of the error of mean
  double heterogeneity_chi_squared = 0.0;  // Cochran's Q
  double heterogeneity_p_value = 1.0;      // P(chi^2_{n-1} >= Q)
  // The selected weighted mean and its error:
  EnsembleWeighting weighting = EnsembleWeighting::equal;
  double weighted_mean = 0.0;
  double weighted_standard_error = 0.0;
  double random_effects_variance = 0.0;  // tau^2 of DerSimonian-Laird (NaN if not computed)
};

// values: one per run; within_run_errors: empty, or one per run (> 0 for the weighted
// means).  Throws suspension::Error for no runs, mismatched lengths, non-finite values,
// or a weighting that needs errors and has none.
EnsembleStatistics ensemble_statistics(std::span<const double> values,
                                       std::span<const double> within_run_errors = {},
                                       EnsembleWeighting weighting = EnsembleWeighting::equal);

struct ConcentrationStatistics {
  double concentration = 0.0;
  std::vector<std::size_t> runs;  // indices into the input arrays
  EnsembleStatistics statistics;
};

// Groups runs by concentration (equal within `tolerance`), sorted by concentration.
std::vector<ConcentrationStatistics> statistics_by_concentration(
    std::span<const double> concentrations, std::span<const double> values,
    std::span<const double> within_run_errors = {},
    EnsembleWeighting weighting = EnsembleWeighting::equal, double tolerance = 1e-9);

const char* to_string(EnsembleWeighting weighting);
EnsembleWeighting ensemble_weighting_from_string(std::string_view name);

}  // namespace suspension::analysis
