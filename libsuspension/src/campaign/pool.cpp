// The worker pool of one process (pool.hpp).
#include "pool.hpp"

#include <suspension/campaign/record.hpp>

#include <suspension/run/run.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <algorithm>
#include <chrono>

namespace suspension::campaign::detail {

std::filesystem::path failure_marker(const std::filesystem::path& result) {
  return result.parent_path() / (result.stem().string() + ".failed");
}

StartMode start_mode(const std::filesystem::path& result) {
  if (!std::filesystem::exists(result)) return StartMode::fresh;
  std::string status;
  try {
    status = h5::File::open_read(result).read_string("/status");
  } catch (const Error& e) {
    throw Error(result.string() + " exists but is not a readable result file of 'suspension run' (" + e.what() +
                "); move it away to start the run again");
  }
  // finished: only handed out again for a continuation (max_steps, issue 12)
  if (status == "running" || status == "stopped" || status == "finished") return StartMode::resume;
  if (status == "failed") return StartMode::fresh;  // only asked for with retry_failed
  throw Error(result.string() + ": status '" + status + "' cannot be started again");
}

LocalPool::LocalPool(const std::vector<RunSpec>& runs, std::filesystem::path runs_directory, int slots,
                     std::function<bool()> stop_requested)
    : runs_(runs),
      directory_(std::move(runs_directory)),
      slots_(std::max(1, slots)),
      stop_(std::move(stop_requested)) {}

LocalPool::~LocalPool() {
  for (auto& t : tasks_) {
    if (t->thread.joinable()) t->thread.join();
  }
}

int LocalPool::free_slots() const { return slots_ - static_cast<int>(tasks_.size()); }

void LocalPool::start(std::size_t index) {
  auto task = std::make_unique<Task>();
  task->index = index;
  Task& t = *task;
  tasks_.push_back(std::move(task));
  t.thread = std::thread([this, &t] { work(t); });
}

void LocalPool::work(Task& t) {
  const RunSpec& spec = runs_[t.index];
  const auto path = directory_ / spec.file;
  RunEnd end = RunEnd::failed;
  std::string message;
  try {
    channel::RunControl control;
    control.stop_requested = stop_;
    control.progress_interval = 1.0;
    control.progress = [&t](const channel::Progress& p) {
      double f = p.steps > 0 ? static_cast<double>(p.step) / static_cast<double>(p.steps) : 0.0;
      if (p.target_error > 0 && p.eta_seconds >= 0 && p.wall_seconds > 0) {
        f = std::max(f, p.wall_seconds / (p.wall_seconds + p.eta_seconds));
      }
      std::lock_guard<std::mutex> lock(t.mutex);
      t.fraction = std::clamp(f, 0.0, 1.0);
    };
    control.output = path;
    control.force = true;  // start_mode decided: nothing resumable is replaced
    const auto mode = start_mode(path);
    std::filesystem::remove(failure_marker(path));
    if (mode != StartMode::resume && spec.scene_error) std::rethrow_exception(spec.scene_error);
    auto outcome = mode == StartMode::resume
                       ? channel::resume_run(path, control)
                       : channel::run_scene(spec.scene, control);
    // Continuation (issue 12): a finished run that is not accepted (steady state not
    // reliable, or a window < min_window tau_int) is taken on from its final checkpoint,
    // step by step, up to max_steps; the decision depends only on the run's own file.
    while (outcome.status == channel::RunStatus::finished && spec.max_steps > 0) {
      const auto next = continuation_steps(read_run_record(path, spec), spec.max_steps, spec.min_window);
      if (next == 0) break;
      control.steps = next;
      outcome = channel::resume_run(path, control);
    }
    message = outcome.message;
    switch (outcome.status) {
      case channel::RunStatus::finished:
        end = RunEnd::finished;
        break;
      case channel::RunStatus::stopped:
        end = RunEnd::stopped;
        break;
      case channel::RunStatus::failed:
        end = RunEnd::failed;
        break;
    }
  } catch (const WriteError& e) {
    // Disk full, quota, permission: the run keeps its last checkpoint (or has no file)
    // and is resumed by the next campaign; no failure marker (it could not be written).
    end = RunEnd::write_failed;
    message = e.what();
  } catch (const std::exception& e) {
    end = RunEnd::failed;
    message = e.what();
    // No result file says why (the run failed before writing one): the marker does.
    try {
      write_text_atomically(failure_marker(path), message + "\n");
    } catch (const std::exception&) {
      // the message still reaches the campaign through `message`
    }
  }
  {
    std::lock_guard<std::mutex> lock(t.mutex);
    t.end = end;
    t.message = message;
  }
  t.done.store(true, std::memory_order_release);
}

std::vector<Ended> LocalPool::reap() {
  std::vector<Ended> out;
  for (auto it = tasks_.begin(); it != tasks_.end();) {
    Task& t = **it;
    if (!t.done.load(std::memory_order_acquire)) {
      ++it;
      continue;
    }
    t.thread.join();
    out.push_back({t.index, t.end, t.message});
    it = tasks_.erase(it);
  }
  return out;
}

std::vector<Running> LocalPool::running() const {
  std::vector<Running> out;
  for (const auto& t : tasks_) {
    std::lock_guard<std::mutex> lock(t->mutex);
    out.push_back({t->index, t->fraction});
  }
  return out;
}

}  // namespace suspension::campaign::detail
