#include "test_support.hpp"

#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <gtest/gtest.h>

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace suspension::testing {

TempDirectory::TempDirectory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "suspension-channel-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw Error("cannot create a temporary directory");
  path_ = pattern;
}

TempDirectory::~TempDirectory() {
  // SUSPENSION_KEEP_TEST_FILES=1 keeps the files for a look (the path is printed).
  if (const char* keep = std::getenv("SUSPENSION_KEEP_TEST_FILES"); keep && *keep == '1') {
    std::fprintf(stderr, "kept %s\n", path_.c_str());
    return;
  }
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDirectory::listing() const {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(path_)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const auto& n : names) text += n + " ";
  return text;
}

std::string mock_scene(const std::string& extra, const std::string& mock) {
  // Defaults, overridden by top-level keys of `extra` (YAML would keep the first of two
  // equal keys, silently).
  std::vector<std::pair<std::string, std::string>> lines = {
      {"method", "mock"}, {"steps", "20000"}, {"seed", "7"}, {"sample_interval", "10"},
      {"profile_bins", "20"}, {"plots", "false"}};
  std::string rest;
  std::size_t begin = 0;
  while (begin < extra.size()) {
    auto end = extra.find('\n', begin);
    if (end == std::string::npos) end = extra.size();
    const std::string line = extra.substr(begin, end - begin);
    begin = end + 1;
    const auto colon = line.find(':');
    bool replaced = false;
    if (colon != std::string::npos && !line.empty() && line[0] != ' ') {
      for (auto& [key, value] : lines) {
        if (key == line.substr(0, colon)) {
          value = line.substr(colon + 1);
          while (!value.empty() && value.front() == ' ') value.erase(value.begin());
          replaced = true;
        }
      }
    }
    if (!replaced) rest += line + "\n";
  }
  std::string scene;
  for (const auto& [key, value] : lines) scene += key + ": " + value + "\n";
  scene += rest;
  if (!mock.empty()) scene += "mock:\n" + mock;
  return scene;
}

// Two finished result files agree bit for bit (NaN included) in the series, the steady
// profile and the results: all but the wall-clock data.
void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  auto fa = h5::File::open_read(a), fb = h5::File::open_read(b);
  EXPECT_EQ(fa.read_string("/status"), "finished");
  EXPECT_EQ(fb.read_string("/status"), "finished");
  for (const char* name : {"/series/time", "/series/v_av", "/series/kinetic_energy", "/series/potential_energy",
                           "/series/temperature", "/series/momentum_x", "/series/momentum_y", "/profile/vx",
                           "/profile/vx_stderr", "/profile/temperature"}) {
    const auto va = fa.read_doubles(name), vb = fb.read_doubles(name);
    ASSERT_EQ(va.size(), vb.size()) << name;
    for (std::size_t i = 0; i < va.size(); ++i) {
      ASSERT_EQ(std::memcmp(&va[i], &vb[i], sizeof(double)), 0) << name << "[" << i << "]: " << va[i] << " vs " << vb[i];
    }
  }
  EXPECT_EQ(fa.read_ints("/series/step"), fb.read_ints("/series/step"));
  for (const char* name : {"/result/viscosity", "/result/viscosity_stderr", "/result/viscosity_profile",
                           "/result/steady_start_time", "/result/reynolds_number", "/result/temperature"}) {
    const double x = fa.read_scalar(name), y = fb.read_scalar(name);
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << name << ": " << x << " vs " << y;
  }
  // Runs with discs: the hydrodynamic radius (its accumulator is in the checkpoint).
  EXPECT_EQ(fa.exists("/result/hydrodynamic_radius"), fb.exists("/result/hydrodynamic_radius"));
  if (fa.exists("/result/hydrodynamic_radius") && fb.exists("/result/hydrodynamic_radius")) {
    for (const char* name : {"/result/hydrodynamic_radius", "/result/hydrodynamic_radius_stderr",
                             "/result/effective_concentration"}) {
      const double x = fa.read_scalar(name), y = fb.read_scalar(name);
      EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << name << ": " << x << " vs " << y;
    }
  }
}

channel::RunControl quiet_control(const std::filesystem::path& output) {
  channel::RunControl control;
  control.output = output;
  return control;
}

}  // namespace suspension::testing
