// Error against run time (issue 3, "Error against run time"; issue 5): for each result
// file of `suspension run`, the relative standard error of mu_s (eq. 5; equal to that of
// v_av) that an averaging window of the steady state gives, against the seconds of
// computing the window cost and against the resolution N, with the relaxation time each
// run took to reach the steady state.
//
// The estimate (README.md "Error against run time"):
// - tau_int, the integrated autocorrelation time of the steady v_av series, from the
//   WHOLE steady window: the larger of Sokal's windowed estimate and the one implied by
//   the blocking plateau (var(mean) = 2 tau_int sigma^2 / n). Short windows cannot
//   measure it (block averaging on a window of a few tau underestimates the error).
// - For a window of w = n / 2^k samples (k >= 1), the error is measured directly: the
//   scatter (standard deviation) of the means of the 2^k disjoint w-sample blocks of the
//   steady series estimates the standard error of one w-sample mean, with the
//   uncertainty se / sqrt(2 (2^k - 1)); the model value sqrt(2 tau_int sigma^2 / w) is
//   shown beside it. The whole window (k = 0) gets the model value (the blocking plateau
//   of the whole window, or Sokal's, whichever is larger).
// - A window is "reliable" when it is at least 5 tau_int long (min_effective_samples =
//   w / (2 tau_int) >= 2.5: for an exponential autocorrelation the error is then within
//   11% of the t^-1/2 asymptote, err^2 ~ (1 - (tau/w)(1 - exp(-w/tau)))/w) and, for
//   k >= 1, measured by at least min_blocks (4) blocks (the scatter's own error is then
//   <= 41%, and the fit weights it), and only when tau_int itself is trusted: the whole
//   window is reliable when n >= 50 tau_int (Sokal's condition for tau_int); else no
//   window is (a short window underestimates tau_int, and every error is a lower bound). The power law err = A t^-p is fitted to the reliable
//   windows only (expected p = 1/2; windows from 5 tau_int on bias it low by <~ 0.06).
// - Time: CPU seconds when the series records them (/series/cpu_time; the wall clock is
//   contaminated when runs share the CPU), else wall seconds; a file without CPU times
//   gets CPU seconds estimated from the CPU cost per particle-step of a file of the same
//   method in the same report that has them (the nearest concentration and N). The table
//   says which, per file.
// - Against N: the files grouped by (method, concentration, scene N = the
//   `fluid_particles` of the scene, before the discs took their room): mu_s over the
//   realizations, mu_s sqrt(N/N0) (eq. 8 makes it independent of N), T/T0 (PD), the
//   error after a common time and the time a target error needs (both from the whole
//   window's error and the t^-1/2 law), the relaxation.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace suspension::channel {

struct ErrorVsTimeOptions {
  double target_error = 0.01;         // relative; the time it needs is reported
  double min_effective_samples = 2.5; // w / (2 tau_int) of a reliable window (w >= 5 tau_int)
  std::size_t min_blocks = 4;         // disjoint windows whose scatter measures the error
  double min_length_in_tau = 50;      // whole window: n >= this * tau_int to trust tau_int
};

struct ErrorVsTimeRow {
  std::size_t blocks = 1;           // 2^k disjoint windows of the steady series
  std::size_t samples = 0;          // w
  double model_time = 0;            // w * sample interval (model time)
  double seconds = 0;               // of computing the window (CPU or wall, see time_basis)
  double wall_seconds = 0;
  double effective_samples = 0;     // w / (2 tau_int)
  double relative_error = 0;        // measured (k >= 1: block scatter; k = 0: whole window)
  double relative_error_uncertainty = 0;
  double model_relative_error = 0;  // sqrt(2 tau_int sigma^2 / w) / |mean|
  bool reliable = false;
};

struct ErrorVsTimeFit {
  std::size_t points = 0;  // reliable windows used; < 2: no fit
  double exponent = 0, exponent_stderr = 0;
  double prefactor = 0;    // relative error at 1 s
  double reduced_chi_squared = 0;
};

