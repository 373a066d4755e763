// Extreme cases (issue 6, "Extreme cases"): single runs far from the paper's conditions
// (c = 0.6 near jamming, a density ratio of 10, a Reynolds number ten times the paper's),
// each with a pure-fluid reference run under the same conditions, run like a campaign
// (worker pool, lock, resumable run files in NAME.runs/), and a report saying for each
// whether it ran to a sane result or stopped, and with what message.
//
//   name: extremes
//   fluid_particles: 3600
//   steps: 100000
//   base: {}                         # keys for every run (as in a campaign)
//   cases:
//     - name: jamming-c0.6
//       concentration: 0.6
//       keys: {placement: lattice}    # run keys of this case (and of its reference)
//       what: c = 0.6 near jamming    # a description for the report
//
// "Sane" means: the run finished, its steady state was detected, mu_s and its error are
// finite and positive, mu_r = mu_s/mu0 >= 1 within 3 standard errors (discs never make a
// suspension thinner), the temperature is within a factor 2 of the thermostat's target,
// and the flow stayed laminar (Re below 500, far above the paper's ~30).
#pragma once

#include <suspension/campaign/campaign.hpp>
#include <suspension/campaign/scene.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::campaign {

struct ExtremeCase {
  std::string name, what;
  double concentration = 0;
  std::string keys_yaml;  // extra run keys (map), also given to its reference run
  std::int64_t fluid_particles = 0;  // N of this case and its reference (the scene's when not given)
  std::int64_t steps = 0;            // steps of this case and its reference (the scene's when not given)
};

struct ExtremeScene {
  CampaignScene common;   // name, N, steps, threads_per_run, base, output (concentrations unused)
  std::vector<ExtremeCase> cases;
};

ExtremeScene read_extreme_scene(const std::string& text, const std::string& file,
                                const std::filesystem::path& relative_to = {});
ExtremeScene load_extreme_scene(const std::filesystem::path& path);
// True when a scene text is a list of extreme cases (it has a `cases` key).
bool is_extreme_scene(const std::string& text);

// The runs: each case, then its reference (c = 0, the same keys), references that would
// repeat an earlier one left out. `reference_of[i]` gives the run index of run i's mu0.
struct ExtremePlan {
  std::vector<RunSpec> runs;
  std::vector<std::size_t> case_run, reference_run;  // per case
};
ExtremePlan plan_extremes(const ExtremeScene& scene);

struct ExtremeResult {
  ExtremeCase spec;
  std::string status;      // finished | failed | pending
  std::string message;
  bool sane = false;
  std::string verdict;     // "sane" or what is not
  double mu_s = 0, mu_s_stderr = 0, mu0 = 0, mu0_stderr = 0, mu_r = 0, mu_r_stderr = 0;
  double mu_r_maron_pierce = 0;  // the paper's closure, c* = 0.77, for comparison
  double reynolds = 0, temperature_ratio = 0;  // T / T_target
  std::int64_t steps = 0, discs = 0;
  double cpu_seconds = 0;
};

struct ExtremeOutcome {
  bool complete = false, stopped = false;
  std::vector<ExtremeResult> results;
  std::filesystem::path report, csv;
  std::string text;        // the report
};

ExtremeOutcome run_extremes(const ExtremeScene& scene, const CampaignControl& control);

}  // namespace suspension::campaign
