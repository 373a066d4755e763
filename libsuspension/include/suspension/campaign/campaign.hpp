// Running a campaign (issue 6): every run of the plan (scene.hpp) through the channel run
// driver (channel::run_scene / resume_run), in parallel, resumable, optionally spread over
// MPI ranks, with the products written at the end (table.hpp, error_vs_cost.hpp).
//
// Parallelism. Runs go to a pool of worker threads; each calls run_scene with the
// campaign's fixed threads_per_run (OpenMP inside the run), and the pool has
// max(1, cores / threads_per_run) workers so that runs x threads <= cores. Under
// `mpirun -n K` (Open MPI; detected from the environment), rank 0 keeps the plan, the lock
// and the campaign file and hands runs to the ranks as they ask for them (rank 0 runs some
// itself); the other ranks write only their runs' own result files (a shared file system
// is assumed, as for any resumable cluster job). A run's result depends only on its scene
// (seed, N, steps, threads), never on which rank or worker ran it or when: the table is
// the same for any K.
//
// Resumability. Each run's result file (NAME.runs/<method>-c<c>-r<k>.h5) is its
// checkpoint, rewritten atomically by the driver every checkpoint_interval; NAME.h5 is
// rewritten atomically after every finished run. Started again after a crash or kill -9,
// a campaign keeps every finished run, resumes every unfinished one from its last
// checkpoint, starts the rest, and ends with the same table. A failed run (blow-up,
// impossible placement) is kept as failed (marker NAME.runs/<run>.failed) and not retried
// unless asked. NAME.lock (flock) refuses a second campaign on the same file.
#pragma once

#include <suspension/campaign/error_vs_cost.hpp>
#include <suspension/campaign/scene.hpp>
#include <suspension/campaign/table.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace suspension::campaign {

// Where a campaign is, for a progress display (about once a second on rank 0).
struct CampaignProgress {
  std::size_t total = 0, finished = 0, failed = 0, running = 0;
  double fraction_done = 0;     // (finished + failed + sum of running fractions) / total
  double eta_seconds = -1;      // < 0: unknown
  double elapsed_seconds = 0;   // of this session
  std::vector<std::string> running_labels;  // "pd c=0.300 #2 41%"
  std::string current;          // the concentration(s) being computed, "c = 0.30, 0.35"
  // mu0_from: which borrowed c = 0 runs are not finished yet ("mu0 from NAME: r2 not finished
  // (...)"; "" when all are, or without mu0_from). total, finished, the ETA: the planned runs only.
  std::string note;
};

struct CampaignControl {
  int cores = 0;                     // cores of this machine to fill (0: all hardware threads)
  std::function<bool()> stop_requested;  // true: runs checkpoint and stop, the campaign ends "stopped"
  std::function<void(const CampaignProgress&)> progress;  // rank 0 only
  bool retry_failed = false;         // start failed runs again
  bool products = true;              // write the products at the end (false: NAME.h5 only)
  bool use_mpi = true;               // spread over MPI ranks when launched by mpirun
};

struct CampaignOutcome {
  bool complete = false;             // every run ended (finished or failed)
  bool stopped = false;              // ended on stop_requested
  bool writer = true;                // false on MPI ranks other than 0 (they write no products)
  std::size_t runs = 0, finished = 0, failed = 0, ran_now = 0;
  int rank = 0, ranks = 1, workers = 1, threads_per_run = 1;
  double cpu_seconds = 0;            // of all finished runs (the campaign's compute)
  CampaignProducts products;
  std::vector<std::pair<std::string, std::filesystem::path>> made;  // what was written
  std::vector<std::string> failures; // "pd c=0.600 #3: message"
  std::string report;                // the table and fits as text
  std::string mu0_note;              // BorrowedMu0::note of the products ("" = none missing)
};

// Run (or continue) a campaign. Throws suspension::Error for a locked campaign, run files
// that do not belong to this scene, or bad input; failures of single runs are recorded.
CampaignOutcome run_campaign(const CampaignScene& scene, const CampaignControl& control);
// Register the channel methods this build has (PD, SPH) with the channel registry, once
// (thread-safe; every caller that builds runs from scenes calls it: run, campaign, extremes).
void register_methods();

// Rebuild the products from the run files without running anything (any state).
CampaignOutcome rebuild_products(const CampaignScene& scene);

// The progress line on stderr ("\r"-refreshed on a terminal, a line every 10 s otherwise).
std::function<void(const CampaignProgress&)> stderr_campaign_progress(const std::string& name);
std::string summary(const CampaignOutcome& outcome);

// The embedded demo campaign (PD only, small N, few concentrations; about 2-3 minutes on
// 2 cores): its scene text, and a function that runs it into `out_dir` (products named
// demo-campaign.*) and returns what it made. For the `suspension demo` pipeline.
std::string demo_campaign_scene();
CampaignOutcome run_demo_campaign(const std::filesystem::path& out_dir, const CampaignControl& control = {});

// The number of hardware threads (std::thread::hardware_concurrency, at least 1).
int hardware_cores();
// True when built with MPI (then `mpirun -n K` spreads a campaign over K ranks).
bool mpi_available();

}  // namespace suspension::campaign
