// The mu_s(c) table of a campaign (Fig. 3 of the seed paper) and the closures fitted to it.
//
// Per method and concentration, over the realizations (different placements):
//   mu_s      mean of eq. (5) over the runs; its standard deviation s (the paper's Fig. 3
//             bars are mean +- s) and standard error s/sqrt(n); the two sources of scatter
//             apart (analysis/ensemble.hpp): the within-run error (blocking error of each
//             run's time average) and the placement spread sqrt(max(0, s^2 - mean se_i^2)).
//   mu_r      mu_s(c) / mu0, mu0 = mean mu_s at c = 0 of the same method and resolution;
//             stderr(mu_r) = mu_r sqrt((se_c/mu_c)^2 + (se_0/mu0)^2) (first-order propagation
//             of two independent means); std(mu_r) = s_c / mu0 (the spread of single runs).
//             At c = 0, mu_r = 1 exactly with stderr 0 (the normalisation point).
// With one realization there is no spread: stderr falls back to the run's within-run error.
// The fits (closure/fit.hpp) use (c, mu_r, stderr(mu_r)) of every method together (the
// paper fits PD and SPH results together) and of each method alone.
#pragma once

#include <suspension/analysis/ensemble.hpp>
#include <suspension/campaign/budget.hpp>
#include <suspension/campaign/record.hpp>
#include <suspension/campaign/scene.hpp>
#include <suspension/fit.hpp>

#include <limits>
#include <string>
#include <vector>

