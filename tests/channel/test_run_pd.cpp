// `suspension run` end to end on a tiny PD scene (seconds): a finished run's file and
// pictures; killed with SIGTERM (checkpoint, exit 143) and with SIGKILL (no warning, the
// last periodic checkpoint) mid-run, then `--resume`d: the series and results equal the
// uninterrupted run's bit for bit; PD's bad keys are reported through the command.
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>

#include <gtest/gtest.h>
#include <fcntl.h>
#include <hdf5.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "test_support.hpp"

extern char** environ;

namespace suspension::testing {
namespace {

// 2500 fluid particles (a = 1.2, so R = L/20 = 2.9 > 2a allows discs), 13 discs at c = 0.1.
const std::string tiny_scene =
    "method: pd\n"
    "fluid_particles: 2500\n"
    "concentration: 0.1\n"
    "steps: 1500\n"
    "sample_interval: 10\n"
    "profile_bins: 20\n"
    "threads: 1\n"
    "seed: 11\n"
    "checkpoint_interval: 0.05\n";

std::filesystem::path write_scene(const TempDirectory& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// Start `suspension args...` with stdout/stderr into files of `dir`; returns the pid.
pid_t spawn(const std::vector<std::string>& args, const TempDirectory& dir, const std::string& log) {
  std::vector<std::string> full{SUSPENSION_EXECUTABLE};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const auto out = (dir / (log + ".out")).string(), err = (dir / (log + ".err")).string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int status = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (status != 0) throw Error(std::string("cannot start ") + argv[0] + ": " + std::strerror(status));
  return pid;
}

// Exit code, or 128 + signal.
int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

int run(const std::vector<std::string>& args, const TempDirectory& dir, const std::string& log) {
  return wait_for(spawn(args, dir, log));
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Step of the last checkpoint in `result` (-1 while there is none yet).
std::int64_t checkpoint_step(const std::filesystem::path& result) {
  try {
    return h5::File::open_read(result).attribute_int("/checkpoint/driver", "step");
  } catch (const Error&) {
    return -1;
  }
}

// Wait until the run has checkpointed past `step` (or ended); false on timeout.
bool wait_for_checkpoint(const std::filesystem::path& result, std::int64_t step, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (checkpoint_step(result) > step) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // ended before
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}


class RunPd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir = new TempDirectory;
    const auto scene = write_scene(*reference_dir, "tiny.yaml", tiny_scene);
    reference = *reference_dir / "reference.h5";
    reference_exit = run({"run", scene.string(), "-o", reference.string(), "-q"}, *reference_dir, "reference");
  }
  static void TearDownTestSuite() {
    delete reference_dir;
    reference_dir = nullptr;
  }
  static TempDirectory* reference_dir;
  static std::filesystem::path reference;
  static int reference_exit;
  TempDirectory dir;
};
TempDirectory* RunPd::reference_dir = nullptr;
std::filesystem::path RunPd::reference;
int RunPd::reference_exit = -1;

TEST_F(RunPd, FinishedRunWritesTheResultAndSummary) {
  ASSERT_EQ(reference_exit, 0) << read(*reference_dir / "reference.err");
  const auto summary = read(*reference_dir / "reference.out");
  EXPECT_NE(summary.find("run finished"), std::string::npos) << summary;
  EXPECT_NE(summary.find("mu_s (eq. 5)"), std::string::npos) << summary;
  auto f = h5::File::open_read(reference);
  EXPECT_EQ(f.read_string("/status"), "finished");
  EXPECT_EQ(f.read_doubles("/series/v_av").size(), 151u);
  EXPECT_EQ(f.attribute_int("/parameters/channel", "fluid_particles") > 0, true);
  EXPECT_GT(f.attribute_int("/parameters/channel", "discs"), 0);
  EXPECT_GT(f.read_scalar("/result/density"), 0);
  const double mu = f.read_scalar("/result/viscosity");
  EXPECT_TRUE(std::isfinite(mu) && mu > 0) << mu;
  EXPECT_TRUE(f.exists("/parameters/pd"));
  if (plot::available()) {
    for (const char* png : {"reference-particles.png", "reference-profile.png", "reference-series.png"}) {
      EXPECT_TRUE(std::filesystem::exists(*reference_dir / png)) << png << ": " << reference_dir->listing();
    }
  }
}

// A whole dataset of an H5MD file as doubles (or ints), with its dimensions.
template <class T>
std::vector<T> read_dataset(hid_t file, const char* path, hid_t type, std::vector<hsize_t>* dims = nullptr) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  std::size_t n = 1;
  for (auto x : d) n *= x;
  std::vector<T> values(n);
  if (n > 0) H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(set);
  if (dims) *dims = d;
  return values;
}

TEST_F(RunPd, H5mdFramesKeepEveryParticleAtItsIndex) {
  // PD re-sorts its particles by cell at every list rebuild (every few steps). The H5MD
  // frames must still hold particle k at index k in every frame: a frame every 10 steps,
  // in which no particle moves more than L/100 (~0.5 a; a particle moves ~0.05 a in 10
  // steps), and the walls, which never move, keep their positions exactly.
  const auto scene = write_scene(dir, "snap.yaml", tiny_scene + "snapshots: {interval: 10}\n");
  ASSERT_EQ(run({"run", scene.string(), "-o", (dir / "snap.h5").string(), "-q"}, dir, "snap"), 0)
      << read(dir / "snap.err");
  const hid_t f = H5Fopen((dir / "snap.h5md").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << dir.listing();
  std::vector<hsize_t> dims;
  const auto xy = read_dataset<double>(f, "/particles/all/position/value", H5T_NATIVE_DOUBLE, &dims);
  const auto species = read_dataset<int>(f, "/particles/all/species/value", H5T_NATIVE_INT);
  const auto ids = read_dataset<int>(f, "/particles/all/id", H5T_NATIVE_INT);
  const auto edges = read_dataset<double>(f, "/particles/all/box/edges", H5T_NATIVE_DOUBLE);
  H5Fclose(f);
  ASSERT_EQ(dims.size(), 3u);
  const std::size_t frames = dims[0], n = dims[1];
  ASSERT_EQ(frames, 151u);
  ASSERT_EQ(ids.size(), n);
  for (std::size_t k = 1; k < n; ++k) ASSERT_LT(ids[k - 1], ids[k]) << "ids ascending and unique at " << k;
  ASSERT_EQ(edges.size(), 2u);
  const double L = edges[0];
  double worst = 0;
  std::size_t walls = 0;
  for (std::size_t t = 1; t < frames; ++t) {
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(species[t * n + k], species[k]) << "frame " << t << " index " << k;
      double dx = xy[2 * (t * n + k)] - xy[2 * ((t - 1) * n + k)];
      dx -= L * std::round(dx / L);  // periodic along x
      const double dy = xy[2 * (t * n + k) + 1] - xy[2 * ((t - 1) * n + k) + 1];
      worst = std::max(worst, std::hypot(dx, dy));
      if (species[k] == 1) {
        ++walls;
        ASSERT_EQ(xy[2 * (t * n + k)], xy[2 * k]) << "wall particle " << k << " moved in frame " << t;
        ASSERT_EQ(xy[2 * (t * n + k) + 1], xy[2 * k + 1]);
      }
    }
  }
  EXPECT_GT(walls, 0u);
  EXPECT_LT(worst, L / 100) << "a particle jumped between frames: the frames are not in id order";
  EXPECT_GT(worst, 0.0);
}

TEST_F(RunPd, SigtermCheckpointsAndTheResumeIsBitIdentical) {
  ASSERT_EQ(reference_exit, 0);
  const auto scene = write_scene(dir, "tiny.yaml", tiny_scene + "plots: false\n");
  const auto out = dir / "term.h5";
  const pid_t pid = spawn({"run", scene.string(), "-o", out.string(), "-q"}, dir, "term");
  ASSERT_TRUE(wait_for_checkpoint(out, 100, pid)) << "the run ended before a checkpoint past step 100";
  kill(pid, SIGTERM);
  ASSERT_EQ(wait_for(pid), 128 + SIGTERM) << read(dir / "term.err");
  {
    auto f = h5::File::open_read(out);
    ASSERT_EQ(f.read_string("/status"), "stopped");
    EXPECT_LT(f.attribute_int("/checkpoint/driver", "step"), 1500);
  }
  EXPECT_NE(read(dir / "term.out").find("--resume"), std::string::npos);
  ASSERT_EQ(run({"run", "--resume", out.string(), "-q"}, dir, "resume"), 0) << read(dir / "resume.err");
  expect_same_results(reference, out);
}

TEST_F(RunPd, SigkillLeavesTheLastCheckpointAndTheResumeIsBitIdentical) {
  ASSERT_EQ(reference_exit, 0);
  const auto scene = write_scene(dir, "tiny.yaml", tiny_scene + "plots: false\n");
  const auto out = dir / "kill.h5";
  const pid_t pid = spawn({"run", scene.string(), "-o", out.string(), "-q"}, dir, "kill");
  ASSERT_TRUE(wait_for_checkpoint(out, 300, pid)) << "the run ended before a checkpoint past step 300";
  kill(pid, SIGKILL);
  ASSERT_EQ(wait_for(pid), 128 + SIGKILL);
  const auto step = checkpoint_step(out);
  ASSERT_GT(step, 300);  // a complete, readable checkpoint
  EXPECT_EQ(h5::File::open_read(out).read_string("/status"), "running");
  ASSERT_EQ(run({"run", "--resume", out.string(), "-q"}, dir, "resume"), 0) << read(dir / "resume.err");
  expect_same_results(reference, out);
}

TEST_F(RunPd, BadKeysAreNamedByTheCommand) {
  // (a repeated key would be ignored by YAML: replace the value instead)
  std::string scene = tiny_scene;
  scene.replace(scene.find("concentration: 0.1"), 18, "concentration: 0.8");
  write_scene(dir, "c.yaml", scene);
  EXPECT_EQ(run({"run", (dir / "c.yaml").string(), "-q"}, dir, "c"), 1);
  const auto err = read(dir / "c.err");
  EXPECT_NE(err.find("'concentration'"), std::string::npos) << err;
  EXPECT_NE(err.find("[0, 0.7]"), std::string::npos) << err;
  write_scene(dir, "typo.yaml", tiny_scene + "fluid_particels: 100\n");
  EXPECT_EQ(run({"run", (dir / "typo.yaml").string(), "-q"}, dir, "typo"), 1);
  EXPECT_NE(read(dir / "typo.err").find("'fluid_particels'"), std::string::npos) << read(dir / "typo.err");
  write_scene(dir, "type.yaml", tiny_scene + "thermostat: {time_constant: slow}\n");
  EXPECT_EQ(run({"run", (dir / "type.yaml").string(), "-q"}, dir, "type"), 1);
  EXPECT_NE(read(dir / "type.err").find("thermostat.time_constant"), std::string::npos) << read(dir / "type.err");
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

}  // namespace
}  // namespace suspension::testing
