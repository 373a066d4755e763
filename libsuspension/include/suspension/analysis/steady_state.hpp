// Automatic detection of the start of the steady state of a series that relaxes from an
// initial transient (v_av(t) after the start from the pure-fluid Poiseuille profile).
//
// max_effective_samples (default): J. D. Chodera, J. Chem. Theory Comput. 12, 1799
//   (2016): discard the first t0 samples where t0 maximises the effective number of
//   uncorrelated samples of the rest, N_eff(t0) = (n - t0) / g(t0), g = 2 tau_int the
//   statistical inefficiency of x[t0:] (Sokal's windowed estimator, autocorrelation.hpp).
//   The bias of a transient lowers N_eff both by the samples it keeps and by the apparent
//   correlation (large g) it creates, so the maximum sits just after the transient.
// mser: the marginal standard error rule, MSER-m (White 1997; Franklin & White 2008):
//   on batch means z_j of m samples, minimise sum_{j>=d} (z_j - zbar_d)^2 / (nb - d)^2.
//
// Both search t0 in [0, max_discard_fraction * n].
//
// Relaxation fit and bias guard: the whole series is fitted with
//     x(t) = x_inf + A exp(-t / tau_relax)
// (variable projection: linear least squares in x_inf, A for each tau on a log grid from
// one sample interval to 4x the series length, then golden-section refinement).  Both
// detectors optimise a variance/bias trade-off, not the bias alone, and on long series
// they stop while the exponential tail still shifts the mean by more than its (small)
// error.  So when the fit finds a significant transient, the start is moved on until the
// fitted tail biases the mean of the rest by at most bias_tolerance standard errors:
//     |A| (q^s - q^n) / ((1 - q)(n - s)) <= bias_tolerance * se(s),  q = exp(-dt/tau).
// The late relaxation of a channel flow is the slowest viscous mode, a single
// exponential, so the fitted tail is the right model where the guard acts.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace suspension::analysis {

enum class SteadyStateMethod { max_effective_samples, mser };

struct SteadyStateOptions {
  SteadyStateMethod method = SteadyStateMethod::max_effective_samples;
  double sample_interval = 1.0;        // time between samples (caller's units), > 0
  double max_discard_fraction = 0.5;   // t0 <= this * n, in (0, 1)
  std::size_t candidates = 100;        // t0 grid points (max_effective_samples), >= 2
  // Chodera's search runs on block means of this many points at most (each block mean
  // keeps the mean and the variance of the mean; it makes the search O(candidates *
  // max_points log max_points) whatever n is).
  std::size_t max_points = 4096;
  std::size_t mser_batch = 5;          // m of MSER-m, >= 1
  // Largest tolerated bias of the steady mean from the fitted transient, in standard
  // errors of that mean; <= 0 disables the guard.  0.25 costs at most ~1% of coverage.
  double bias_tolerance = 0.25;
};

struct SteadyStateResult {
  std::size_t start_index = 0;           // first sample of the steady part
  std::size_t detected_start_index = 0;  // the detector's t0, before the bias guard
  double start_time = 0.0;               // start_index * sample_interval
  double effective_samples = 0.0;        // N_eff of the steady part (Chodera's objective)
  double statistical_inefficiency = 1.0; // g of the steady part [samples]
  // Exponential fit of the whole series:
  double relaxation_time = 0.0;          // tau_relax (caller's time units)
  double relaxation_time_stderr = 0.0;   // from the curvature of chi^2 in log tau (inf if not fitted)
  double relaxation_amplitude = 0.0;     // A
  double relaxation_amplitude_stderr = 0.0;  // at fixed tau, residual noise and its correlation included
  double steady_value = 0.0;             // x_inf
  // true when tau_relax lies strictly inside the searched range and |A| exceeds 4 of its
  // standard errors: a transient is present.  Otherwise the relaxation numbers are the
  // best fit to noise and mean nothing.
  bool relaxation_fit_valid = false;
  // false when the start is at the upper bound max_discard_fraction * n (from the detector
  // or the bias guard): the series has not (provably) reached steady state.
  bool reliable = false;
  // The objective on the search grid (N_eff for max_effective_samples, MSER statistic for
  // mser) against candidate start index, for plots.
  std::vector<double> candidate_start;
  std::vector<double> candidate_objective;
};

// Throws suspension::Error for fewer than 16 samples, non-finite samples or bad options.
SteadyStateResult detect_steady_state(std::span<const double> series,
                                      const SteadyStateOptions& options = {});

const char* to_string(SteadyStateMethod method);
SteadyStateMethod steady_state_method_from_string(std::string_view name);

}  // namespace suspension::analysis
