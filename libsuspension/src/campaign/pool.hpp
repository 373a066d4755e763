// The worker pool of one process (campaign.hpp "Parallelism"): each worker is a thread
// that runs one run of the plan through the channel driver (run_scene, or resume_run when
// the run's result file holds an unfinished run), with the campaign's stop flag and a
// progress callback that records how far the run is.
#pragma once

#include <suspension/campaign/scene.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace suspension::campaign::detail {

// write_failed: the run could not write its files (disk full, quota, permission): not a
// failure of the run (it keeps its last checkpoint and is resumed), but the campaign stops.
enum class RunEnd { finished, stopped, failed, write_failed };

struct Ended {
  std::size_t index = 0;
  RunEnd end = RunEnd::failed;
  std::string message;
};

struct Running {
  std::size_t index = 0;
  double fraction = 0;  // of the run's steps (or of its estimated wall time with a target error)
};

// What to do with a run's result file before starting the run.
enum class StartMode { fresh, resume };
// From the file state: no file (fresh), an unfinished run (resume); a failed run with
// retry (fresh, replacing it). Throws for a finished run or a foreign file.
StartMode start_mode(const std::filesystem::path& result);

class LocalPool {
 public:
  // Each run's scene (RunSpec::scene, read when the plan was made) names the campaign
  // scene and the run in its errors.
  LocalPool(const std::vector<RunSpec>& runs, std::filesystem::path runs_directory, int slots,
            std::function<bool()> stop_requested);
  ~LocalPool();  // waits for the workers (they stop at the next chunk when stop is requested)
  LocalPool(const LocalPool&) = delete;
  LocalPool& operator=(const LocalPool&) = delete;

  int slots() const { return slots_; }
  int free_slots() const;
  bool idle() const { return tasks_.empty(); }
  void start(std::size_t index);
  std::vector<Ended> reap();            // workers that have ended (joined)
  std::vector<Running> running() const;

 private:
  struct Task {
    std::size_t index = 0;
    std::thread thread;
    std::atomic<bool> done{false};
    mutable std::mutex mutex;
    double fraction = 0;
    RunEnd end = RunEnd::failed;
    std::string message;
  };
  void work(Task& task);

  const std::vector<RunSpec>& runs_;
  std::filesystem::path directory_;
  int slots_ = 1;
  std::function<bool()> stop_;
  std::list<std::unique_ptr<Task>> tasks_;
};

// Marker of a run that failed before it could write a result file (bad scene, placement).
std::filesystem::path failure_marker(const std::filesystem::path& result);

}  // namespace suspension::campaign::detail