namespace suspension::campaign {

struct ConcentrationRow {
  double concentration = 0;
  std::vector<std::size_t> runs;          // indices into the records
  analysis::EnsembleStatistics mu_s;      // of eq. (5) over the realizations
  double mu_s_profile = 0, mu_s_profile_stderr = 0;  // mean of the profile estimates
  double mu_r = 0, mu_r_std = 0, mu_r_stderr = 0;
  double mu_r_within_run = 0;             // within-run share of stderr(mu_r)
  double mu_r_placement = 0;              // placement share of stderr(mu_r)
  double reynolds = 0, temperature = 0;   // means over the runs
  double cpu_seconds = 0;                 // of these runs
  // Acceptance (issue 12): finished runs at this c, and how many of them entered the row.
  std::size_t finished = 0, accepted = 0;
  // Mean over the accepted runs of (mu_2nd half - mu_1st half) / mu_s, and its error
  // sqrt(sum (se_1^2 + se_2^2) / mu^2) / n: a drift of the windows shows as |z| >> 1.
  double half_difference = 0, half_difference_stderr = 0;
  // "What c means": mean effective concentration of the accepted runs and its error.
  double effective_concentration = 0, effective_concentration_stderr = 0;
  // Where the discs are (run/disc_density.hpp): the mean shear weight <w> of the accepted runs
  // that recorded it, its error of the mean (the runs' spread / sqrt(n), at least their own
  // errors combined; one run: its own), how many runs, and the dilute limit of eq. (5) at that
  // distribution, 1 + 2 c_eff <w> (2D Einstein, [mu] = 2), to hold mu_r against at small c.
  double shear_weight = 0, shear_weight_stderr = 0, einstein_mu_r = 0;
  std::size_t shear_weight_runs = 0;
  // The error budget of mu_r (issue 12), each systematic measured in this campaign's own runs:
  //   definition: |mu_r(profile curvature) - mu_r(eq. 5)|, mu_r(profile) = mu_s_profile /
  //               mu0_profile (both estimates from the same windows; README "error budget");
  //   window:     mu_r |half_difference| / 2 (a drift left in the windows moves the whole-
  //               window mean by about half the first-to-second-half difference);
  //   total:      the two in quadrature (resolution and shear rate need their own campaigns).
  double syst_definition = 0, syst_window = 0, syst_total = 0;
  // syst_total without the definition kind: the systematics of mu_r as eq. (5) defines it, the
  // width-averaged (flux) viscosity a lubrication model uses. The definition kind compares eq. (5)
  // with the curvature of the central profile, i.e. with another quantity where the suspension is
  // not uniform across the channel (tables/README.md, Session 12, item 2); both totals are reported.
  double syst_total_eq5 = 0;
  // The fit axis (budget.hpp): c_eff (measured, or scaled from a lower row: axis_note) or c.
  double axis_c = 0, axis_c_stderr = 0;
  std::string axis_note;
  double mu_r_slope = 0;                  // d mu_r / d axis_c from the neighbouring rows
  // Every systematic of this row's mu_r, signed shifts (definition, window, then the kinds of
  // fit.systematics); syst_total is their quadrature sum.
  std::vector<Systematic> systematics;
  double systematic(const std::string& kind) const {
    for (const auto& s : systematics) {
      if (s.kind == kind) return s.shift;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
};

struct MethodTable {
  std::string method;
  std::vector<ConcentrationRow> rows;     // sorted by c; rows[0] is c = 0 when measured
  double mu0 = 0, mu0_stderr = 0;         // mean mu_s at c = 0 (NaN when not yet measured)
  // The campaign whose c = 0 runs made rows[0] (scene key mu0_from; "" = this campaign's own),
  // and, while one of them is not finished, why mu0 is NaN ("mu0 from NAME: r2 not finished (...)").
  std::string mu0_from, mu0_problem;
  // The (c, mu_r, stderr) points for the fits: c > 0 rows with a finite mu_r and stderr > 0.
  // The fit input: c > 0 with a measured mu_r and error, c <= max_concentration.
  // c is the row's fit axis (axis_c); sigma includes the axis error through the slope.
  // shifted_by: a systematic's kind, added to every mu_r (the refits of budget.hpp).
  closure::FitData fit_data(double max_concentration = 1.0, const std::string& shifted_by = "") const;
};

struct FitSet {
  std::string name;                       // "all", or a method
  closure::FitData data;
  std::vector<closure::ModelFit> fits;    // ranked, best first (empty: too few points)
  std::string problem;                    // why there are no fits
};

struct CampaignTable {
  std::vector<MethodTable> methods;
  std::vector<FitSet> fit_sets;           // "all" first (when more than one method), then each
  std::size_t runs_planned = 0, runs_finished = 0, runs_failed = 0;
  double cpu_seconds = 0;                 // of every finished run
  std::string closure_from = "all";       // FitSettings::closure_from
  std::string concentration_axis = "effective";  // of the fits (FitSettings; nominal when unmeasured)
  std::string axis_note;                  // why the fits' axis is not the scene's
  std::vector<Comparison> comparisons;    // with other campaigns (budget.hpp)
  // Per method, the concentrations with finished runs of which none was accepted: (c, count).
  std::vector<std::pair<std::string, std::vector<std::pair<double, std::size_t>>>> rejected;
  std::vector<std::pair<double, std::size_t>> rejected_only(const std::string& method) const {
    for (const auto& [m, list] : rejected) {
      if (m == method) return list;
    }
    return {};
  }
  // The set the closure file comes from: the one named closure_from ("all" falls back to the
  // only set of a one-method campaign); nullptr when it has no fits.
  const FitSet* best_set() const;
};

// The fit options of a campaign's fit settings (2D: A = 2).
closure::FitOptions fit_options(const FitSettings& settings);

// Statistics of the finished records (status "finished" with a finite viscosity), fits
// with the scene's settings. Records of failed runs count in runs_failed only. Records with
// borrowed_from (mu0_from.hpp: the lender's c = 0 runs) make the c = 0 row like own ones when
// every one of a method is finished (else none does: mu0 and mu_r NaN, MethodTable::mu0_problem);
// they count in neither runs_finished nor cpu_seconds (the lender's).
CampaignTable build_table(const CampaignScene& scene, const std::vector<RunRecord>& records,
                          std::size_t runs_planned);

// Paths of the products of campaign NAME in its output directory.
struct CampaignProducts {
  std::filesystem::path h5, csv, closure, png, fits, error_vs_cost_csv, error_vs_cost_png, runs;
};
CampaignProducts products_of(const CampaignScene& scene);

// NAME.h5: provenance (commit, date, host, compute), the scene and every parameter, the
// per-run records and series summaries, the per-c statistics per method, /table (the
// combined fit input, readable by `suspension closure fit NAME.h5`), every model's fit.
// Atomic (temporary file + rename). `complete` = every planned run has ended.
void write_campaign_file(const CampaignScene& scene, const std::vector<RunRecord>& records,
                         const CampaignTable& table, bool complete, const std::filesystem::path& path);
// NAME.csv: one row per method and concentration (columns: README), '#' provenance lines.
std::string table_csv(const CampaignScene& scene, const CampaignTable& table);
// The best-ranked fit of a set that converged inside its bounds (null: none).
const closure::ModelFit* best_valid_fit(const FitSet& set);
// NAME-closure.yaml: the best-ranked valid model of the best set, with its fit statistics; mu0
// is the method's measured pure-fluid viscosity in model units. Throws when nothing fitted.
void write_closure_file(const CampaignScene& scene, const CampaignTable& table, const std::filesystem::path& path);
// NAME.png (Fig. 3): mu_r against c per method with error bars (mean +- std, as the
// paper's), Einstein 2D, and the fitted Mooney, Maron-Pierce, Krieger-Dougherty curves.
void plot_figure3(const CampaignScene& scene, const CampaignTable& table, const std::filesystem::path& png);
// A text report: the table and every fit, for the terminal and NAME-fits.txt.
std::string table_report(const CampaignScene& scene, const CampaignTable& table);

}  // namespace suspension::campaign
