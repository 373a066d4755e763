// A campaign scene (issue 6, "The campaign"): the ensembles over concentration that make
// the mu_s(c) table of the seed paper (Fig. 3, §4: five realizations per concentration,
// c = 0 ... 0.6, both methods), read at the edge into plain structs, and the list of runs
// it expands to. Every run is one ordinary scene of `suspension run` (src/run), made
// from the campaign's `base` map plus the keys the campaign owns (method, fluid_particles,
// concentration, seed, steps or target_error, threads), so a run's result is fixed by
// the campaign alone: not by the machine, the number of MPI ranks or the scheduling.
//
//   name: demo                     # products NAME.h5, NAME.csv, ... (default: file stem)
//   methods: [pd]                  # pd | sph | both
//   fluid_particles: 3600          # resolution N (eq. 8 scales a, m, f, g to it)
//   concentrations: [0, 0.2, 0.4]  # default 0, 0.05, ..., 0.6; 0 (mu0) is always added
//   mu0_from: production           # or: mu0 (c = 0) from that campaign's runs, c = 0 not run here
//   realizations: 5                # placements per concentration (different seeds)
//   steps: 2000000                 # per run; or target_error (+ min_steps), steps = cap
//   base: {thermostat: {time_constant: 1}}   # any method keys, for every run
//   per_method: {pd: {...}, sph: {...}}      # keys for one method only
// All keys, defaults and units: src/campaign/README.md.
#pragma once

#include <suspension/engine/parameter_table.hpp>
#include <suspension/run/run.hpp>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace suspension::campaign {

// The fitting of the closures to the table (closure/fit.hpp).
struct FitSettings {
  std::vector<std::string> models = {"mooney", "maron-pierce", "krieger-dougherty", "einstein",
                                     "eilers"};
  std::string criterion = "aicc";     // aicc | aic | bic: the ranking
  int bootstrap_samples = 1000;       // parametric bootstrap of the 95% interval
  bool scale_errors = false;          // covariance x chi2/dof
  std::uint64_t seed = 20131010;      // of the bootstrap
  double max_concentration = 1.0;     // fit only c <= this (the table keeps every c)
  // The fit set NAME-closure.yaml comes from: "all" (both methods together, the paper's Fig. 3;
  // the only set of a one-method campaign) or one method ("pd", "sph"). Every set's fits are
  // in NAME.h5 and NAME-fits.txt either way.
  std::string closure_from = "all";
  // The fits' concentration: "effective" (c_eff from the measured hydrodynamic radius, issue 12)
  // or "nominal" (N_p pi R^2 / L^2, the paper's); campaign/budget.hpp.
  std::string concentration_axis = "effective";
  // Other campaigns of the same system (names; their NAME.h5 in this output directory) to compare
  // with, per kind: `systematics` enter the error budget, `comparisons` only the report.
  std::vector<std::pair<std::string, std::vector<std::string>>> systematics, comparisons;
};

struct CampaignScene {
  std::string file;                  // where it was read from (error messages, provenance)
  std::string text;                  // the scene as written (stored in NAME.h5)
  std::string name;                  // products NAME.h5, NAME.csv, NAME-closure.yaml, NAME.png
  std::vector<std::string> methods;  // "pd", "sph"
  std::int64_t fluid_particles = 0;  // N of every run
  std::vector<double> concentrations;  // sorted, unique, starting with 0 (without mu0_from)
  // Another campaign whose c = 0 runs (OUTPUT/NAME.runs/<method>-c0.000-rK.h5, K = 1 ...
  // realizations) give this campaign's mu0 (key mu0_from; "" = this campaign runs c = 0 itself).
  // A run's seed does not depend on the campaign's name (run_seed) and a run without discs does
  // not see the disc keys (disc_only_run_keys), so the lender's c = 0 runs are the very runs this
  // campaign would make; with it, c = 0 is not planned (mu0_from.hpp).
  std::string mu0_from;
  int realizations = 5;
  std::uint64_t seed = 1;            // first seed (run seeds: run_seed())
  std::int64_t steps = 2000000;      // per run (the cap when target_error > 0)
  // Per-method step counts overriding `steps` (key steps_per_method): SPH's time step is
  // twice PD's (0.02 t* against 0.01 t*), so the same model time takes half the steps.
  std::vector<std::pair<std::string, std::int64_t>> steps_per_method;
  double target_error = 0;           // relative stderr of mu_s at which a run stops (0: off)
  std::int64_t min_steps = 0;        // with target_error
  // Acceptance (issue 12): a run enters the table and the fits only if its steady state is
  // reliable and its averaging window holds >= min_window integrated autocorrelation
  // times of v_av. One that falls short is continued from its checkpoint up to max_steps
  // (0: no continuation, max_steps = steps); one still short is kept, flagged, counted.
  std::int64_t max_steps = 0;
  double min_window = 20;            // (tau_int of v_av): key min_window_correlation_times
  bool require_steady = true;        // key require_steady_state (false: demos, toy tests)
  int threads_per_run = 1;           // OpenMP threads of each run (fixed: reproducibility)
  double checkpoint_interval = 300;  // wall seconds between a run's checkpoints
  bool run_plots = false;            // per-run PNGs (series, profile, particles)
  std::filesystem::path output_directory;  // products; NAME.runs/ holds the run files
  std::string base_yaml;             // the `base` map (YAML text, may be empty)
  std::vector<std::pair<std::string, std::string>> per_method_yaml;  // method -> map text
  FitSettings fit;

