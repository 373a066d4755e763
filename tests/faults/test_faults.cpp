// Faults of the machine (issue 18): writes that fail. Each test runs the real command
// (`suspension run`, `suspension campaign`, `frac1d run`) in a forked child with a
// file-size limit (setrlimit RLIMIT_FSIZE, SIGXFSZ ignored, so a write past the limit
// fails with EFBIG as a full disk fails with ENOSPC) and checks the fault policy of
// libsuspension/src/io/README.md ("Faults"): one message naming the file and the
// cause, exit status 1 (never a signal: no crash at exit), no temporary or partial file
// left, the previous result or checkpoint intact, and the same command continuing once
// the limit is gone.
#include <suspension/io/hdf5.hpp>

#include <gtest/gtest.h>
#include <fcntl.h>
#include <hdf5.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using suspension::h5::File;

using TempDir = test_support::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int status = -1;  // exit code, or 128 + signal
  std::string err;
};

// Run `args` in `dir` in a child with RLIMIT_FSIZE = `limit` bytes (0: no limit) and
// SIGXFSZ ignored; stdout and stderr go to files of `dir` (small, under the limit). The
// child's temporary directory (gnuplot's data) is inside `dir`, under the same limit.
Outcome run_limited(const std::vector<std::string>& args, const TempDir& dir, rlim_t limit, const std::string& log) {
  const auto out = (dir / (log + ".out")).string(), err = (dir / (log + ".err")).string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (::chdir(dir.path().c_str()) != 0) ::_exit(120);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || ::dup2(o, STDOUT_FILENO) < 0 || ::dup2(e, STDERR_FILENO) < 0) ::_exit(121);
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead of killing
    if (limit > 0) {
      const rlimit r{limit, limit};
      if (::setrlimit(RLIMIT_FSIZE, &r) != 0) ::_exit(122);
    }
    ::setenv("TMPDIR", dir.path().c_str(), 1);
    std::vector<char*> argv;
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(123);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome o;
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
  o.err = slurp(err);
  return o;
}

// Names of files in `dir` that are temporary files of AtomicFile ("*.tmp.<pid>").
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name.rfind("suspension-plot-", 0) == 0) found.push_back(name);
  }
  return found;
}

std::string status_of(const fs::path& result) { return File::open_read(result).read_string("/status"); }

