// Error against run time for the campaign (issue 6, "Error against run time"): how the
// uncertainty of the fitted c*_MP (Maron-Pierce, eq. 3) falls with the CPU-hours spent,
// measured on the production runs themselves by re-analysing cheaper sub-campaigns:
//   - the first k realizations of every concentration (k = 1 ... realizations), and
//   - the first fraction f of each run's steady averaging window (f = 1/8, 1/4, 1/2, 1).
// Each (k, f) gives a table built like the full one (table.hpp: eq. 5 on the window mean,
// mu_r = mu_s/mu0 from the mean of the first k realizations) whose errors are those a
// k-realization campaign has: the run-to-run standard deviation at that window length,
// measured on all realizations, over sqrt(k) (a sub-campaign's own spread is too noisy for
// small k, and for k = 1 only the within-run error would be left, which misses the
// placement spread); then a Maron-Pierce fit. Its cost is the CPU time of those
// runs up to the end of the shortened window (relaxation included: a shorter run must
// relax too), CPU = wall x OpenMP threads. A power law stderr = A (CPU-hours)^-p is
// fitted over the rows (p = 1/2 for purely statistical error).
#pragma once

#include <suspension/analysis/run_time_scaling.hpp>
#include <suspension/campaign/record.hpp>
#include <suspension/campaign/scene.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::campaign {

struct CostRow {
  int realizations = 0;        // k: first k placements of every concentration
  double window_fraction = 1;  // f: of each run's steady window
  double cpu_hours = 0;        // of the runs used, up to the end of the shortened window
  int points = 0;              // concentrations c > 0 in the fit
  bool valid = false;          // the fit converged and is not at its bound
  double c_star = 0, c_star_stderr = 0, chi2_per_dof = 0;
};

struct ErrorVsCost {
  std::string model = "maron-pierce";
  std::vector<CostRow> rows;
  analysis::PowerLawFit fit;   // c_star_stderr = A cpu_hours^-p over the valid rows
  bool fit_valid = false;
  std::string note;            // why there are no rows / no fit
  std::string fit_set = "all"; // the methods fitted (fit.closure_from)
  double max_concentration = 1.0;  // c range of the fit (fit.max_concentration)
};

// From the finished records and their run files in `runs_directory`.
ErrorVsCost error_vs_cost(const CampaignScene& scene, const std::vector<RunRecord>& records,
                          const std::filesystem::path& runs_directory);

std::string error_vs_cost_csv(const ErrorVsCost& table);
// stderr(c*_MP) against CPU-hours, log-log, one point series per k and the fitted law.
void plot_error_vs_cost(const ErrorVsCost& table, const std::string& title, const std::filesystem::path& png);

}  // namespace suspension::campaign