  // The steps of one run of `method` (steps_per_method, else steps).
  std::int64_t steps_of(const std::string& method) const;
  // "150000 steps per run" or "pd 150000, sph 75000 steps per run".
  std::string steps_text() const;
};

// The campaign's scene keys, each described once (src/campaign/scene_parameters.cpp): the
// reader, the /campaign attributes of NAME.h5 and the README table come from them. The
// keys of the `fit` map are in their own table (over FitSettings).
const std::vector<engine::Parameter<CampaignScene>>& scene_parameters();
const std::vector<engine::Parameter<FitSettings>>& fit_parameters();

// Read a campaign scene. `file` names it in errors; relative `output_directory` is taken
// from `relative_to` (the scene file's folder; "" = the current directory). Throws
// InputError naming the file, the key, the value and the allowed range.
CampaignScene read_campaign_scene(const std::string& text, const std::string& file,
                                  const std::filesystem::path& relative_to = {});
CampaignScene load_campaign_scene(const std::filesystem::path& path);

// The concentrations used when a scene gives none: 0, 0.05, ..., 0.6 (§4, Fig. 3).
std::vector<double> default_concentrations();

// One run of a campaign.
struct RunSpec {
  std::size_t index = 0;       // position in the plan (the order runs are started)
  std::string group;           // the table it belongs to: the method ("pd"), or a case name
  std::string method;          // "pd", "sph"
  double concentration = 0;
  int realization = 1;         // 1 ... realizations
  std::uint64_t seed = 1;
  std::string file;            // result file name inside the runs folder
  // The complete scene of `suspension run` (no output key), read once when the run is
  // planned: scene.text is what its result file stores and what identifies the run.
  channel::RunScene scene;
  // Why the scene could not be read (its text and file are still set), or null. Such a run
  // fails when it is started, with this error, and is recorded as failed like any other
  // (a campaign at a small N whose discs do not fit at one c goes on with the others).
  std::exception_ptr scene_error;
  std::string label;           // "pd c=0.300 #2" for progress lines and messages
  std::int64_t max_steps = 0;  // continuation cap (CampaignScene::max_steps; 0: none)
  double min_window = 20;      // acceptance: window >= this many tau_int of v_av
  bool require_steady = true;  // acceptance: steady state reliable
};

// The seed of realization r (1-based) at concentration c: seed + (r - 1) + 100 round(1000 c).
// A function of c itself (not of its position in the list), so that adding concentrations
// or realizations to a campaign keeps every run already done; realizations <= 100.
std::uint64_t run_seed(std::uint64_t first_seed, double concentration, int realization);

// Every run of the campaign, realization-major (all concentrations of realization 1,
// then of 2, ...), so that an interrupted campaign has a table over the whole c range
// early; methods interleaved. Each run's scene is composed (the driver's keys the campaign
// owns, then `base` and `per_method` merged) and read here, once, into RunSpec::scene
// (RunSpec::scene_error when it cannot be). Registers the methods (register_methods()).
std::vector<RunSpec> plan_runs(const CampaignScene& scene);

// Set run.scene from the composed scene `text`, named "CAMPAIGN_FILE [run LABEL]" in its
// errors (run.scene_error when it cannot be read).
void read_scene_of(RunSpec& run, std::string text, const std::string& campaign_file);

// The folder of the run result files: OUTPUT/NAME.runs.
std::filesystem::path runs_directory(const CampaignScene& scene);

// Keys of a run scene that the campaign owns (rejected in base / per_method).
const std::vector<std::string>& campaign_owned_run_keys();

// The run of `method` at concentration c, realization r, as plan_runs makes it (index = `index`).
RunSpec compose_run(const CampaignScene& scene, const std::string& method, double c, int realization,
                    std::size_t index);

}  // namespace suspension::campaign
