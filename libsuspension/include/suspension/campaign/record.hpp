// What a campaign keeps of one finished run: its values and the summaries of its series,
// read from the run's own result file (layout: src/run/README.md). The run files in
// NAME.runs/ are the truth; NAME.h5 is rebuilt from them after every finished run.
// Units: the paper's model units of the run's resolution ("model mass/time" for mu_s).
#pragma once

#include <suspension/campaign/scene.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace suspension::campaign {

struct RunRecord {
  std::size_t index = 0;          // in the plan
  std::string group, method, file, label;
  double concentration = 0;
  int realization = 1;
  std::uint64_t seed = 0;
  std::string status;             // finished | failed (borrowed: also "not finished")
  // The campaign whose c = 0 run this is (mu0_from.hpp); "" for this campaign's own runs. The
  // file is then in OUTPUT/<borrowed_from>.runs/, and its CPU is the lender's.
  std::string borrowed_from;
  std::string message;
  // Eq. (5) and the profile curvature; within-run standard errors (blocking).
  double viscosity = 0, viscosity_stderr = 0;
  double viscosity_profile = 0, viscosity_profile_stderr = 0;
  double v_av = 0, v_av_stderr = 0;
  double density = 0, body_force = 0, length = 0;
  double temperature = 0, temperature_stderr = 0;
  double reynolds = 0;
  bool steady = false, error_reliable = false;
  double steady_start_time = 0, steady_start_wall = 0;
  double relaxation_time = 0, correlation_time = 0, effective_samples = 0;
  // tau_int of v_av: `correlation_time` is the one the campaign uses, the larger of the run
  // file's estimate (`correlation_time_estimate`) and the hydrodynamic floor
  // rho_s L^2 / (12 mu_s) (`correlation_time_hydrodynamic`, apply_hydrodynamic_floor);
  // the run's standard errors are scaled by `error_scale` = sqrt(used / estimate) >= 1.
  double correlation_time_estimate = 0, correlation_time_hydrodynamic = 0, error_scale = 1;
  std::int64_t steady_samples = 0;
  std::int64_t steps = 0, fluid_particles = 0, discs = 0;
  double time_step = 0;
  // Series summary over the steady window: v_av mean, standard deviation, extremes.
  double v_av_std = 0, v_av_min = 0, v_av_max = 0;
  double simulated_time = 0;      // of the whole run (model time)
  // Compute: wall seconds of computing (all segments) x OpenMP threads.
  double wall_seconds = 0;
  int threads = 1;
  std::int64_t segments = 1;      // 1 + number of resumes
  double cpu_seconds() const { return wall_seconds * threads; }
  // Acceptance (issue 12): the averaging window in units of tau_int of v_av,
  // (t_end - t_steady) / correlation_time; accepted = finished, steady state reliable and
  // window >= RunSpec::min_window; `rejection` says why not.
  double window_correlation_times = 0;
  bool accepted = false;
  std::string rejection;
  // mu_s (eq. 5) from the first and the second half of the steady window, each with the
  // whole window's relative error x sqrt(2) (half the samples, the same tau_int).
  double first_half = 0, second_half = 0, half_stderr = 0;
  // "What c means": nominal and effective concentration (NaN when not measured).
  double nominal_concentration = 0, effective_concentration = 0, effective_concentration_stderr = 0;
  double hydrodynamic_radius = 0, hydrodynamic_radius_stderr = 0;
  // Where the discs are: the shear weight <w> (1 for discs spread evenly; run/disc_density.hpp)
  // and the dilute limit 1 + 2 c_eff <w> at this run's discs (NaN for files before them).
  double shear_weight = 0, shear_weight_stderr = 0, einstein_mu_r = 0;
};

// The integrated autocorrelation time of v_av cannot be shorter than that of the channel's
// own flux mode: a Newtonian fluid between no-slip walls, in equilibrium, carries its v_av
// fluctuation in the odd modes sin(n pi y / L) (variance share ~ 1/n^2, decay time
// tau_1/n^2, tau_1 = rho L^2 / (pi^2 mu)), so tau_int = tau_1 (pi^4/96) / (pi^2/8)
// = rho L^2 / (12 mu). The run's own estimate (blocking / windowed autocorrelation) falls
// short of it when the window holds only a few tau_1 (campaign/README.md, "The hydrodynamic
// floor"). Sets correlation_time_estimate, correlation_time_hydrodynamic, error_scale and
// raises correlation_time, viscosity_stderr, v_av_stderr (and lowers effective_samples)
// when the floor is the larger. A record without a finite mu_s, rho_s or L is left alone.
void apply_hydrodynamic_floor(RunRecord& r);

// Acceptance of a finished run: sets window_correlation_times, accepted, rejection.
void judge_run(RunRecord& r, double min_window, bool require_steady = true);
// The last step a run that is not accepted should be continued to (<= max_steps), or 0
// when it should not (accepted, failed, or at max_steps already).
std::int64_t continuation_steps(const RunRecord& r, std::int64_t max_steps, double min_window);
inline std::int64_t continuation_steps(const RunRecord& r, const RunSpec& spec) {
  return continuation_steps(r, spec.max_steps, spec.min_window);
}

// Read the record of a run from its result file. Throws suspension::Error when the file
// is not a result file of `suspension run`.
RunRecord read_run_record(const std::filesystem::path& result, const RunSpec& spec);
// A record holding only the run's identity (index, method, file, label, c, realization, seed).
RunRecord record_of(const RunSpec& spec);

// The steady part of a run's v_av series and the cost of each sample, for the analysis of
// error against run time (error_vs_cost.hpp).
struct SteadySeries {
  std::vector<double> v_av;          // steady window, in order
  double wall_before = 0;            // wall seconds up to the start of the steady window
  double wall_per_sample = 0;        // wall seconds per steady sample
  double density = 0, body_force = 0, length = 0;  // eq. (5)
};
SteadySeries read_steady_series(const std::filesystem::path& result);

}  // namespace suspension::campaign
