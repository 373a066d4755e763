// The run driver against the mock channel (mock_simulation.hpp), whose viscosity,
// relaxation and noise are known: result layout, eq. (5), checkpoint/resume bit for bit,
// stop on request and on SIGTERM, adaptive stop, atomic output, blow-ups, bad scenes.
#include <suspension/run/run.hpp>
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <csignal>

#include "mock_simulation.hpp"
#include "test_support.hpp"

namespace suspension::testing {
namespace {

class Driver : public ::testing::Test {
 protected:
  void SetUp() override { register_mock_method(); }
  TempDirectory dir;
};


TEST_F(Driver, ResultFileHoldsTheLayoutAndEquationFive) {
  const auto out = dir / "run.h5";
  const auto outcome = channel::run_scene(mock_scene(), "mock.yaml", quiet_control(out));
  ASSERT_EQ(outcome.status, channel::RunStatus::finished) << outcome.message;
  EXPECT_EQ(outcome.steps, 20000);

  auto f = h5::File::open_read(out);
  EXPECT_EQ(f.read_string("/status"), "finished");
  EXPECT_EQ(f.attribute_string("/", "format"), "suspension-channel-result");
  EXPECT_TRUE(f.has_attribute("/", "commit"));
  EXPECT_TRUE(f.has_attribute("/", "created"));
  EXPECT_EQ(f.read_string("/scene"), mock_scene());
  // 2001 samples: t = 0 and every 10 steps.
  const auto time = f.read_doubles("/series/time");
  ASSERT_EQ(time.size(), 2001u);
  EXPECT_DOUBLE_EQ(time.back(), 2000.0);
  for (const char* name : {"/series/v_av", "/series/wall_time", "/series/cpu_time", "/series/kinetic_energy",
                           "/series/potential_energy", "/series/temperature", "/series/momentum_x",
                           "/series/momentum_y"}) {
    EXPECT_EQ(f.read_doubles(name).size(), 2001u) << name;
  }
  // CPU seconds (1 thread: the run's thread clock) grow, never faster than the wall clock.
  {
    const auto wall = f.read_doubles("/series/wall_time"), cpu = f.read_doubles("/series/cpu_time");
    for (std::size_t i = 1; i < cpu.size(); ++i) {
      ASSERT_GE(cpu[i], cpu[i - 1]) << i;
      ASSERT_LE(cpu[i] - cpu[0], wall[i] - wall[0] + 1e-3) << i;
    }
    EXPECT_GT(cpu.back(), cpu.front());
    EXPECT_TRUE(f.has_attribute("/series/cpu_time", "units"));
    EXPECT_NEAR(f.read_scalar("/performance/cpu_seconds"), cpu.back(), 1e-2 + 0.1 * cpu.back());
  }
  for (const char* name : {"/series/time", "/series/v_av", "/profile/y", "/profile/vx", "/profile/temperature",
                           "/result/viscosity", "/result/viscosity_stderr", "/result/viscosity_profile",
                           "/result/viscosity_profile_stderr", "/result/density", "/result/temperature",
                           "/result/reynolds_number", "/result/steady_start_time", "/result/relaxation_time"}) {
    EXPECT_TRUE(f.has_attribute(name, "units")) << name;
  }
  EXPECT_EQ(f.read_doubles("/profile/y").size(), 20u);
  EXPECT_EQ(f.read_doubles("/profile/vx_stderr").size(), 20u);
  // Parameters: the driver's, the channel constants and the method's.
  EXPECT_EQ(f.attribute_string("/parameters/driver", "method"), "mock");
  EXPECT_EQ(f.attribute_int("/parameters/driver", "seed"), 7);
  EXPECT_EQ(f.attribute_int("/parameters/driver", "sample_interval"), 10);
  EXPECT_TRUE(f.has_attribute("/parameters/driver", "sample_interval_units"));
  EXPECT_DOUBLE_EQ(f.attribute_double("/parameters/channel", "length"), 10.0);
  EXPECT_DOUBLE_EQ(f.attribute_double("/parameters/mock", "viscosity"), 0.2);

  // Eq. (5) on the stored series: the mean of v_av over the steady window.
  MockParameters truth;
  const auto v = f.read_doubles("/series/v_av");
  const auto start = static_cast<std::size_t>(f.attribute_int("/profile", "first_sample"));
  double sum = 0;
  for (std::size_t i = start; i < v.size(); ++i) sum += v[i];
  const double v_mean = sum / static_cast<double>(v.size() - start);
  const double mu = f.read_scalar("/result/viscosity");
  EXPECT_NEAR(mu, truth.density * truth.body_force * 100.0 / (12 * v_mean), 1e-12 * mu);
  // ... and it is the mock's viscosity within the stated error (4 sigma: fails 1 in 16000).
  const double se = f.read_scalar("/result/viscosity_stderr");
  EXPECT_GT(se, 0);
  EXPECT_NEAR(mu, truth.viscosity, 4 * se);
  // The error is the AR(1) one: per sample phi = exp(-10 dt / noise_time), var(mean) =
  // sigma^2 (1 + phi) / ((1 - phi) n); blocking is within ~20% of it at this length.
  const double phi = std::exp(-10 * truth.time_step / truth.noise_time);
  const double expected_rel = truth.noise * std::sqrt((1 + phi) / ((1 - phi) * static_cast<double>(v.size() - start)));
  EXPECT_NEAR(se / mu, expected_rel, 0.3 * expected_rel);
  // The profile curvature gives the same viscosity, independently (other noise).
  const double mu_profile = f.read_scalar("/result/viscosity_profile");
  const double se_profile = f.read_scalar("/result/viscosity_profile_stderr");
  EXPECT_GT(se_profile, 0);
  EXPECT_NEAR(mu_profile, truth.viscosity, 4 * std::hypot(se_profile, se));
  // The steady state starts after the transient (v_0 = 2 v_inf, noise 2%: the bias falls
  // below the noise after ln(50) tau ~ 4 tau) and well before the end.
  const double t0 = f.read_scalar("/result/steady_start_time");
  EXPECT_GT(t0, 1.0 * truth.relaxation_time);
  EXPECT_LT(t0, 10.0 * truth.relaxation_time);
  EXPECT_NEAR(f.read_scalar("/result/relaxation_time"), truth.relaxation_time, 0.2 * truth.relaxation_time);
  // Re = rho_s v_av L / mu_s.
  EXPECT_NEAR(f.read_scalar("/result/reynolds_number"), truth.density * v_mean * 10.0 / mu, 1e-9);
  EXPECT_DOUBLE_EQ(f.read_scalar("/result/density"), truth.density);
  EXPECT_NEAR(f.read_scalar("/result/temperature"), 0.0375, 1e-4);
  // The outcome carries the same numbers.
  EXPECT_DOUBLE_EQ(outcome.estimates.viscosity, mu);
  EXPECT_TRUE(outcome.estimates.steady);
  // Nothing else left in the directory (no temporary files).
  EXPECT_EQ(dir.listing(), "run.h5 ");
}

// Continuation (issue 12, a campaign's max_steps): a finished run taken on from its final
// checkpoint to a later last step equals a run made that long from the start, bit for bit;
// the extended last step survives an interruption of the continuation; without a later
// step a finished run is left alone.
TEST_F(Driver, FinishedRunContinuedToMoreStepsEqualsALongerRunBitForBit) {
  const auto longer = dir / "longer.h5", continued = dir / "continued.h5";
  ASSERT_EQ(channel::run_scene(mock_scene(), "mock.yaml", quiet_control(longer)).status, channel::RunStatus::finished);
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 8000\n"), "mock.yaml", quiet_control(continued)).status,
            channel::RunStatus::finished);
  auto control = quiet_control(continued);
  EXPECT_EQ(channel::resume_run(continued, control).steps, 8000);  // nothing to do
  int chunks = 0;
  control.steps = 20000;
  control.stop_requested = [&] { return ++chunks == 300; };
  ASSERT_EQ(channel::resume_run(continued, control).status, channel::RunStatus::stopped);
  control.steps.reset();  // the extended last step is in the checkpoint
  control.stop_requested = nullptr;
  const auto last = channel::resume_run(continued, control);
  ASSERT_EQ(last.status, channel::RunStatus::finished);
  EXPECT_EQ(last.steps, 20000);
  expect_same_results(longer, continued);
}

TEST_F(Driver, StoppedAndResumedRunEqualsUninterruptedBitForBit) {
  const auto whole = dir / "whole.h5", parts = dir / "parts.h5";
  ASSERT_EQ(channel::run_scene(mock_scene(), "mock.yaml", quiet_control(whole)).status, channel::RunStatus::finished);

  // Stop twice (after 37 and after 411 chunks), resuming each time.
  int chunks = 0, stop_at = 37;
  auto control = quiet_control(parts);
  control.stop_requested = [&] { return ++chunks == stop_at; };
  auto first = channel::run_scene(mock_scene(), "mock.yaml", control);
  ASSERT_EQ(first.status, channel::RunStatus::stopped);
  EXPECT_EQ(first.steps, 370);
  EXPECT_EQ(h5::File::open_read(parts).read_string("/status"), "stopped");
  chunks = 0;
  stop_at = 411;
  auto second = channel::resume_run(parts, control);
  ASSERT_EQ(second.status, channel::RunStatus::stopped);
  EXPECT_EQ(second.steps, 370 + 4110);
  control.stop_requested = nullptr;
  auto last = channel::resume_run(parts, control);
  ASSERT_EQ(last.status, channel::RunStatus::finished) << last.message;
  EXPECT_EQ(last.steps, 20000);
  EXPECT_EQ(h5::File::open_read(parts).attribute_int("/performance", "segments"), 3);
  expect_same_results(whole, parts);
  // Resuming a finished run does nothing.
  const auto again = channel::resume_run(parts, control);
  EXPECT_EQ(again.status, channel::RunStatus::finished);
  EXPECT_NE(again.message.find("already finished"), std::string::npos);
}

// profile_interval (src/run/README.md): the profile sampled on its own interval. Equal to
// sample_interval it is the default bit for bit; denser (every 2 steps against the series'
// 10) the steady profile averages 5x the samples over the same window while the series is
// untouched, and a stopped and resumed run equals the uninterrupted one bit for bit; sparser
// (every 30) a third. Counts exact: the mock's steady window is the same in all three.
TEST_F(Driver, TheProfileHasItsOwnSamplingInterval) {
  const auto plain = dir / "plain.h5", same = dir / "same.h5", dense = dir / "dense.h5", sparse = dir / "sparse.h5",
             parts = dir / "parts.h5";
  ASSERT_EQ(channel::run_scene(mock_scene(), "mock.yaml", quiet_control(plain)).status, channel::RunStatus::finished);
  ASSERT_EQ(channel::run_scene(mock_scene("profile_interval: 10\n"), "mock.yaml", quiet_control(same)).status,
            channel::RunStatus::finished);
  expect_same_results(plain, same);
  ASSERT_EQ(channel::run_scene(mock_scene("profile_interval: 2\n"), "mock.yaml", quiet_control(dense)).status,
            channel::RunStatus::finished);
  ASSERT_EQ(channel::run_scene(mock_scene("profile_interval: 30\n"), "mock.yaml", quiet_control(sparse)).status,
            channel::RunStatus::finished);
  const auto fp = h5::File::open_read(plain), fd = h5::File::open_read(dense), fs = h5::File::open_read(sparse);
  EXPECT_EQ(fp.read_doubles("/series/v_av"), fd.read_doubles("/series/v_av"));
  EXPECT_EQ(fp.read_scalar("/result/viscosity"), fd.read_scalar("/result/viscosity"));
  const auto first = fp.attribute_int("/profile", "first_sample");
  ASSERT_EQ(fd.attribute_int("/profile", "first_sample"), first);
  const auto samples = fp.attribute_int("/profile", "samples");
  ASSERT_GT(samples, 100);
  // Blocks of 50 profile samples: the window's first block may start up to a block late.
  EXPECT_NEAR(static_cast<double>(fd.attribute_int("/profile", "samples")), 5.0 * static_cast<double>(samples), 50.0);
  EXPECT_NEAR(static_cast<double>(fs.attribute_int("/profile", "samples")), static_cast<double>(samples) / 3.0, 50.0);
  EXPECT_NE(fp.read_scalar("/result/viscosity_profile"), fd.read_scalar("/result/viscosity_profile"));

  int chunks = 0;
  auto control = quiet_control(parts);
  control.stop_requested = [&] { return ++chunks == 777; };  // between two series samples
  ASSERT_EQ(channel::run_scene(mock_scene("profile_interval: 2\n"), "mock.yaml", control).status,
            channel::RunStatus::stopped);
  control.stop_requested = nullptr;
  ASSERT_EQ(channel::resume_run(parts, control).status, channel::RunStatus::finished);
  expect_same_results(dense, parts);
}

TEST_F(Driver, PeriodicCheckpointsDoNotChangeTheResult) {
  const auto whole = dir / "whole.h5", often = dir / "often.h5";
  ASSERT_EQ(channel::run_scene(mock_scene(), "mock.yaml", quiet_control(whole)).status, channel::RunStatus::finished);
  // A checkpoint after every chunk (interval 1e-9 s) and a slow mock.
  ASSERT_EQ(channel::run_scene(mock_scene("checkpoint_interval: 1e-9\nsteps: 1500\n"), "mock.yaml", quiet_control(often))
                .status,
            channel::RunStatus::finished);
  auto a = h5::File::open_read(whole).read_doubles("/series/v_av");
  auto b = h5::File::open_read(often).read_doubles("/series/v_av");
  ASSERT_EQ(b.size(), 151u);
  for (std::size_t i = 0; i < b.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
}

TEST_F(Driver, SigtermStopsWithACheckpointAndTheResumeMatches) {
  const auto whole = dir / "whole.h5", parts = dir / "parts.h5";
  ASSERT_EQ(channel::run_scene(mock_scene(), "mock.yaml", quiet_control(whole)).status, channel::RunStatus::finished);
  {
    channel::StopSignals signals;
    auto control = quiet_control(parts);
    control.stop_requested = [] { return channel::StopSignals::received(); };
    // The mock raises SIGTERM inside advance() at step 5555: the driver stops after that chunk.
    const auto scene = mock_scene("", "  raise_signal_step: 5555\n");
    const auto stopped = channel::run_scene(scene, "mock.yaml", control);
    ASSERT_EQ(stopped.status, channel::RunStatus::stopped);
    EXPECT_EQ(channel::StopSignals::last_signal(), SIGTERM);
    EXPECT_EQ(stopped.steps, 5560);
  }
  // The resumed run reads the scene from the file (raise_signal_step is behind it).
  const auto resumed = channel::resume_run(parts, quiet_control(parts));
  ASSERT_EQ(resumed.status, channel::RunStatus::finished) << resumed.message;
  expect_same_results(whole, parts);
}

TEST_F(Driver, TargetErrorStopsTheRunDeterministically) {
  const auto out = dir / "target.h5", parts = dir / "target-parts.h5";
  const auto scene = mock_scene("steps: 400000\ntarget_error: 0.001\n");
  const auto outcome = channel::run_scene(scene, "mock.yaml", quiet_control(out));
  ASSERT_EQ(outcome.status, channel::RunStatus::finished);
  EXPECT_TRUE(outcome.target_reached);
  EXPECT_LT(outcome.steps, 400000);
  EXPECT_LE(outcome.estimates.relative_error(), 0.001);
  EXPECT_TRUE(outcome.estimates.error_reliable);
  auto f = h5::File::open_read(out);
  EXPECT_EQ(f.attribute_int("/result", "target_reached"), 1);
  EXPECT_LE(f.read_scalar("/result/viscosity_relative_stderr"), 0.001);
  // The stop decision depends on the sample count only: a stopped and resumed run stops
  // at the same step.
  int chunks = 0;
  auto control = quiet_control(parts);
  control.stop_requested = [&] { return ++chunks == 500; };
  ASSERT_EQ(channel::run_scene(scene, "mock.yaml", control).status, channel::RunStatus::stopped);
  const auto resumed = channel::resume_run(parts, quiet_control(parts));
  EXPECT_EQ(resumed.steps, outcome.steps);
  expect_same_results(out, parts);
}

TEST_F(Driver, TargetErrorWaitsForMinSteps) {
  const auto out = dir / "min.h5";
  // 1% is reached after ~1000 steps; min_steps holds the stop back to the first scheduled
  // analysis after step 25000 (every 64 samples up to 4096 samples).
  const auto outcome = channel::run_scene(mock_scene("steps: 400000\ntarget_error: 0.01\nmin_steps: 25000\n"),
                                          "mock.yaml", quiet_control(out));
  ASSERT_EQ(outcome.status, channel::RunStatus::finished);
  EXPECT_TRUE(outcome.target_reached);
  EXPECT_GE(outcome.steps, 25000);
  EXPECT_LE(outcome.steps, 25600);
}

TEST_F(Driver, BlowUpStopsWithAMessageNamingTheStepAndKeepsTheCheckpoint) {
  const auto out = dir / "blow.h5";
  auto control = quiet_control(out);
  const auto outcome =
      channel::run_scene(mock_scene("checkpoint_interval: 1e-9\n", "  blow_up_step: 777\n"), "mock.yaml", control);
  ASSERT_EQ(outcome.status, channel::RunStatus::failed);
  // The mock breaks at step 777; the health check after the chunk 770..780 sees it.
  EXPECT_NE(outcome.message.find("between steps 770 and 780"), std::string::npos) << outcome.message;
  EXPECT_NE(outcome.message.find("not finite at step 780"), std::string::npos) << outcome.message;
  auto f = h5::File::open_read(out);
  EXPECT_EQ(f.read_string("/status"), "failed");
  EXPECT_NE(f.attribute_string("/status", "message").find("step 780"), std::string::npos);
  EXPECT_EQ(f.attribute_int("/status", "step"), 780);
  // The last good checkpoint (step 770, written after the last healthy chunk) is intact.
  EXPECT_EQ(f.attribute_int("/checkpoint/driver", "step"), 770);
  EXPECT_EQ(f.read_ints("/series/step").back(), 770);
  // A resume would fail again the same way: refused, saying why.
  try {
    channel::resume_run(out, control);
    FAIL() << "resume of a failed run was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("failed"), std::string::npos) << e.what();
  }
}

TEST_F(Driver, SteadyWindowWaitsForTheTemperature) {
  // T relaxes 5x slower than v_av: the window starts when T is steady as well.
  const auto out = dir / "heat.h5";
  ASSERT_EQ(channel::run_scene(mock_scene("", "  heating_time: 100\n"), "mock.yaml", quiet_control(out)).status,
            channel::RunStatus::finished);
  auto f = h5::File::open_read(out);
  const double start = f.read_scalar("/result/steady_start_time");
  EXPECT_LT(f.read_scalar("/result/steady_start_time_v_av"), start);
  EXPECT_EQ(f.read_scalar("/result/steady_start_time_temperature"), start);
  EXPECT_GT(start, 200.0);  // 50% amplitude against 1% noise: ln 50 ~ 4 heating times
  EXPECT_EQ(f.attribute_int("/result", "steady_state_reliable"), 1);
}

TEST_F(Driver, NonFiniteSampleStopsTheRunEvenWhenTheHealthCheckMissesIt) {
  const auto out = dir / "nan.h5";
  const auto outcome = channel::run_scene(mock_scene("", "  nan_sample_step: 1000\n"), "mock.yaml", quiet_control(out));
  ASSERT_EQ(outcome.status, channel::RunStatus::failed);
  EXPECT_NE(outcome.message.find("sample at step 1000 has v_av = nan"), std::string::npos) << outcome.message;
  EXPECT_EQ(h5::File::open_read(out).read_string("/status"), "failed");
}

TEST_F(Driver, NoiselessSeriesStillFinishes) {
  // A constant steady series (no noise): whatever the statistics make of it, the run ends.
  const auto out = dir / "quiet.h5";
  const auto outcome = channel::run_scene(mock_scene("steps: 5000\n", "  noise: 0\n  profile_noise: 0\n"), "mock.yaml",
                                          quiet_control(out));
  EXPECT_EQ(outcome.status, channel::RunStatus::finished) << outcome.message;
  auto f = h5::File::open_read(out);
  EXPECT_EQ(f.read_string("/status"), "finished");
  EXPECT_TRUE(f.has_attribute("/result", "analysis_error"));
}

TEST_F(Driver, ThrowDuringACheckpointLeavesTheLastOneIntactAndNoTemporaryFile) {
  const auto out = dir / "atomic.h5";
  // The mock refuses to write its state from step 500 on: the first checkpoints succeed,
  // then a write fails half-way through the file.
  EXPECT_THROW(channel::run_scene(mock_scene("checkpoint_interval: 1e-9\n", "  fail_checkpoint_step: 500\n"),
                                  "mock.yaml", quiet_control(out)),
               Error);
  EXPECT_EQ(dir.listing(), "atomic.h5 ");
  auto f = h5::File::open_read(out);
  EXPECT_EQ(f.read_string("/status"), "running");
  EXPECT_EQ(f.attribute_int("/checkpoint/driver", "step"), 490);
  EXPECT_EQ(f.read_ints("/series/step").back(), 490);
}

TEST_F(Driver, FailureBeforeTheFirstCheckpointLeavesNoFile) {
  const auto out = dir / "none.h5";
  EXPECT_THROW(channel::run_scene(mock_scene("", "  fail_checkpoint_step: 0\n"), "mock.yaml", quiet_control(out)), Error);
  EXPECT_EQ(dir.listing(), "");
}

TEST_F(Driver, UnfinishedRunIsNotReplacedWithoutForce) {
  const auto out = dir / "keep.h5";
  auto control = quiet_control(out);
  control.stop_requested = [] { return true; };
  ASSERT_EQ(channel::run_scene(mock_scene(), "mock.yaml", control).status, channel::RunStatus::stopped);
  control.stop_requested = nullptr;
  try {
    channel::run_scene(mock_scene(), "mock.yaml", control);
    FAIL() << "an unfinished run was replaced";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  control.force = true;
  EXPECT_EQ(channel::run_scene(mock_scene(), "mock.yaml", control).status, channel::RunStatus::finished);
}

// Bad scenes: the error names the file, the key, the value and what is allowed.
void expect_input_error(const std::string& scene, const std::string& key, const std::string& fragment = "") {
  TempDirectory dir;
  try {
    channel::run_scene(scene, "bad.yaml", quiet_control(dir / "bad.h5"));
    FAIL() << "accepted: " << scene;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    if (!fragment.empty()) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(dir.listing(), "") << "a bad scene left files";
}

TEST_F(Driver, BadScenesNameTheKey) {
  expect_input_error(mock_scene("stepz: 10\n"), "stepz");
  expect_input_error(mock_scene("", "  viscosty: 1\n"), "mock.viscosty");
  expect_input_error(mock_scene("snapshots: {interval: 10, fil: x.h5md}\n"), "snapshots.fil");
  expect_input_error(mock_scene("steps: lots\n"), "steps");
  expect_input_error(mock_scene("sample_interval: 0\n"), "sample_interval");
  expect_input_error(mock_scene("target_error: 1.5\n"), "target_error");
  expect_input_error(mock_scene("threads: -1\n"), "threads");
  expect_input_error(mock_scene("checkpoint_interval: 0\n"), "checkpoint_interval");
  expect_input_error(mock_scene("profile_fit_margin: 0.5\n"), "profile_fit_margin");
  expect_input_error("method: lbm\nsteps: 10\n", "method", "mock");
  expect_input_error("steps: 10\n", "method", "required");
}

TEST_F(Driver, ProgressIsReportedAndTheSummarySaysWhatWasMeasured) {
  const auto out = dir / "progress.h5";
  auto control = quiet_control(out);
  int calls = 0;
  channel::Progress last;
  control.progress_interval = 0;  // every chunk
  control.progress = [&](const channel::Progress& p) {
    ++calls;
    last = p;
  };
  const auto outcome = channel::run_scene(mock_scene("steps: 5000\n"), "mock.yaml", control);
  EXPECT_GT(calls, 100);
  EXPECT_EQ(last.step, 5000);
  EXPECT_EQ(last.steps, 5000);
  EXPECT_GT(last.steps_per_second, 0);
  EXPECT_TRUE(last.estimates.steady);
  const auto text = channel::summary(outcome);
  EXPECT_NE(text.find("mu_s (eq. 5)"), std::string::npos) << text;
  EXPECT_NE(text.find("mu_s (profile)"), std::string::npos) << text;
  EXPECT_NE(text.find("Re ="), std::string::npos) << text;
}

// Issue 13: the scene is read once, at the edge, into a typed RunScene; the driver runs from
// the typed keys and keeps the text only as provenance. So a RunScene whose text says
// something else (here: a comment) runs what its typed keys say, and the result file
// stores the text as given. Exact: the step count and the stored string.
TEST_F(Driver, RunsTheTypedSceneAndKeepsItsTextOnlyAsProvenance) {
  auto scene = channel::read_run_scene(mock_scene(), "mock.yaml");
  EXPECT_EQ(scene.options.method, "mock");
  EXPECT_EQ(scene.method.method, "mock");
  EXPECT_EQ(scene.method.file, "mock.yaml");
  EXPECT_EQ(scene.options.steps, 20000);
  scene.options.steps = 3000;  // a typed change the text does not know about
  scene.text = "# provenance only\n";
  const auto out = dir / "typed.h5";
  const auto outcome = channel::run_scene(scene, quiet_control(out));
  ASSERT_EQ(outcome.status, channel::RunStatus::finished) << outcome.message;
  EXPECT_EQ(outcome.steps, 3000);
  auto f = h5::File::open_read(out);
  EXPECT_EQ(f.read_string("/scene"), "# provenance only\n");
  EXPECT_EQ(f.attribute_string("/scene", "file"), "mock.yaml");
}

// The reading at the edge rejects what the driver used to reject later: an unknown key
// (after both the driver and the method have read theirs) and an unknown method, each
// naming the file and the key.
TEST_F(Driver, ReadingTheSceneRejectsUnknownKeysAndMethods) {
  try {
    channel::read_run_scene(mock_scene() + "stepz: 10\n", "typo.yaml");
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "typo.yaml");
    EXPECT_NE(std::string(e.what()).find("stepz"), std::string::npos) << e.what();
  }
  try {
    channel::read_run_scene("method: nosuch\nsteps: 10\n", "method.yaml");
    FAIL() << "an unknown method was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "method");
    EXPECT_NE(std::string(e.what()).find("mock"), std::string::npos) << e.what();  // the allowed names
  }
}

TEST(Registry, RegistersAndBuildsByName) {
  register_mock_method();
  const auto names = channel::registered_methods();
  EXPECT_NE(std::find(names.begin(), names.end(), "mock"), names.end());
  auto scene = yaml::Reader::load_string("mock: {viscosity: 0.5}\n", "<test>");
  auto sim = channel::make_simulation("mock", scene, channel::CommonOptions{});
  EXPECT_EQ(sim->method(), "mock");
  // A second registration under the same name replaces the first and says so; a build
  // that makes nothing is an error, not a null simulation.
  EXPECT_FALSE(channel::register_method(
      "mock",
      [](yaml::Reader&, const channel::CommonOptions&) {
        channel::MethodParameters p;
        p.value = std::make_shared<const int>(0);
        return p;
      },
      [](const channel::MethodParameters&, const channel::CommonOptions&) {
        return std::unique_ptr<channel::Simulation>();
      }));
  auto again = yaml::Reader::load_string("mock: {}\n", "<test>");
  EXPECT_THROW(channel::make_simulation("mock", again, channel::CommonOptions{}), Error);
  register_mock_method();  // restore the real functions
}

TEST(ProfileBins, AddsToTheBinOfY) {
  channel::ProfileBins bins;
  bins.length = 10;
  bins.bins = 5;
  bins.add(0.0, 1.0, 0.5);
  bins.add(1.99, 3.0, 0.5);
  bins.add(2.0, 5.0, 1.0);
  bins.add(10.0, 7.0, 2.0);   // on the upper edge: last bin
  bins.add(-1e-12, 1.0, 0.0); // a rounding error below 0: first bin
  ASSERT_EQ(bins.count.size(), 5u);
  EXPECT_EQ(bins.count, (std::vector<double>{3, 1, 0, 0, 1}));
  EXPECT_EQ(bins.sum_vx, (std::vector<double>{5, 5, 0, 0, 7}));
  EXPECT_EQ(bins.sum_vx2, (std::vector<double>{11, 25, 0, 0, 49}));
  EXPECT_EQ(bins.sum_thermal, (std::vector<double>{1, 1, 0, 0, 2}));
}

}  // namespace
}  // namespace suspension::testing
