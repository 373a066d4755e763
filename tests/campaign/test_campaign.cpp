// Tiny real campaigns (PD, N = 400, 12000 steps per run, seconds in all): the
// products and their layout, the per-c statistics from the run files, a campaign killed
// with kill -9 and started again (no finished run lost, the unfinished one resumed from its
// checkpoint, the same table as uninterrupted), the lock, and a complete campaign started
// again (nothing re-run, the same table).
#include <suspension/campaign/campaign.hpp>
#include <suspension/campaign/lock.hpp>
#include <suspension/campaign/mu0_from.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "support/temp_dir.hpp"

namespace {

using namespace suspension;
namespace fs = std::filesystem;

// Small discs need a small channel: R/L = 0.15 keeps R > 2a at N = 400 (3 discs at c = 0.2);
// at this N the scaled body force (eq. 8: g ~ 1/N) is large and dt = 0.01 t* blows up with
// discs, so the tiny campaigns use dt = 0.005 t*.
const char* tiny_scene = R"(name: tiny
methods: [pd]
fluid_particles: 400
concentrations: [0, 0.2, 0.3]
realizations: 2
steps: 12000
checkpoint_interval: 0.25
base: {radius_over_length: 0.15, sample_interval: 10, time_step: 0.005}
fit: {bootstrap_samples: 50}
# far too short for the production's acceptance: every finished run enters the table here
# (acceptance: test_table.cpp; continuation: CampaignRuns.ShortRunsAreContinuedToMaxSteps)
min_window_correlation_times: 0
require_steady_state: false
)";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

campaign::CampaignScene scene_in(const fs::path& dir) {
  write_text_atomically(dir / "tiny.yaml", tiny_scene);
  return campaign::load_campaign_scene(dir / "tiny.yaml");
}

std::string status_of(const fs::path& result) {
  try {
    return h5::File::open_read(result).read_string("/status");
  } catch (const Error&) {
    return "";
  }
}

// One uninterrupted campaign, shared by the tests (its CSV is the reference table).
class TinyCampaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = new test_support::TempDir("reference");
    const auto scene = scene_in(reference_dir_->path());
    campaign::CampaignControl control;
    control.cores = 2;
    outcome_ = new campaign::CampaignOutcome(campaign::run_campaign(scene, control));
    reference_csv_ = new std::string(read_file(campaign::products_of(scene).csv));
  }
  static void TearDownTestSuite() {
    delete outcome_;
    delete reference_csv_;
    delete reference_dir_;
  }
  static test_support::TempDir* reference_dir_;
  static campaign::CampaignOutcome* outcome_;
  static std::string* reference_csv_;
};
test_support::TempDir* TinyCampaign::reference_dir_ = nullptr;
campaign::CampaignOutcome* TinyCampaign::outcome_ = nullptr;
std::string* TinyCampaign::reference_csv_ = nullptr;