struct ErrorVsTimeEntry {
  std::filesystem::path file;
  std::string method;
  std::int64_t scene_particles = 0;  // N: the scene's fluid_particles
  std::int64_t fluid_particles = 0;  // fluid particles after the discs took their room
  std::int64_t discs = 0;
  std::int64_t reference_particles = 40000;  // N0 of eq. (8)
  double concentration = -1;          // from the method's parameters when it records one
  std::string commit;                 // of the binary that wrote the file
  double steady_start_time = 0;       // model time
  double steady_start_wall = 0;       // wall seconds to reach the steady state
  double steady_start_seconds = 0;    // the same in the report's time basis
  double relaxation_time = 0;         // model time, exponential fit
  bool relaxation_fit_valid = false;  // the driver's verdict on that fit
  double sample_interval = 0;         // model time between samples
  std::int64_t sample_steps = 0;      // steps between samples
  std::size_t steady_samples = 0;
  double steady_model_time = 0;
  double steady_wall_seconds = 0;
  double steady_seconds = 0;          // in the time basis
  double seconds_per_sample = 0;      // in the time basis
  double cpu_per_wall = 0;            // CPU seconds / wall seconds of the steady window (NaN: unknown)
  std::string time_basis;             // "cpu", "cpu (estimated ...)" or "wall"
  double viscosity = 0;               // eq. (5) over the whole steady window (from the file)
  double viscosity_stderr_file = 0;   // the file's own error (blocking of the driver)
  double mean_velocity = 0;
  double variance = 0;                // of v_av in the steady window
  double tau_int = 0;                 // samples, the one used
  double tau_int_sokal = 0, tau_int_sokal_uncertainty = 0, tau_int_blocking = 0;
  double temperature = 0;             // measured T (model energy)
  double temperature_ratio = 0;       // T / T0 (PD's thermostat target); NaN without one
  std::vector<ErrorVsTimeRow> rows;   // k = 0 (whole window) first
  ErrorVsTimeFit fit;
  double relative_error = 0;          // the whole window's
  double error_at_common_time = 0;    // relative, err * sqrt(steady_seconds / common)
  double seconds_for_target = 0;      // steady_seconds * (err / target)^2
};

struct ErrorVsTimeGroup {  // files of one (method, concentration, N)
  std::string method;
  double concentration = -1;
  std::int64_t scene_particles = 0, reference_particles = 40000;
  std::vector<std::size_t> members;  // indices into entries
  double discs = 0;                  // mean over the members
  double viscosity = 0, viscosity_error = 0;  // mean over members; error: max(internal, scatter)
  double viscosity_internal_error = 0, viscosity_scatter_error = 0;  // scatter: NaN for 1 member
  double scaled_viscosity = 0, scaled_viscosity_error = 0;  // mu sqrt(N / N0)
  double temperature_ratio = 0;
  double error_at_common_time = 0;   // per run, mean over members
  double seconds_for_target = 0;     // per run, mean over members
  double relaxation_time = 0, steady_start_time = 0, steady_start_seconds = 0;  // mean over members
  bool relaxation_fits_valid = true;  // every member's exponential fit valid
  double tau_int_model_time = 0;     // mean over members
  bool all_reliable = true;          // every member's whole-window estimate reliable
};

struct ErrorVsTimeReport {
  std::vector<ErrorVsTimeEntry> entries;
  std::vector<ErrorVsTimeGroup> groups;  // sorted by method, concentration, N
  double common_seconds = 0;             // the shortest steady window among the files
  ErrorVsTimeOptions options;
  std::string time_basis;                // "CPU seconds" or "wall seconds" (all files)
};

// Throws suspension::Error for a file that is not a result of `suspension run` or whose
// steady window is too short (< 64 samples).
ErrorVsTimeReport error_vs_time(const std::vector<std::filesystem::path>& results,
                                const ErrorVsTimeOptions& options);
ErrorVsTimeReport error_vs_time(const std::vector<std::filesystem::path>& results, double target_error = 0.01);

// The table as text (aligned columns) and as CSV (one line per window; the group
// columns repeated).
std::string format_table(const ErrorVsTimeReport& report);
std::string format_csv(const ErrorVsTimeReport& report);
// Panels: relative error against seconds after steady state (every file, with its fit);
// the error at the common time against N; mu_s sqrt(N/N0) against N when a group of
// (method, c) has more than one N.
void plot_report(const ErrorVsTimeReport& report, const std::filesystem::path& png);

}  // namespace suspension::channel
