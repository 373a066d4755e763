// Error against run time: how the standard error of the mean of a steady series falls
// with the length of the averaging window, and the power law err = A t^(-p) fitted to it
// (p = 1/2 for a stationary series once the window is much longer than tau_int).
//
// The prefixes x[0 : f n) of the steady part, f = 1/16, 1/8, ..., 1 by default, each get
// estimate_mean; t is the wall-clock time the prefix cost (f n * wall_seconds_per_sample).
// The fit is weighted least squares of log err on log t with sigma(log err) =
// standard_error_uncertainty / standard_error, on the reliable rows (all rows if fewer
// than two are reliable).  The prefixes are nested, so the rows are not independent:
// exponent_stderr is indicative (tests show it is the right order).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <suspension/analysis/estimate.hpp>

namespace suspension::analysis {

struct RunTimeRow {
  double fraction = 0.0;           // of the steady series
  std::size_t samples = 0;
  double simulated_time = 0.0;     // samples * sample_interval
  double wall_seconds = 0.0;       // samples * wall_seconds_per_sample
  MeanEstimate estimate;
  double relative_error = 0.0;     // standard_error / |mean| (= that of mu by eq. 5)
};

struct PowerLawFit {
  double exponent = 0.0;           // p in err = A t^(-p)
  double exponent_stderr = 0.0;
  double prefactor = 0.0;          // A: the error at t = 1 (wall second)
  double reduced_chi_squared = 0.0;
  std::size_t points = 0;
  // t at which the fitted law reaches `error` (> 0).
  double time_for_error(double error) const;
};

struct RunTimeTable {
  std::vector<RunTimeRow> rows;
  PowerLawFit fit;
};

// Weighted fit of err = A t^(-p): t, err > 0, sigma_log = sigma(err)/err > 0, >= 2 points.
PowerLawFit fit_power_law(std::span<const double> t, std::span<const double> error,
                          std::span<const double> sigma_log_error);

// fractions: in (0, 1], increasing; empty = {1/16, 1/8, 1/4, 1/2, 1}.  Prefixes shorter
// than 4 samples are skipped.  Throws suspension::Error on bad input.
RunTimeTable error_against_run_time(std::span<const double> steady_series,
                                    double sample_interval, double wall_seconds_per_sample,
                                    std::span<const double> fractions = {},
                                    ErrorMethod method = ErrorMethod::blocking);

}  // namespace suspension::analysis