// Frames in an H5MD file (opens it: it must be a readable HDF5 file).
hsize_t frames_of(const fs::path& h5md) {
  const hid_t f = H5Fopen(h5md.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << h5md << " is not readable";
  if (f < 0) return 0;
  const hid_t set = H5Dopen2(f, "/particles/all/position/step", H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return n;
}

// PD, N = 2500 (as in the issue), snapshots every 100 steps: each frame adds ~50 KB to
// the H5MD file, the result file with its checkpoint is ~0.2 MB.
const char* pd_scene =
    "method: pd\n"
    "fluid_particles: 2500\n"
    "concentration: 0.1\n"
    "steps: 1500\n"
    "sample_interval: 10\n"
    "profile_bins: 20\n"
    "threads: 1\n"
    "seed: 11\n"
    "checkpoint_interval: 0.02\n"
    "plots: false\n"
    "snapshots: {interval: 100}\n";

TEST(Faults, RunThatCannotWriteItsFirstFileSaysSoAndLeavesNothing) {
  TempDir dir;
  std::ofstream(dir / "pd.yaml") << pd_scene;
  // 64 KiB: the first H5MD frame (~50 KB) fits, the result file does not.
  const auto o = run_limited({SUSPENSION_EXECUTABLE, "run", "-q", "pd.yaml", "-o", "r.h5"}, dir, 64 << 10, "first");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("r.h5"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(std::strerror(EFBIG)), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("run the same command again"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("HDF5"), std::string::npos) << "the cause, not HDF5's words: " << o.err;
  EXPECT_FALSE(fs::exists(dir / "r.h5"));
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
  // The same command once there is room: a finished run.
  const auto again = run_limited({SUSPENSION_EXECUTABLE, "run", "-q", "pd.yaml", "-o", "r.h5"}, dir, 0, "again");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(status_of(dir / "r.h5"), "finished");
}

TEST(Faults, RunWhoseDiskFillsKeepsItsCheckpointAndResumesToTheSameResult) {
  TempDir dir;
  std::ofstream(dir / "pd.yaml") << pd_scene;
  // The uninterrupted run: the reference.
  ASSERT_EQ(run_limited({SUSPENSION_EXECUTABLE, "run", "-q", "pd.yaml", "-o", "whole.h5"}, dir, 0, "whole").status, 0);
  const auto whole_frames = frames_of(dir / "whole.h5md");
  // 400 KiB: the result file fits throughout; the H5MD file outgrows it after ~7 frames.
  const auto o = run_limited({SUSPENSION_EXECUTABLE, "run", "-q", "pd.yaml", "-o", "r.h5"}, dir, 400 << 10, "full");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("r.h5md"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(std::strerror(EFBIG)), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--resume r.h5"), std::string::npos) << o.err;
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
  // Left behind: the last checkpoint, and the trajectory readable up to its last complete
  // frame (frames written before the failure beyond the checkpoint are cut on resume).
  ASSERT_TRUE(fs::exists(dir / "r.h5"));
  EXPECT_EQ(status_of(dir / "r.h5"), "running");
  const auto checkpoint_frames = File::open_read(dir / "r.h5").attribute_int("/checkpoint/driver", "snapshot_frames");
  const auto frames = frames_of(dir / "r.h5md");
  EXPECT_GE(static_cast<std::int64_t>(frames), checkpoint_frames);
  EXPECT_GT(frames, 0u);
  EXPECT_LT(frames, whole_frames);
  // Room again: the resume reaches the uninterrupted run's result, bit for bit.
  const auto resumed = run_limited({SUSPENSION_EXECUTABLE, "run", "-q", "--resume", "r.h5"}, dir, 0, "resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(status_of(dir / "r.h5"), "finished");
  EXPECT_EQ(frames_of(dir / "r.h5md"), whole_frames);
  const auto a = File::open_read(dir / "whole.h5"), b = File::open_read(dir / "r.h5");
  EXPECT_EQ(a.read_doubles("/series/v_av"), b.read_doubles("/series/v_av"));
  EXPECT_EQ(a.read_scalar("/result/viscosity"), b.read_scalar("/result/viscosity"));
}

TEST(Faults, PicturesThatCannotBeWrittenFailTheCommandButKeepTheFinishedRun) {
  if (std::system("echo 'set terminal pngcairo' | gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  TempDir dir;
  std::string scene = pd_scene;
  scene.replace(scene.find("plots: false\n"), 13, "plots: true\n");
  scene.replace(scene.find("snapshots: {interval: 100}\n"), 27, "");
  std::ofstream(dir / "pd.yaml") << scene;
  // The particles picture goes to a folder that does not exist (a failed create, as a
  // full disk or a read-only folder fails it): the command fails, the run is kept.
  const auto o = run_limited({SUSPENSION_EXECUTABLE, "run", "-q", "pd.yaml", "-o", "r.h5", "--png", "gone/p.png"},
                             dir, 0, "plots");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("gone/p.png"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(std::strerror(ENOENT)), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("the run finished"), std::string::npos) << o.err;
  EXPECT_EQ(status_of(dir / "r.h5"), "finished");
  EXPECT_TRUE(fs::exists(dir / "r-series.png"));
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
}

const char* frac1d_scene =
    "fracture: {height: 20.0, plane_strain_modulus: 2.5e10, leakoff_coefficient: 0.0}\n"
    "injection:\n"
    "  rate: 0.02\n"
    "  schedule: [{until: 50.0, concentration: 0.0}, {until: 200.0, concentration: 0.5}]\n"
    "fluid: {viscosity: 0.1, closure: {model: maron-pierce, c_star: 0.77}}\n"
    "proppant: {diameter: 6.0e-4, bridging_factor: 3.0}\n"
    "output: {times: [10, 50, 100, 200]}\n"
    "solver: {cells: 60, rtol: 1.0e-6, atol: 1.0e-10}\n";

TEST(Faults, Frac1dThatCannotWriteItsResultSaysSoAndKeepsThePreviousOne) {
  TempDir dir;
  std::ofstream(dir / "f.yaml") << frac1d_scene;
  ASSERT_EQ(run_limited({FRAC1D_EXECUTABLE, "run", "-q", "--no-plots", "f.yaml", "-o", "f.h5"}, dir, 0, "first").status, 0);
  const auto before = slurp(dir / "f.h5");
  ASSERT_GT(before.size(), 8000u);
  const auto o = run_limited({FRAC1D_EXECUTABLE, "run", "-q", "--no-plots", "f.yaml", "-o", "f.h5"}, dir, 4096, "full");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("f.h5"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(std::strerror(EFBIG)), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("f.h5 is unchanged"), std::string::npos) << o.err;
  EXPECT_EQ(slurp(dir / "f.h5"), before);
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
}

TEST(Faults, Frac1dPicturesThatCannotBeWrittenAreReported) {
  if (std::system("echo 'set terminal pngcairo' | gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  TempDir dir;
  std::ofstream(dir / "f.yaml") << frac1d_scene;
  // The history picture's name is taken by a folder: its rename fails (EISDIR), as a
  // write of it on a full disk would; the size limit cannot tell it from the larger
  // result file (a cut PNG from gnuplot is caught by common_tests' Plot tests).
  fs::create_directory(dir / "f-history.png");
  const auto o = run_limited({FRAC1D_EXECUTABLE, "run", "-q", "f.yaml", "-o", "f.h5"}, dir, 0, "png");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("f-history.png"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(std::strerror(EISDIR)), std::string::npos) << o.err;
  EXPECT_TRUE(fs::is_directory(dir / "f-history.png"));
  EXPECT_TRUE(fs::exists(dir / "f.h5"));
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
}

// A tiny campaign (PD, N = 400, 3000 steps: a second per run). Its run files (~130 KB)
// are larger than its campaign file (~50 KB), so a size limit fails a run first.
const char* campaign_scene = R"(name: tiny
methods: [pd]
fluid_particles: 400
concentrations: [0, 0.2]
realizations: 1
steps: 3000
checkpoint_interval: 0.25
run_plots: false
base: {radius_over_length: 0.15, sample_interval: 10, time_step: 0.005}
fit: {bootstrap_samples: 20}
)";

std::vector<fs::path> finished_runs(const fs::path& runs) {
  std::vector<fs::path> finished;
  if (!fs::exists(runs)) return finished;
  for (const auto& e : fs::directory_iterator(runs)) {
    if (e.path().extension() == ".h5" && status_of(e.path()) == "finished") finished.push_back(e.path());
  }
  std::sort(finished.begin(), finished.end());
  return finished;
}

TEST(Faults, CampaignWhoseDiskFillsStopsKeepsFinishedRunsAndContinues) {
  TempDir dir;
  std::ofstream(dir / "tiny.yaml") << campaign_scene;
  const std::vector<std::string> command{SUSPENSION_EXECUTABLE, "campaign", "-q", "-j", "1", "tiny.yaml"};
  // 1. The campaign file cannot be written (its name is taken by a folder: the rename
  //    fails): the campaign stops after its first finished run, which is kept.
  fs::create_directory(dir / "tiny.h5");
  const auto first = run_limited(command, dir, 0, "first");
  EXPECT_EQ(first.status, 1) << first.err;
  EXPECT_NE(first.err.find("campaign tiny stopped"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("tiny.h5"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find(std::strerror(EISDIR)), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("run the same command again"), std::string::npos) << first.err;
  EXPECT_EQ(finished_runs(dir / "tiny.runs").size(), 1u);
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
  fs::remove(dir / "tiny.h5");
  // 2. With room, the same command finishes it; then a second realization is asked for
  //    and the disk fills (a size limit below a run file): the campaign stops with the
  //    message, the finished runs and the campaign file are untouched.
  ASSERT_EQ(run_limited(command, dir, 0, "second").status, 0);
  const auto kept = finished_runs(dir / "tiny.runs");
  ASSERT_EQ(kept.size(), 2u);
  const auto kept0 = slurp(kept[0]), kept1 = slurp(kept[1]), campaign_file = slurp(dir / "tiny.h5");
  std::string two = campaign_scene;
  two.replace(two.find("realizations: 1"), 15, "realizations: 2");
  std::ofstream(dir / "tiny.yaml", std::ios::trunc) << two;
  const auto full = run_limited(command, dir, 64 << 10, "full");
  EXPECT_EQ(full.status, 1) << full.err;
  EXPECT_NE(full.err.find("campaign tiny stopped"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("-r2.h5"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find(std::strerror(EFBIG)), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("2 of 4 runs are finished and kept"), std::string::npos) << full.err;
  EXPECT_TRUE(leftovers(dir.path()).empty()) << leftovers(dir.path()).front();
  EXPECT_EQ(slurp(kept[0]), kept0);
  EXPECT_EQ(slurp(kept[1]), kept1);
  EXPECT_EQ(slurp(dir / "tiny.h5"), campaign_file);
  // 3. Room again: the same command completes the campaign; the kept runs are not run again.
  const auto again = run_limited(command, dir, 0, "again");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(File::open_read(dir / "tiny.h5").read_string("/status"), "complete");
  EXPECT_EQ(finished_runs(dir / "tiny.runs").size(), 4u);
  EXPECT_EQ(slurp(kept[0]), kept0);
  EXPECT_EQ(slurp(kept[1]), kept1);
}

}  // namespace
