// Helpers of the channel driver tests: a private temporary directory and mock scenes.
#pragma once

#include <suspension/run/run.hpp>

#include <filesystem>
#include <string>

namespace suspension::testing {

class TempDirectory {
 public:
  TempDirectory();
  ~TempDirectory();
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Files in the directory (names), sorted.
  std::string listing() const;

 private:
  std::filesystem::path path_;
};

// A mock scene: `extra` (YAML lines) is appended; `mock` lines go under `mock:`.
std::string mock_scene(const std::string& extra = "", const std::string& mock = "");

// Two finished result files agree bit for bit in the series, the profile and the results
// (gtest assertions).
void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b);

// Quiet control with the output at `output`.
channel::RunControl quiet_control(const std::filesystem::path& output);

}  // namespace suspension::testing
