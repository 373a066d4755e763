// The result file of a channel run (layout: README.md "The result file"). The same file
// is the checkpoint: it is rewritten completely, via a temporary file and a rename, at
// every checkpoint and at the end, so that it always holds one consistent state.
#pragma once

#include <suspension/run/estimates.hpp>
#include <suspension/run/run.hpp>
#include <suspension/engine/simulation.hpp>

#include <filesystem>
#include <string>

#include "disc_density.hpp"
#include "estimator.hpp"
#include "profile_accumulator.hpp"
#include "series.hpp"

namespace suspension::channel {

inline constexpr const char* result_format = "suspension-channel-result";
inline constexpr std::int64_t result_format_version = 1;

// Everything that goes into the file, by reference.
struct ResultContent {
  const RunOptions& options;
  const std::string& scene_text;
  const std::string& scene_name;
  int threads;
  const Simulation& simulation;
  const ChannelConstants& constants;
  const Series& series;
  const ProfileAccumulator& profile;
  const Estimates& estimates;
  const ProfileEstimate* profile_estimate;  // null while too few samples
  std::string status;                       // running | stopped | finished
  std::string message;
  double wall_seconds = 0;
  std::int64_t segments = 1;  // 1 + number of resumes
  std::int64_t snapshot_frames = 0;
  bool target_reached = false;
  std::string analysis_error;  // empty, or why the estimates could not be made
  double cpu_seconds = 0;      // CPU seconds of computing, all segments (NaN: not recorded)
  // Runs with discs: the density accumulator (checkpoint) and its estimate over the steady
  // window (disc_density.hpp); null without discs.
  const DiscDensityAccumulator* disc_density = nullptr;
  const HydrodynamicRadius* hydrodynamic = nullptr;
};

// Write the whole file atomically (temporary file + rename). On an exception the old
// file at `path` (the last checkpoint) is untouched.
void write_result_file(const std::filesystem::path& path, const ResultContent& content);

// Set /status to "failed" with `message` on the file at `path`, keeping everything else
// (the last checkpoint) as it is; atomic as well. No file: nothing to mark.
void mark_result_failed(const std::filesystem::path& path, const std::string& message,
                        std::int64_t step);

}  // namespace suspension::channel
