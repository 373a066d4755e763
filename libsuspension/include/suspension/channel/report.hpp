// Error against run time (issue 3, "Error against run time"): for each result file of
// `suspension run`, the relative standard error of mu_s (eq. 5; equal to that of v_av)
// over growing prefixes of the steady window, against the wall-clock seconds they cost
// (the series stores the wall time of every sample), with the power law err = A t^-p
// fitted to it; and, across files of different resolution N, the error reached after a
// common wall time and the wall time a target error needs, with the relaxation time each
// run took to reach steady state.
#pragma once

#include <suspension/analysis/run_time_scaling.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace suspension::channel {

struct ErrorVsTimeEntry {
  std::filesystem::path file;
  std::string method;
  std::int64_t fluid_particles = 0, discs = 0;
  double concentration = -1;         // from the method's parameters when it records one
  double steady_start_time = 0;      // model time
  double steady_start_wall = 0;      // wall seconds to reach the steady state
  double relaxation_time = 0;        // model time, exponential fit
  double steady_wall_seconds = 0;    // wall seconds of the steady window
  double wall_seconds_per_sample = 0;
  double viscosity = 0;              // eq. (5) over the whole steady window
  double mean_velocity = 0;
  analysis::RunTimeTable table;      // standard_error of v_av; relative_error = that of mu_s
  double error_at_common_time = 0;   // relative, from the fitted law at the report's common time
  double wall_for_target = 0;        // wall seconds (after steady state) for the target error
};

struct ErrorVsTimeReport {
  std::vector<ErrorVsTimeEntry> entries;
  double common_wall_seconds = 0;  // the shortest steady window among the files
  double target_error = 0.01;
};

// Throws suspension::Error for a file that is not a result of `suspension run` or whose
// steady window is too short (< 64 samples).
ErrorVsTimeReport error_vs_time(const std::vector<std::filesystem::path>& results, double target_error = 0.01);

// The table as text (aligned columns) and as CSV.
std::string format_table(const ErrorVsTimeReport& report);
std::string format_csv(const ErrorVsTimeReport& report);
// Two panels: relative error against wall seconds after steady state (every file, with
// its fit), and the error at the common wall time against N.
void plot_report(const ErrorVsTimeReport& report, const std::filesystem::path& png);

}  // namespace suspension::channel
