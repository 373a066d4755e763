// The run loop of a channel simulation (run.hpp). The method advances in chunks that
// end on the sample grid (and on the profile's and the snapshots' grids), so that sampling, the health check,
// signals and checkpoints all happen between chunks at the same steps whether or not a
// run is interrupted: a resumed run repeats an uninterrupted one bit for bit.
#include <suspension/run/run.hpp>
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <omp.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>

#include "estimator.hpp"
#include "disc_density.hpp"
#include "h5md_writer.hpp"
#include "pictures.hpp"
#include "profile_accumulator.hpp"
#include "result_file.hpp"
#include "series.hpp"

namespace suspension::channel {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::finished:
      return "finished";
    case RunStatus::stopped:
      return "stopped";
    case RunStatus::failed:
      return "failed";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// CPU seconds of the run: at 1 thread the calling thread's CPU clock (exact also when a
// campaign runs several runs as threads of one process); with more OpenMP threads the
// process's CPU clock (all threads; inside a campaign it includes the other runs).
double cpu_seconds(int threads) {
  timespec t{};
  if (clock_gettime(threads == 1 ? CLOCK_THREAD_CPUTIME_ID : CLOCK_PROCESS_CPUTIME_ID, &t) != 0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The running analysis (progress line, adaptive stop) is redone at sample counts that
// depend only on the count: every 64 samples at first, then every 3-6% of the series
// (the stride is the largest power of two <= n/32). Deterministic, so the stop decision
// is the same after a resume; O(n log n) in total over a run (one analysis costs up to
// ~0.1 s: the steady-state search of analysis::detect_steady_state).
bool analysis_due(std::size_t samples) {
  if (samples < 16) return false;
  const std::size_t stride = std::max<std::size_t>(64, std::bit_floor(samples / 32));
  return samples % stride == 0;
}

std::int64_t next_multiple(std::int64_t step, std::int64_t interval) {
  return (step / interval + 1) * interval;
}

// Snapshot frames held in memory before a checkpoint is forced to write them out.
constexpr std::size_t max_buffered_snapshot_bytes = std::size_t{256} << 20;

std::filesystem::path default_output(const std::string& scene_name) {
  const std::filesystem::path scene(scene_name);
  if (scene_name.empty() || scene_name.front() == '<') return "run.h5";
  return scene.stem().string() + ".h5";
}

std::filesystem::path sibling(const std::filesystem::path& output, const std::string& suffix) {
  return output.parent_path() / (output.stem().string() + suffix);
}

class Driver {
 public:
  explicit Driver(const RunControl& control) : control_(control) {}
  RunOutcome start(const RunScene& scene);
  RunOutcome resume(const std::filesystem::path& result);

 private:
  void build(std::optional<int> checkpoint_threads);  // from scene_
  void open_snapshots(std::int64_t committed_frames);
  RunOutcome loop();
  void take_sample();           // the series (and the profile when it is due at this step)
  void take_profile_sample();   // the profile alone
  double wall() const { return wall_before_ + seconds_since(segment_start_); }
  double cpu() const { return cpu_before_ + cpu_seconds(threads_) - segment_cpu_start_; }
  void start_segment() {
    segment_start_ = Clock::now();
    segment_cpu_start_ = cpu_seconds(threads_);
    segment_started_ = true;
  }
  double sample_time() const { return sim_->time_step() * static_cast<double>(options_.sample_interval); }
  // The checkpoint: snapshots, then the result file. A failed write throws WriteError
  // saying what is left on disk.
  void write(const std::string& status, const std::string& message, Estimates& estimates,
             std::optional<ProfileEstimate>& profile);
  void write_files(const std::string& status, const std::string& message, Estimates& estimates,
                   std::optional<ProfileEstimate>& profile);
  RunOutcome outcome(RunStatus status, const std::string& message, const Estimates& estimates) const;
  RunOutcome finish();
  RunOutcome fail(const std::string& message);
  void report_progress();
  bool target_reached(const Estimates& e) const;
  std::string non_finite_sample() const;  // "v_av = nan" when the last sample is broken
  Estimates analyse_series();

  const RunControl& control_;
  RunOptions options_;
  RunScene scene_;  // typed; its text is provenance only
  std::filesystem::path output_;
  int threads_ = 1;
  std::unique_ptr<Simulation> sim_;
  ChannelConstants constants_;
  Series series_;
  ProfileAccumulator profile_;
  DiscDensityAccumulator density_;  // runs with discs: the hydrodynamic radius (passive)
  std::optional<H5mdWriter> snapshots_;
  double wall_before_ = 0;  // wall seconds of the earlier segments
  double cpu_before_ = 0;   // CPU seconds of the earlier segments (NaN: not recorded)
  double segment_cpu_start_ = 0;
  bool segment_started_ = false;
  std::int64_t segments_ = 1;
  std::int64_t checkpoint_step_ = -1;  // step of the checkpoint in output_ (-1: none written)
  Clock::time_point segment_start_ = Clock::now(), last_checkpoint_ = Clock::now(),
                    last_progress_ = Clock::now();
  std::int64_t progress_step_ = 0;
  double rate_ = 0;
  Estimates running_;  // the last scheduled (deterministic) analysis
  bool target_reached_ = false;
  std::string analysis_error_;  // why the last analysis failed (written to /result)
};

void Driver::build(std::optional<int> checkpoint_threads) {
  options_ = scene_.options;
  if (control_.steps) options_.steps = *control_.steps;
  threads_ = control_.threads ? *control_.threads : checkpoint_threads ? *checkpoint_threads : options_.threads;
  if (threads_ <= 0) threads_ = omp_get_num_procs();
  omp_set_num_threads(threads_);
  CommonOptions common;
  common.seed = options_.seed;
  common.threads = threads_;
  sim_ = build_simulation(scene_.method, common);
  constants_ = sim_->constants();
  if (!(constants_.length > 0)) throw Error("method '" + options_.method + "' reports a channel width L <= 0");
  if (constants_.discs > 0 && constants_.particle_distance > 0 && constants_.disc_ring_radius > 0) {
    DiscDensityGeometry g;
    g.length = constants_.length;
    g.distance = constants_.particle_distance;
    g.ring_radius = constants_.disc_ring_radius;
    density_ = DiscDensityAccumulator(g);
  }
}

void Driver::open_snapshots(std::int64_t committed_frames) {
  if (options_.snapshot_interval <= 0) return;
  auto file = options_.snapshot_file.empty() ? sibling(output_, ".h5md") : options_.snapshot_file;
  if (file.is_relative() && !options_.snapshot_file.empty()) file = output_.parent_path() / file;
  options_.snapshot_file = file;
  snapshots_.emplace(file, committed_frames);
}

RunOutcome Driver::start(const RunScene& scene) {
  scene_ = scene;
  build(std::nullopt);
  output_ = control_.output ? *control_.output
                            : !options_.output.empty() ? options_.output : default_output(scene_.file);
  if (std::filesystem::exists(output_) && !control_.force) {
    std::string status;
    try {
      status = h5::File::open_read(output_).read_string("/status");
    } catch (const Error&) {
      // not a result file: replaced
    }
    if (status == "running" || status == "stopped") {
      throw Error(output_.string() + " holds an unfinished run (status " + status +
                  "); continue it with 'suspension run --resume " + output_.string() +
                  "', or replace it with --force");
    }
  }
  open_snapshots(0);
  start_segment();
  take_sample();  // the initial state, t = 0
  if (snapshots_ && options_.snapshot_interval > 0) snapshots_->add(0, sim_->time(), sim_->snapshot());
  Estimates e;
  std::optional<ProfileEstimate> p;
  write("running", "", e, p);  // a resumable file from the start; a bad output path fails now
  return loop();
}

RunOutcome Driver::resume(const std::filesystem::path& result) {
  output_ = result;
  std::int64_t frames = 0;
  {
    auto f = h5::File::open_read(result);
    if (!f.has_attribute("/", "format") || f.attribute_string("/", "format") != result_format) {
      throw Error(result.string() + " is not a result file of 'suspension run'");
    }
    auto status = f.read_string("/status");
    // A continuation: a finished run taken on to a later last step (RunControl::steps).
    if (status == "finished" && control_.steps && *control_.steps > f.attribute_int("/status", "step")) {
      status = "stopped";
    }
    if (status == "finished") {
      RunOutcome done;
      done.status = RunStatus::finished;
      done.result = result;
      done.message = "the run had already finished; nothing to do";
      done.steps = f.attribute_int("/status", "step");
      done.estimates.viscosity = f.read_scalar("/result/viscosity");
      done.estimates.viscosity_stderr = f.read_scalar("/result/viscosity_stderr");
      return done;
    }
    if (status == "failed") {
      throw Error(result.string() + ": the run failed (" + f.attribute_string("/status", "message") +
                  "); a resume from its last checkpoint (step " +
                  std::to_string(f.attribute_int("/checkpoint/driver", "step")) +
                  ") would fail again the same way");
    }
    if (status != "running" && status != "stopped") {
      throw Error(result.string() + ": unknown /status '" + status + "'");
    }
    // The edge of a resume: the scene as the run stored it, read again.
    scene_ = read_run_scene(f.read_string("/scene"), f.attribute_string("/scene", "file"));
    const std::string d = "/checkpoint/driver";
    build(static_cast<int>(f.attribute_int(d, "threads")));
    // A continued run keeps its extended last step through later interruptions.
    if (!control_.steps && f.has_attribute(d, "steps")) options_.steps = std::max(options_.steps, f.attribute_int(d, "steps"));
    sim_->read_checkpoint(f, "/checkpoint/simulation");
    series_ = Series::read(f, "/series");
    profile_ = ProfileAccumulator::read(f, "/checkpoint/profile");
    // Result files of earlier commits have no density accumulator: it starts empty.
    if (density_.enabled() && f.exists("/checkpoint/disc_density")) {
      density_ = DiscDensityAccumulator::read(f, "/checkpoint/disc_density");
    }
    wall_before_ = f.attribute_double(d, "wall_seconds");
    cpu_before_ = f.has_attribute(d, "cpu_seconds") ? f.attribute_double(d, "cpu_seconds")
                                                     : std::numeric_limits<double>::quiet_NaN();
    segments_ = f.attribute_int(d, "segments") + 1;
    frames = f.attribute_int(d, "snapshot_frames");
    const auto step = f.attribute_int(d, "step");
    checkpoint_step_ = step;
    if (sim_->step_count() != step) {
      throw Error(result.string() + ": the method's checkpoint is at step " + std::to_string(sim_->step_count()) +
                  ", the driver's at step " + std::to_string(step));
    }
    if (static_cast<std::int64_t>(series_.size()) != f.attribute_int(d, "samples")) {
      throw Error(result.string() + ": /series does not match the checkpoint");
    }
  }
  open_snapshots(frames);
  if (series_.size() >= 16) running_ = analyse_series();
  return loop();
}

void Driver::take_sample() {
  const auto sample = sim_->sample();
  series_.append(sim_->step_count(), wall(), cpu(), sample);
  if (sim_->step_count() % options_.profile_every() == 0) take_profile_sample();
  // The density measurement reads a snapshot: it never changes the simulation's state.
  const auto index = static_cast<std::int64_t>(series_.size()) - 1;
  if (density_.due(index)) density_.add(index, sim_->snapshot());
}

// A profile sample carries the index of the series sample at or after its step (the steady
// window, found on the series, selects the profile blocks by that index): the last series
// sample when one was taken at this step, else the next one.
void Driver::take_profile_sample() {
  if (profile_.bins() == 0) profile_ = ProfileAccumulator(constants_.length, options_.profile_bins);
  sim_->add_to_profile(profile_.current());
  const bool series_here = sim_->step_count() % options_.sample_interval == 0;
  const auto size = static_cast<std::int64_t>(series_.size());
  profile_.end_sample(series_here ? size - 1 : size);
}

bool Driver::target_reached(const Estimates& e) const {
  return options_.target_error > 0 && sim_->step_count() >= options_.min_steps && e.steady &&
         e.error_reliable && e.relative_error() <= options_.target_error;
}

RunOutcome Driver::loop() {
  // A fresh run's segment began before its first sample (wall and CPU clocks continuous
  // from it); a resumed run's begins here.
  if (!segment_started_) start_segment();
  segment_started_ = false;
  last_checkpoint_ = last_progress_ = segment_start_;
  progress_step_ = sim_->step_count();
  omp_set_num_threads(threads_);
  while (sim_->step_count() < options_.steps) {
    const auto step = sim_->step_count();
    auto next = next_multiple(step, options_.sample_interval);
    next = std::min(next, next_multiple(step, options_.profile_every()));
    if (snapshots_) next = std::min(next, next_multiple(step, options_.snapshot_interval));
    next = std::min(next, options_.steps);
    try {
      sim_->advance(next - step);
      sim_->check_health();
    } catch (const Error& e) {
      return fail(std::string("the simulation broke down between steps ") + std::to_string(step) + " and " +
                  std::to_string(next) + ": " + e.what());
    }
    if (sim_->step_count() != next) {
      throw Error("method '" + options_.method + "' advanced to step " + std::to_string(sim_->step_count()) +
                  " instead of " + std::to_string(next));
    }
    if (next % options_.sample_interval != 0 && next % options_.profile_every() == 0) take_profile_sample();
    if (next % options_.sample_interval == 0) {
      take_sample();
      if (const auto bad = non_finite_sample(); !bad.empty()) {
        return fail("the simulation broke down between steps " + std::to_string(step) + " and " +
                    std::to_string(next) + ": the sample at step " + std::to_string(next) + " has " + bad);
      }
      if (analysis_due(series_.size())) {
        running_ = analyse_series();
        if (target_reached(running_)) {
          target_reached_ = true;
          break;
        }
      }
    }
    if (snapshots_ && next % options_.snapshot_interval == 0) {
      snapshots_->add(next, sim_->time(), sim_->snapshot());
    }
    if (control_.stop_requested && control_.stop_requested()) {
      Estimates e;
      std::optional<ProfileEstimate> p;
      write("stopped", "stopped on request at step " + std::to_string(next), e, p);
      report_progress();
      return outcome(RunStatus::stopped, "stopped on request at step " + std::to_string(next) +
                                             "; continue with 'suspension run --resume " + output_.string() + "'",
                     e);
    }
    if (seconds_since(last_checkpoint_) >= options_.checkpoint_interval ||
        (snapshots_ && snapshots_->buffered_bytes() > max_buffered_snapshot_bytes)) {
      Estimates e;
      std::optional<ProfileEstimate> p;
      write("running", "", e, p);
    }
    if (control_.progress && seconds_since(last_progress_) >= control_.progress_interval) report_progress();
  }
  return finish();
}

std::string Driver::non_finite_sample() const {
  const auto last = series_.size() - 1;
  const std::pair<const char*, double> values[] = {
      {"v_av", series_.v_av[last]},
      {"kinetic_energy", series_.kinetic_energy[last]},
      {"potential_energy", series_.potential_energy[last]},
      {"temperature", series_.temperature[last]}};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) return std::string(name) + " = " + std::to_string(value);
  }
  return "";
}

Estimates Driver::analyse_series() {
  // The analysis must not end a run: a failure is recorded and the estimates stay empty.
  try {
    return estimate_from_series(series_, constants_, sample_time());
  } catch (const Error& e) {
    analysis_error_ = e.what();
    Estimates empty;
    empty.density = constants_.density;
    return empty;
  }
}

void Driver::write(const std::string& status, const std::string& message, Estimates& estimates,
                   std::optional<ProfileEstimate>& profile) {
  try {
    write_files(status, message, estimates, profile);
  } catch (const WriteError& e) {
    // Disk full, quota, permission: the files on disk are those of the last checkpoint
    // (every write is atomic), so the run can be resumed from it once there is space.
    if (checkpoint_step_ < 0 && snapshots_ && snapshots_->frames() > 0) {
      // A fresh run without any result file leaves no trajectory either (the next start
      // would replace it anyway).
      std::error_code ignored;
      std::filesystem::remove(snapshots_->path(), ignored);
    }
    const std::string state =
        checkpoint_step_ >= 0 ? output_.string() + " is intact at its last checkpoint (step " +
                                    std::to_string(checkpoint_step_) + ")"
                              : "no result file was written";
    throw WriteError(std::string(e.what()) + "; " + state, e.file(), e.error_number());
  }
}

void Driver::write_files(const std::string& status, const std::string& message, Estimates& estimates,
                         std::optional<ProfileEstimate>& profile) {
  if (snapshots_) snapshots_->flush();
  analysis_error_.clear();
  estimates = analyse_series();
  const double inefficiency =
      2 * estimates.correlation_time / (sim_->time_step() * static_cast<double>(options_.profile_every()));
  try {
    profile = estimate_from_profile(estimates, profile_, constants_, options_.profile_fit_margin, inefficiency);
  } catch (const Error& e) {
    analysis_error_ += std::string(analysis_error_.empty() ? "" : "; ") + "profile: " + e.what();
    profile.reset();
  }
  std::optional<HydrodynamicRadius> hydrodynamic;
  if (density_.enabled()) {
    // The steady window of v_av; before it is known, the second half of the series.
    const auto first = estimates.steady_start_sample >= 0 ? estimates.steady_start_sample
                                                          : static_cast<std::int64_t>(series_.size() / 2);
    try {
      hydrodynamic = density_.estimate(first);
    } catch (const Error& e) {
      analysis_error_ += std::string(analysis_error_.empty() ? "" : "; ") + "disc density: " + e.what();
    }
  }
  ResultContent content{options_,
                              scene_.text,
                              scene_.file,
                              threads_,
                              *sim_,
                              constants_,
                              series_,
                              profile_,
                              estimates,
                              profile ? &*profile : nullptr,
                              status,
                              message,
                              wall(),
                              segments_,
                              snapshots_ ? snapshots_->frames() : 0,
                              target_reached_,
                              analysis_error_,
                              cpu()};
  if (density_.enabled()) content.disc_density = &density_;
  if (hydrodynamic) content.hydrodynamic = &*hydrodynamic;
  write_result_file(output_, content);
  checkpoint_step_ = sim_->step_count();
  last_checkpoint_ = Clock::now();
}

RunOutcome Driver::outcome(RunStatus status, const std::string& message, const Estimates& estimates) const {
  RunOutcome o;
  o.status = status;
  o.message = message;
  o.result = output_;
  o.steps = sim_->step_count();
  o.wall_seconds = wall();
  o.particles = constants_.fluid_particles;
  o.target_reached = target_reached_;
  o.estimates = estimates;
  return o;
}

RunOutcome Driver::finish() {
  Estimates e;
  std::optional<ProfileEstimate> p;
  const std::string message = target_reached_
                                  ? "target error reached at step " + std::to_string(sim_->step_count())
                                  : "all " + std::to_string(options_.steps) + " steps done";
  write("finished", message, e, p);
  running_ = e;  // the last progress line shows the final analysis
  report_progress();
  std::string warnings;
  if (options_.plots) {
    // A missing or failing gnuplot must not lose a finished run: the pictures are extra.
    try {
      if (plot::available()) {
        plot_series(series_, e, sibling(output_, "-series.png"));
        if (p) plot_profile(*p, e, sibling(output_, "-profile.png"));
        plot_particles(sim_->snapshot(), scene_.file + ", step " + std::to_string(sim_->step_count()),
                       control_.particles_png.empty() ? sibling(output_, "-particles.png") : control_.particles_png);
      } else {
        warnings = "; no PNGs: gnuplot with the pngcairo terminal is not available";
      }
    } catch (const WriteError& error) {
      // A picture that cannot be written (disk full, quota, permission) ends the command
      // with status 1 like every failed write; the finished result file is kept.
      throw WriteError(std::string(error.what()) + " (the run finished: " + output_.string() + " holds its result)",
                       error.file(), error.error_number());
    } catch (const Error& error) {
      warnings = std::string("; PNGs not written: ") + error.what();
    }
  } else if (!control_.particles_png.empty()) {
    plot_particles(sim_->snapshot(), scene_.file + ", step " + std::to_string(sim_->step_count()),
                   control_.particles_png);
  }
  if (!analysis_error_.empty()) warnings += "; the analysis failed: " + analysis_error_;
  return outcome(RunStatus::finished, message + warnings, e);
}

RunOutcome Driver::fail(const std::string& message) {
  try {
    mark_result_failed(output_, message, sim_->step_count());
  } catch (const WriteError& e) {
    throw WriteError(message + "; and the failure could not be recorded: " + e.what(), e.file(), e.error_number());
  }
  report_progress();
  Estimates e = running_;
  return outcome(RunStatus::failed, message + " (" + output_.string() + " keeps the last checkpoint)", e);
}

void Driver::report_progress() {
  if (!control_.progress) return;
  const double dt = seconds_since(last_progress_);
  const auto step = sim_->step_count();
  if (dt > 0 && step > progress_step_) rate_ = static_cast<double>(step - progress_step_) / dt;
  last_progress_ = Clock::now();
  progress_step_ = step;
  Progress p;
  p.step = step;
  p.steps = options_.steps;
  p.time = sim_->time();
  p.wall_seconds = wall();
  p.steps_per_second = rate_;
  p.particles = constants_.fluid_particles;
  p.target_error = options_.target_error;
  p.estimates = running_;
  if (rate_ > 0) {
    p.eta_seconds = static_cast<double>(options_.steps - step) / rate_;
    // With a target error: the steady window must grow by (error/target)^2 (error ~ 1/sqrt(n)).
    const double rel = running_.relative_error();
    if (options_.target_error > 0 && running_.steady && std::isfinite(rel) && rel > options_.target_error) {
      const double more = static_cast<double>(running_.steady_samples) *
                          ((rel / options_.target_error) * (rel / options_.target_error) - 1.0) *
                          static_cast<double>(options_.sample_interval);
      p.eta_seconds = std::min(p.eta_seconds,
                               std::max(more, static_cast<double>(options_.min_steps - step)) / rate_);
    }
  }
  control_.progress(p);
}

}  // namespace

RunOutcome run_scene(const RunScene& scene, const RunControl& control) {
  Driver driver(control);
  return driver.start(scene);
}

RunOutcome run_scene(const std::string& scene_text, const std::string& scene_name, const RunControl& control) {
  return run_scene(read_run_scene(scene_text, scene_name), control);
}

RunOutcome resume_run(const std::filesystem::path& result, const RunControl& control) {
  Driver driver(control);
  return driver.resume(result);
}

}  // namespace suspension::channel
