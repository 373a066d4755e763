// The run driver of the channel simulations (issue 3, "What a run produces"): it reads
// the driver's scene keys, builds the method through the registry (simulation.hpp),
// advances it in chunks aligned with the sample grid, samples the series and the profile,
// shows progress, checkpoints on request and every `checkpoint_interval` wall seconds,
// stops on a target error, and writes the result file (layout: src/run/README.md).
//
//   channel::RunControl control;
//   control.stop_requested = [] { return channel::stop_signal_received(); };
//   auto scene   = channel::read_run_scene(scene_text, "scene.yaml");  // the edge: YAML once
//   auto outcome = channel::run_scene(scene, control);
//   auto again   = channel::resume_run("scene.h5", control);
//
// Same scene, seed and thread count => the same series, bit for bit, whether or not the
// run was interrupted and resumed in between.
#pragma once

#include <suspension/run/estimates.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/engine/parameter_table.hpp>
#include <suspension/engine/simulation.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace suspension::channel {

// The keys of a scene that the driver owns (every other key belongs to the method).
struct RunOptions {
  std::string method;                  // "pd", "sph": one of registered_methods()
  std::int64_t steps = 2000000;        // total integrator steps (the paper's s_max = 2e6)
  std::uint64_t seed = 1;              // initial conditions (placement, random velocities)
  int threads = 1;                     // OpenMP threads (0 in the scene: all cores)
  double target_error = 0;             // stop when stderr(mu_s)/mu_s <= this (0: off)
  std::int64_t min_steps = 0;          // ... but never before this many steps
  std::int64_t sample_interval = 10;   // steps between samples of the series (and of the profile)
  std::int64_t profile_interval = 0;   // steps between samples of the profile (0: sample_interval)
  std::int64_t profile_every() const { return profile_interval > 0 ? profile_interval : sample_interval; }
  int profile_bins = 50;               // bins of the profile across the channel
  double profile_fit_margin = 0.05;    // fraction of L at each wall left out of the curvature fit
  double checkpoint_interval = 300;    // wall seconds between checkpoints
  std::int64_t snapshot_interval = 0;  // steps between H5MD frames (0: no snapshots)
  std::filesystem::path snapshot_file; // H5MD file (default: result stem + ".h5md")
  std::filesystem::path output;        // result file (default: scene stem + ".h5")
  bool plots = true;                   // PNGs next to the result at the end
};

// The driver's scene keys, each described once (key, units, range, default, meaning, its
// /parameters/driver attribute): the reader, the attributes and the README table
// (src/run/README.md "Scene keys of the driver") come from it.
const std::vector<engine::Parameter<RunOptions>>& run_option_parameters();

// Read the driver's keys from `scene` (the method's factory reads the rest; finish()
// afterwards rejects unknown keys). Errors name the file, the key, the value and the range.
RunOptions read_run_options(yaml::Reader& scene);

// A scene of `suspension run`, read once at the edge (issue 13: typed run specifications):
// the driver's keys, the method's keys in the method's own struct, and the text as written,
// which is only provenance (the result file's /scene, from which a resume reads it again)
// and identity (the campaign's plan hash). The campaign plans its runs as RunScenes and
// hands them to its pool and ranks; nothing below this line parses YAML again.
struct RunScene {
  std::string file;            // where it came from: errors, the default output name
  std::string text;            // the scene as written
  RunOptions options;          // the driver's keys
  MethodParameters method;     // the method's keys (options.method names the method)
};

// Read a scene: the driver's keys, the method's, then unknown keys are errors. Throws
// InputError naming the file, the key, the value and the allowed range. The methods must be
// registered (campaign::register_methods()).
RunScene read_run_scene(const std::string& text, const std::string& file);

// Where the run is, handed to RunControl::progress about once a second.
struct Progress {
  std::int64_t step = 0, steps = 0;
  double time = 0;              // simulation time
  double wall_seconds = 0;      // of computing in this run, over all segments
  double steps_per_second = 0;  // over the last progress interval
  double eta_seconds = -1;      // to the end (steps or target error); < 0 unknown
  std::int64_t particles = 0;   // mobile fluid particles + discs (for particle-steps/s)
  double target_error = 0;
  Estimates estimates;          // running estimate (steady == false while relaxing)
};

struct RunControl {
  // Polled between chunks; true stops the run with a checkpoint (status "stopped").
  std::function<bool()> stop_requested;
  // Called about every `progress_interval` wall seconds, and once at the end.
  std::function<void(const Progress&)> progress;
  double progress_interval = 1.0;
  // Override of the scene's `threads` (the series is bit-identical only for equal counts).
  std::optional<int> threads;
  // Override of the scene's `steps` (the last step). With resume_run it continues a run:
  // a `finished` run whose last step is below this is taken up from its final checkpoint
  // and runs on to this step, as if its scene had said so from the start (issue 12: a
  // campaign's continuation of runs whose window is too short, up to `max_steps`).
  std::optional<std::int64_t> steps;
  // Override of the scene's `output` (run_scene only).
  std::optional<std::filesystem::path> output;
  // run_scene refuses to replace an unfinished run (status running or stopped) at the
  // output path unless this is set (it would lose resumable work).
  bool force = false;
  // Override of the particle picture (Fig. 2 left) path; empty: the default next to the result.
  std::filesystem::path particles_png;
};

enum class RunStatus { finished, stopped, failed };
const char* to_string(RunStatus status);

struct RunOutcome {
  RunStatus status = RunStatus::finished;
  std::string message;                 // why it stopped or failed
  std::filesystem::path result;        // the result file
  std::int64_t steps = 0;              // step count reached
  double wall_seconds = 0;             // of computing, over all segments
  std::int64_t particles = 0;
  bool target_reached = false;
  Estimates estimates;
};

// Run a scene from the beginning. Bad input throws InputError; a blow-up returns status
// failed (the result file keeps the last checkpoint, /status says why).
RunOutcome run_scene(const RunScene& scene, const RunControl& control);
// The same from its text: read_run_scene(scene_text, scene_name), then run_scene.
// `scene_name` is the file it came from (errors, the default output name).
RunOutcome run_scene(const std::string& scene_text, const std::string& scene_name,
                     const RunControl& control);
// Continue a run from its result file (status running or stopped). A finished run
// returns at once; a failed run is refused (it would fail again, deterministically).
RunOutcome resume_run(const std::filesystem::path& result, const RunControl& control);

// SIGINT/SIGTERM handlers that only set a flag (async-signal-safe); the driver acts on it
// between chunks. Installed for the lifetime of the guard; the previous handlers return
// afterwards.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static bool received();   // a signal arrived since installation
  static int last_signal();  // which one (0: none)
};

// The progress line on stderr ("\r"-refreshed on a terminal, a line every 10 s otherwise)
// and the final summary.
std::function<void(const Progress&)> stderr_progress();
std::string summary(const RunOutcome& outcome);

}  // namespace suspension::channel