TEST_F(TinyCampaign, ProducesTheTableFromTheRunFiles) {
  const auto& out = *outcome_;
  ASSERT_TRUE(out.complete) << campaign::summary(out);
  EXPECT_EQ(out.runs, 6u);
  EXPECT_EQ(out.finished, 6u) << campaign::summary(out);
  EXPECT_EQ(out.ran_now, 6u);
  EXPECT_EQ(out.workers, 2);
  EXPECT_GT(out.cpu_seconds, 0.0);
  const auto& p = out.products;
  EXPECT_TRUE(fs::exists(p.h5));
  EXPECT_TRUE(fs::exists(p.csv));
  EXPECT_TRUE(fs::exists(p.fits));
  EXPECT_TRUE(fs::exists(p.error_vs_cost_csv));
  EXPECT_TRUE(fs::exists(p.closure)) << out.report;
  for (const char* run : {"pd-c0.000-r1.h5", "pd-c0.200-r2.h5", "pd-c0.300-r1.h5"}) {
    EXPECT_EQ(status_of(p.runs / run), "finished") << run;
  }

  // The per-c statistics equal those computed here from the run files themselves.
  const auto f = h5::File::open_read(p.h5);
  EXPECT_EQ(f.read_string("/status"), "complete");
  const auto c = f.read_doubles("/methods/pd/table/c");
  const auto count = f.read_ints("/methods/pd/table/count");
  const auto mean = f.read_doubles("/methods/pd/table/mu_s");
  const auto std_ = f.read_doubles("/methods/pd/table/mu_s_std");
  const auto mu_r = f.read_doubles("/methods/pd/table/mu_r");
  ASSERT_EQ(c.size(), 3u);
  const char* tags[] = {"0.000", "0.200", "0.300"};
  double mu0 = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(count[i], 2);
    const double a = h5::File::open_read(p.runs / ("pd-c" + std::string(tags[i]) + "-r1.h5")).read_scalar("/result/viscosity");
    const double b = h5::File::open_read(p.runs / ("pd-c" + std::string(tags[i]) + "-r2.h5")).read_scalar("/result/viscosity");
    EXPECT_NEAR(mean[i], (a + b) / 2, 1e-12 * std::abs(a));
    EXPECT_NEAR(std_[i], std::abs(a - b) / std::sqrt(2.0), 1e-10 * std::abs(a));
    if (i == 0) mu0 = mean[0];
    EXPECT_NEAR(mu_r[i], mean[i] / mu0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(mu_r[0], 1.0);
  EXPECT_GT(f.read_scalar("/compute/cpu_seconds"), 0.0);
  EXPECT_TRUE(f.has_attribute("/", "commit"));
  EXPECT_EQ(f.attribute_int("/campaign", "fluid_particles"), 400);
  EXPECT_TRUE(f.exists("/runs/pd-c0.200-r2"));
  EXPECT_TRUE(f.exists("/table/mu_r_stderr"));

  // CSV: header and one row per concentration.
  std::istringstream lines(*reference_csv_);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("c,method,", 0) == 0) continue;
    ++rows;
    EXPECT_NE(line.find(",pd,2,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 3);
}

TEST_F(TinyCampaign, StartedAgainWhenCompleteRunsNothingAndGivesTheSameTable) {
  const auto scene = campaign::load_campaign_scene(reference_dir_->path() / "tiny.yaml");
  campaign::CampaignControl control;
  control.cores = 2;
  const auto again = campaign::run_campaign(scene, control);
  EXPECT_TRUE(again.complete);
  EXPECT_EQ(again.ran_now, 0u);
  EXPECT_EQ(read_file(campaign::products_of(scene).csv), *reference_csv_);
}

TEST_F(TinyCampaign, KillMinus9ThenRestartLosesNothingAndGivesTheSameTable) {
  test_support::TempDir dir("kill");
  const auto scene = scene_in(dir.path());
  const auto runs_dir = campaign::runs_directory(scene);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(CAMPAIGN_RUNNER, CAMPAIGN_RUNNER, (dir.path() / "tiny.yaml").c_str(), "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until one run has finished and the next has written a checkpoint past step 0.
  std::map<std::string, std::string> finished_before;
  bool ready = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  bool child_ended = false;
  while (!ready && !child_ended && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    int child_status = 0;
    child_ended = waitpid(child, &child_status, WNOHANG) == child;
    if (!fs::exists(runs_dir)) continue;
    int finished = 0;
    bool checkpointed = false;
    for (const auto& e : fs::directory_iterator(runs_dir)) {
      if (e.path().extension() != ".h5") continue;
      const auto s = status_of(e.path());
      if (s == "finished") ++finished;
      if (s == "running") {
        try {
          checkpointed = h5::File::open_read(e.path()).attribute_int("/checkpoint/driver", "step") > 0;
        } catch (const Error&) {
        }
      }
    }
    ready = finished >= 1 && checkpointed;
  }
  if (child_ended || !ready) {
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    FAIL() << (child_ended ? "the child campaign ended before it could be killed (runs too short?)"
                           : "the child campaign did not reach a checkpoint in time");
  }
  // Meanwhile a second campaign on the same file is refused by the lock.
  {
    campaign::CampaignControl control;
    control.cores = 1;
    try {
      campaign::run_campaign(scene, control);
      ADD_FAILURE() << "a second campaign on the same file was not refused";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("already running"), std::string::npos) << e.what();
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(ready) << "the child campaign did not reach a checkpoint in time";
  ASSERT_TRUE(WIFSIGNALED(status));

  std::string interrupted;
  for (const auto& e : fs::directory_iterator(runs_dir)) {
    if (e.path().extension() != ".h5") continue;
    const auto s = status_of(e.path());
    if (s == "finished") finished_before[e.path().filename().string()] = read_file(e.path());
    if (s == "running") interrupted = e.path().filename().string();
  }
  ASSERT_FALSE(finished_before.empty());
  ASSERT_FALSE(interrupted.empty());

  campaign::CampaignControl control;
  control.cores = 2;
  const auto out = campaign::run_campaign(scene, control);
  ASSERT_TRUE(out.complete) << campaign::summary(out);
  EXPECT_EQ(out.ran_now, 6u - finished_before.size()) << "finished runs must not run again";
  for (const auto& [name, bytes] : finished_before) {
    EXPECT_EQ(read_file(runs_dir / name), bytes) << name << " was rewritten";
  }
  // The interrupted run continued from its checkpoint: a second segment.
  EXPECT_EQ(h5::File::open_read(runs_dir / interrupted).attribute_int("/performance", "segments"), 2);
  EXPECT_EQ(read_file(campaign::products_of(scene).csv), *reference_csv_);
}

// mu0_from (issue 12): a campaign that takes its c = 0 runs from the reference campaign `tiny`
// (the same keys, c = 0.2 and 0.3 only) plans, counts and runs only its own four runs and has
// exactly the table of `tiny`, which ran c = 0 itself: the same numbers in every column of
// NAME.h5's per-c table and in every data row of the CSV (the c > 0 runs are the same runs by
// seed; the c = 0 row is read from tiny's files by the same record reader). No tolerance: the
// same inputs through the same code must give the same bits.
TEST_F(TinyCampaign, Mu0FromGivesTheTableOfTheCampaignThatRanCZeroItself) {
  const auto dir = reference_dir_->path();
  std::string text = tiny_scene;
  text.replace(text.find("name: tiny"), 10, "name: borrower\nmu0_from: tiny");
  text.replace(text.find("concentrations: [0, 0.2, 0.3]"), 29, "concentrations: [0.2, 0.3]");
  write_text_atomically(dir / "borrower.yaml", text);
  const auto scene = campaign::load_campaign_scene(dir / "borrower.yaml");
  const auto lender_runs = campaign::runs_directory(campaign::load_campaign_scene(dir / "tiny.yaml"));
  std::map<std::string, std::string> lender_bytes;
  for (const char* run : {"pd-c0.000-r1.h5", "pd-c0.000-r2.h5"}) lender_bytes[run] = read_file(lender_runs / run);

  campaign::CampaignControl control;
  control.cores = 2;
  std::size_t progress_total = 0;
  std::string progress_note = "(none)";
  control.progress = [&](const campaign::CampaignProgress& p) {
    progress_total = p.total;
    progress_note = p.note;
  };
  const auto out = campaign::run_campaign(scene, control);
  ASSERT_TRUE(out.complete) << campaign::summary(out);
  EXPECT_EQ(out.runs, 4u);  // c = 0.2, 0.3 x 2: no c = 0 run planned
  EXPECT_EQ(out.ran_now, 4u);
  EXPECT_EQ(progress_total, 4u);
  EXPECT_EQ(progress_note, "");
  EXPECT_TRUE(out.mu0_note.empty()) << out.mu0_note;
  EXPECT_FALSE(fs::exists(campaign::products_of(scene).runs / "pd-c0.000-r1.h5"));
  for (const auto& [run, bytes] : lender_bytes) EXPECT_EQ(read_file(lender_runs / run), bytes) << run << " was touched";

  const auto mine = h5::File::open_read(campaign::products_of(scene).h5);
  const auto theirs = h5::File::open_read(reference_dir_->path() / "tiny.h5");
  for (const char* column : {"c", "mu_s", "mu_s_std", "mu_s_stderr", "mu_s_within_run_error", "mu_s_placement_spread",
                             "mu_s_profile", "mu_s_profile_stderr", "mu_r", "mu_r_std", "mu_r_stderr",
                             "mu_r_within_run_error", "mu_r_placement_error", "reynolds_number", "temperature",
                             "half_difference", "half_difference_stderr", "c_eff", "syst_definition", "syst_window",
                             "syst_total", "c_fit", "c_fit_stderr", "shear_weight", "einstein_mu_r"}) {
    const auto a = mine.read_doubles(std::string("/methods/pd/table/") + column);
    const auto b = theirs.read_doubles(std::string("/methods/pd/table/") + column);
    ASSERT_EQ(a.size(), 3u) << column;
    ASSERT_EQ(a.size(), b.size()) << column;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isnan(b[i])) {
        EXPECT_TRUE(std::isnan(a[i])) << column << "[" << i << "]";
      } else {
        EXPECT_EQ(a[i], b[i]) << column << "[" << i << "]";
      }
    }
  }
  EXPECT_EQ(mine.attribute_double("/methods/pd", "mu0"), theirs.attribute_double("/methods/pd", "mu0"));
  EXPECT_EQ(mine.attribute_double("/methods/pd", "mu0_stderr"), theirs.attribute_double("/methods/pd", "mu0_stderr"));
  EXPECT_EQ(mine.read_ints("/methods/pd/table/count"), theirs.read_ints("/methods/pd/table/count"));
  // Where mu0 came from: attributes and the borrowed files in the provenance ...
  EXPECT_EQ(mine.attribute_string("/methods/pd", "mu0_from"), "tiny");
  EXPECT_EQ(theirs.attribute_string("/methods/pd", "mu0_from"), "");
  EXPECT_EQ(mine.attribute_string("/campaign", "mu0_from"), "tiny");
  const auto files = mine.read_string("/mu0_from/files");
  EXPECT_NE(files.find("tiny.runs/pd-c0.000-r1.h5 finished"), std::string::npos) << files;
  EXPECT_NE(files.find("tiny.runs/pd-c0.000-r2.h5 finished"), std::string::npos) << files;
  EXPECT_EQ(mine.attribute_string("/runs/pd-c0.000-r1", "borrowed_from"), "tiny");
  // ... this campaign's own count and CPU are its four runs.
  EXPECT_EQ(mine.attribute_int("/status", "runs_planned"), 4);
  EXPECT_EQ(mine.attribute_int("/status", "runs_finished"), 4);
  // ... the CSV's data rows are the lender's, with a line saying where c = 0 came from ...
  const auto data_rows = [](const std::string& csv) {
    std::istringstream lines(csv);
    std::string line, rows;
    while (std::getline(lines, line)) {
      if (!line.empty() && line[0] != '#') rows += line + "\n";
    }
    return rows;
  };
  const auto csv = read_file(campaign::products_of(scene).csv);
  EXPECT_EQ(data_rows(csv), data_rows(*reference_csv_));
  EXPECT_NE(csv.find("# pd c = 0 (mu0): mu0_from tiny"), std::string::npos) << csv;
  EXPECT_NE(out.report.find("mu0 from tiny: the c = 0 row is campaign tiny's c = 0 runs"), std::string::npos)
      << out.report;
  // ... and --products-only reads the same records into the same table.
  const auto rebuilt = campaign::rebuild_products(scene);
  EXPECT_EQ(read_file(campaign::products_of(scene).csv), csv);
  EXPECT_EQ(rebuilt.runs, 4u);
}

// A small lender for the checks of mu0_from (c = 0 only, one realization, 1000 steps).
const char* small_lender = R"(name: lender
fluid_particles: 400
concentrations: [0]
realizations: 1
steps: 1000
checkpoint_interval: 0.25
base: {radius_over_length: 0.15, sample_interval: 10, time_step: 0.005}
fit: {bootstrap_samples: 0}
min_window_correlation_times: 0
require_steady_state: false
)";

// A borrower NAME of small_lender: c = 0.2, `realizations` placements, `base` as given.
std::string small_borrower(const std::string& name, int realizations, const std::string& base) {
  return "name: " + name + "\nmu0_from: lender\nfluid_particles: 400\nconcentrations: [0.2]\nrealizations: " +
         std::to_string(realizations) + "\nsteps: 1000\ncheckpoint_interval: 0.25\nbase: " + base +
         "\nfit: {bootstrap_samples: 0}\nmin_window_correlation_times: 0\nrequire_steady_state: false\n";
}

class Mu0From : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test_support::TempDir("mu0-from");
    write_text_atomically(dir_->path() / "lender.yaml", small_lender);
    campaign::CampaignControl control;
    control.cores = 1;
    const auto out = campaign::run_campaign(campaign::load_campaign_scene(dir_->path() / "lender.yaml"), control);
    ASSERT_EQ(out.finished, 1u) << campaign::summary(out);
  }
  static void TearDownTestSuite() { delete dir_; }
  static campaign::CampaignScene borrower(const std::string& name, int realizations, const std::string& base) {
    write_text_atomically(dir_->path() / (name + ".yaml"), small_borrower(name, realizations, base));
    return campaign::load_campaign_scene(dir_->path() / (name + ".yaml"));
  }
  static std::string refusal(const campaign::CampaignScene& scene) {
    campaign::CampaignControl control;
    control.cores = 1;
    try {
      campaign::run_campaign(scene, control);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  static test_support::TempDir* dir_;
};
test_support::TempDir* Mu0From::dir_ = nullptr;

// A fluid key that differs (the body force, the sampling) makes the borrowed run another run:
// refused, naming the borrowed file and the key with both values, before anything runs.
TEST_F(Mu0From, ABorrowedRunWithOtherFluidKeysIsRefused) {
  const std::string base = "{radius_over_length: 0.15, sample_interval: 10, time_step: 0.005";
  const auto m = refusal(borrower("refused", 1, base + ", body_force: 0.5}"));
  EXPECT_NE(m.find("lender.runs/pd-c0.000-r1.h5"), std::string::npos) << m;
  EXPECT_NE(m.find("body_force: (absent) against 0.5"), std::string::npos) << m;
  const auto s = refusal(borrower("refused", 1, "{radius_over_length: 0.15, sample_interval: 20, time_step: 0.005}"));
  EXPECT_NE(s.find("sample_interval: 10 against 20"), std::string::npos) << s;
  EXPECT_FALSE(fs::exists(dir_->path() / "refused.runs" / "pd-c0.200-r1.h5")) << "a run started before the refusal";
}

// Keys that act only on discs may differ (ring_offset, placement, ...): the mu0 row is the lender's.
TEST_F(Mu0From, DiscOnlyKeysMayDiffer) {
  const auto scene = borrower("discs", 1, "{radius_over_length: 0.15, sample_interval: 10, time_step: 0.005, ring_offset: -0.5, "
                                 "placement: random, disc_gap: 1.5, wall_clearance: 1, density_ratio: 1.5}");
  campaign::CampaignControl control;
  control.cores = 1;
  const auto out = campaign::run_campaign(scene, control);
  ASSERT_TRUE(out.complete) << campaign::summary(out);
  EXPECT_EQ(out.runs, 1u);
  const auto mine = h5::File::open_read(campaign::products_of(scene).h5);
  const auto theirs = h5::File::open_read(dir_->path() / "lender.h5");
  EXPECT_EQ(mine.attribute_double("/methods/pd", "mu0"), theirs.attribute_double("/methods/pd", "mu0"));
  EXPECT_EQ(mine.read_doubles("/methods/pd/table/mu_r").at(0), 1.0);
}

// A borrowed run that is not there yet: no crash, no mean of fewer runs, mu0 and every mu_r NaN,
// and the report, the CSV, the summary and the progress line say which run is missing.
TEST_F(Mu0From, AMissingBorrowedRunGivesNanMuRAndSaysSo) {
  const auto scene = borrower("missing", 2, "{radius_over_length: 0.15, sample_interval: 10, time_step: 0.005}");
  campaign::CampaignControl control;
  control.cores = 1;
  std::string progress_note;
  std::size_t progress_total = 0;
  control.progress = [&](const campaign::CampaignProgress& p) {
    progress_note = p.note;
    progress_total = p.total;
  };
  const auto out = campaign::run_campaign(scene, control);
  EXPECT_TRUE(out.complete) << campaign::summary(out);  // its own runs are all done
  EXPECT_EQ(out.runs, 2u);
  EXPECT_EQ(progress_total, 2u);
  EXPECT_EQ(progress_note, "mu0 from lender: r2 not finished");
  EXPECT_EQ(out.mu0_note.rfind("mu0 from lender: r2 not finished (no file ", 0), 0u) << out.mu0_note;
  EXPECT_NE(out.mu0_note.find("campaign lender plans only 1 realization)"), std::string::npos) << out.mu0_note;
  EXPECT_NE(campaign::summary(out).find("mu0 from lender: r2 not finished"), std::string::npos);
  EXPECT_NE(out.report.find("mu0 from lender: r2 not finished"), std::string::npos) << out.report;
  const auto csv = read_file(campaign::products_of(scene).csv);
  EXPECT_NE(csv.find("# pd: mu0 from lender: r2 not finished"), std::string::npos) << csv;
  const auto f = h5::File::open_read(campaign::products_of(scene).h5);
  EXPECT_TRUE(std::isnan(f.attribute_double("/methods/pd", "mu0")));
  const auto mu_r = f.read_doubles("/methods/pd/table/mu_r");
  ASSERT_FALSE(mu_r.empty());
  for (double v : mu_r) EXPECT_TRUE(std::isnan(v));
  EXPECT_NE(f.attribute_string("/methods/pd", "mu0_problem").find("r2 not finished"), std::string::npos);
  const auto files = f.read_string("/mu0_from/files");
  EXPECT_NE(files.find("lender.runs/pd-c0.000-r2.h5 not finished"), std::string::npos) << files;
}

// A lender that continues its runs beyond this campaign's last step (another max_steps) made a run
// this campaign would not make: refused, naming the file and the steps.
TEST_F(Mu0From, ABorrowedRunContinuedBeyondThisCampaignsLastStepIsRefused) {
  const std::string keys = "fluid_particles: 400\nrealizations: 1\nsteps: 600\nmin_window_correlation_times: 1000\n"
                           "base: {sample_interval: 10}\nfit: {bootstrap_samples: 0}\n";
  write_text_atomically(dir_->path() / "long.yaml", "name: long\nconcentrations: [0]\nmax_steps: 1200\n" + keys);
  campaign::CampaignControl control;
  control.cores = 1;
  const auto lender = campaign::run_campaign(campaign::load_campaign_scene(dir_->path() / "long.yaml"), control);
  ASSERT_EQ(lender.finished, 1u) << campaign::summary(lender);
  // 1000 tau_int are out of reach: the lender took its run on to its max_steps, 1200.
  ASSERT_EQ(h5::File::open_read(dir_->path() / "long.runs" / "pd-c0.000-r1.h5").attribute_int("/status", "step"), 1200);
  write_text_atomically(dir_->path() / "capped.yaml", "name: capped\nmu0_from: long\nconcentrations: [0.2]\n" + keys);
  const auto m = refusal(campaign::load_campaign_scene(dir_->path() / "capped.yaml"));
  EXPECT_NE(m.find("long.runs/pd-c0.000-r1.h5 ran to step 1200"), std::string::npos) << m;
  EXPECT_NE(m.find("max_steps 0, steps 600"), std::string::npos) << m;
}

TEST(CampaignLock, RefusesASecondHolderAndIsReleased) {
  test_support::TempDir dir("lock");
  const auto path = dir.path() / "x.lock";
  {
    campaign::CampaignLock first(path);
    try {
      campaign::CampaignLock second(path);
      FAIL() << "the second lock was granted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("already running"), std::string::npos) << m;
      EXPECT_NE(m.find("pid " + std::to_string(getpid())), std::string::npos) << m;
    }
  }
  campaign::CampaignLock again(path);  // released with the first
  SUCCEED();
}

TEST(CampaignRuns, ARunThatCannotBeBuiltIsRecordedAsFailedNotFatal) {
  test_support::TempDir dir("failing");
  // At N = 400 and R/L = 0.05 the discs are too small for two rings (R < 2a): every run
  // with discs fails with the PD scene's message; the pure-fluid runs finish.
  write_text_atomically(dir.path() / "small.yaml", R"(name: small
fluid_particles: 400
concentrations: [0, 0.2]
realizations: 1
steps: 500
base: {sample_interval: 10}
)");
  const auto scene = campaign::load_campaign_scene(dir.path() / "small.yaml");
  campaign::CampaignControl control;
  control.cores = 1;
  const auto out = campaign::run_campaign(scene, control);
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(out.finished, 1u);
  EXPECT_EQ(out.failed, 1u);
  ASSERT_EQ(out.failures.size(), 1u);
  EXPECT_NE(out.failures[0].find("radius_over_length"), std::string::npos) << out.failures[0];
  // Started again, the failed run is not retried (it would fail the same way) ...
  const auto again = campaign::run_campaign(scene, control);
  EXPECT_EQ(again.ran_now, 0u);
  EXPECT_EQ(again.failed, 1u);
  // ... unless asked.
  control.retry_failed = true;
  const auto retried = campaign::run_campaign(scene, control);
  EXPECT_EQ(retried.failed, 1u);
  EXPECT_EQ(retried.failures.size(), 1u);
}

// Issue 12: a run whose window is short of min_window tau_int (or whose steady state is
// not reliable) is continued from its checkpoint up to max_steps; the decision is the
// run's own, so a second start of the finished campaign runs nothing more.
TEST(CampaignRuns, ShortRunsAreContinuedToMaxSteps) {
  test_support::TempDir dir("continued");
  write_text_atomically(dir.path() / "k.yaml", R"(name: k
fluid_particles: 400
concentrations: [0]
realizations: 1
steps: 600
max_steps: 3000
min_window_correlation_times: 1000
base: {sample_interval: 10}
)");
  const auto scene = campaign::load_campaign_scene(dir.path() / "k.yaml");
  campaign::CampaignControl control;
  control.cores = 1;
  const auto out = campaign::run_campaign(scene, control);
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(out.finished, 1u);
  // 1000 tau_int is out of reach: continued (600 -> 1200 -> ... ) to max_steps and kept.
  const auto run = campaign::products_of(scene).runs / "pd-c0.000-r1.h5";
  const auto f = h5::File::open_read(run);
  EXPECT_EQ(f.read_string("/status"), "finished");
  EXPECT_EQ(f.attribute_int("/status", "step"), 3000);
  EXPECT_EQ(f.read_ints("/series/step").size(), 301u);
  EXPECT_GT(f.attribute_int("/performance", "segments"), 1);
  // Kept in the file, flagged, not in the table: the CSV counts it.
  const auto csv = read_file(campaign::products_of(scene).csv);
  EXPECT_NE(csv.find("# pd c = 0: 0 of 1 finished runs accepted"), std::string::npos) << csv;
  const auto again = campaign::run_campaign(scene, control);
  EXPECT_EQ(again.ran_now, 0u);
}

TEST(CampaignRuns, AChangedSceneDoesNotReuseForeignRunFiles) {
  test_support::TempDir dir("changed");
  std::string text = R"(name: c
fluid_particles: 400
concentrations: [0]
realizations: 1
steps: 300
base: {sample_interval: 10}
)";
  write_text_atomically(dir.path() / "c.yaml", text);
  campaign::CampaignControl control;
  control.cores = 1;
  ASSERT_TRUE(campaign::run_campaign(campaign::load_campaign_scene(dir.path() / "c.yaml"), control).complete);
  text.replace(text.find("steps: 300"), 10, "steps: 400");
  write_text_atomically(dir.path() / "c.yaml", text);
  try {
    campaign::run_campaign(campaign::load_campaign_scene(dir.path() / "c.yaml"), control);
    FAIL() << "a campaign with other steps reused the old run files";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("different scene"), std::string::npos) << e.what();
  }
}

}  // namespace
