// The error-against-run-time report on result files of the mock channel.
#include <suspension/run/report.hpp>
#include <suspension/run/run.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "estimator.hpp"
#include "mock_simulation.hpp"
#include "test_support.hpp"

namespace suspension::testing {
namespace {

// The mock's v_av noise is AR(1) per step, phi_step = exp(-dt / noise_time); sampled every
// `sample_interval` steps it is AR(1) with phi = exp(-dt * interval / noise_time), whose
// mean over w samples has the exact variance
//     var = sigma^2 / w * [ (1 + phi) / (1 - phi) - 2 phi (1 - phi^w) / (w (1 - phi)^2) ]
// and tau_int = (1 + phi) / (2 (1 - phi)) samples.
double ar1_relative_error(double phi, double w, double relative_sigma) {
  const double g = (1 + phi) / (1 - phi) - 2 * phi * (1 - std::pow(phi, w)) / (w * (1 - phi) * (1 - phi));
  return relative_sigma * std::sqrt(g / w);
}

// The flux-mode floor in the run's own estimates (estimator.hpp): a PD or SPH channel
// (ChannelConstants::flux_mode_floor) whose blocking estimate of tau_int lies below
// rho_s L^2 / (12 mu_s) reports the floor, its errors of v_av, mu_s and Re raised by
// sqrt(floor / estimate) and its effective samples lowered by estimate / floor (the stderr
// of a mean is sqrt(2 tau_int var / T)); the estimate is kept. A longer estimate, or a test
// double without the flag, is left alone. Exact arithmetic: 1e-12.
TEST(ChannelEstimates, TheFluxModeFloorRaisesTheErrorsOfAShortCorrelationTime) {
  channel::ChannelConstants c;
  c.density = 1.5;
  c.length = 40.0;
  c.flux_mode_floor = true;
  channel::Estimates e;
  e.viscosity = 2.0;  // floor = 1.5 * 1600 / 24 = 100
  e.viscosity_stderr = 0.02;
  e.v_av_stderr = 0.003;
  e.reynolds_stderr = 0.5;
  e.effective_samples = 80.0;
  e.correlation_time = 25.0;
  auto floored = e;
  channel::apply_flux_mode_floor(floored, c);
  EXPECT_NEAR(floored.correlation_time_floor, 100.0, 1e-12);
  EXPECT_NEAR(floored.correlation_time_estimate, 25.0, 1e-12);
  EXPECT_NEAR(floored.correlation_time, 100.0, 1e-12);
  EXPECT_NEAR(floored.error_scale, 2.0, 1e-12);
  EXPECT_NEAR(floored.viscosity_stderr, 0.04, 1e-12);
  EXPECT_NEAR(floored.v_av_stderr, 0.006, 1e-12);
  EXPECT_NEAR(floored.reynolds_stderr, 1.0, 1e-12);
  EXPECT_NEAR(floored.effective_samples, 20.0, 1e-12);

  auto longer = e;
  longer.correlation_time = 150.0;
  channel::apply_flux_mode_floor(longer, c);
  EXPECT_NEAR(longer.correlation_time, 150.0, 0.0);
  EXPECT_NEAR(longer.correlation_time_floor, 100.0, 1e-12);
  EXPECT_EQ(longer.error_scale, 1.0);
  EXPECT_EQ(longer.viscosity_stderr, 0.02);

  auto mock = e;
  c.flux_mode_floor = false;
  channel::apply_flux_mode_floor(mock, c);
  EXPECT_EQ(mock.correlation_time, 25.0);
  EXPECT_EQ(mock.correlation_time_estimate, 25.0);
  EXPECT_TRUE(std::isnan(mock.correlation_time_floor));
  EXPECT_EQ(mock.viscosity_stderr, 0.02);
}

TEST(ErrorVsTime, MatchesTheAnalyticErrorOfAnAr1Series) {
  register_mock_method();
  TempDirectory dir;
  const auto out = dir / "ar1.h5";
  // dt = 0.1, 10 steps per sample, noise_time 5: phi = exp(-0.2), tau_int = 5.02 samples;
  // 1e5 steps = 1e4 samples ~ 2000 tau_int. No transient (initial_ratio 1), so the whole
  // series after the detected start is the stationary AR(1).
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 100000\n", "  noise_time: 5\n  initial_ratio: 1\n  particles: 16\n"),
                               "ar1.yaml", quiet_control(out))
                .status,
            channel::RunStatus::finished);
  const auto report = channel::error_vs_time({out}, 0.001);
  ASSERT_EQ(report.entries.size(), 1u);
  const auto& e = report.entries[0];
  const double phi = std::exp(-0.2), tau = (1 + phi) / (2 * (1 - phi));
  const double sigma = MockParameters{}.noise;  // relative to v_inf = the mean
  EXPECT_EQ(e.time_basis, "cpu");
  EXPECT_EQ(report.time_basis, "CPU seconds");
  // tau_int from the whole window: Sokal's estimate has a relative error of
  // sqrt(2 (2M + 1) / n) ~ 10% here (M ~ 5 tau); 25% is 2.5 sigma.
  EXPECT_NEAR(e.tau_int, tau, 0.25 * tau);
  EXPECT_GT(static_cast<double>(e.steady_samples), 9000.0);
  // The whole window: the analytic error within 4 of the estimate's own sigma (~5%).
  const auto& whole = e.rows.front();
  EXPECT_EQ(whole.blocks, 1u);
  EXPECT_TRUE(whole.reliable);
  const double exact_whole = ar1_relative_error(phi, static_cast<double>(whole.samples), sigma);
  EXPECT_NEAR(whole.relative_error, exact_whole, 4 * whole.relative_error_uncertainty + 0.02 * exact_whole);
  EXPECT_LT(whole.relative_error_uncertainty, 0.1 * whole.relative_error);
  // Every window measured by the scatter of its block means: within 4 sigma of the exact
  // AR(1) error, short ones (w ~ tau, where it is no longer sigma_mean ~ w^-1/2) included.
  std::size_t reliable = 0;
  for (const auto& row : e.rows) {
    if (row.blocks == 1) continue;
    const double exact = ar1_relative_error(phi, static_cast<double>(row.samples), sigma);
    EXPECT_NEAR(row.relative_error, exact, 4 * row.relative_error_uncertainty) << row.samples << " samples";
    // Reliable: w >= 5 tau_int (2.5 independent samples) and >= 4 windows.
    const double w = static_cast<double>(row.samples);
    EXPECT_EQ(row.reliable, whole.reliable && w >= 5 * e.tau_int && row.blocks >= 4) << row.samples;
    if (row.reliable) ++reliable;
    // The model value sqrt(2 tau var / w) holds once w >> tau.
    if (w >= 20 * tau) {
      EXPECT_NEAR(row.model_relative_error, exact, 0.15 * exact) << row.samples;
    }
  }
  EXPECT_GE(reliable, 4u);
  // Windows of a few samples (w < tau) are flagged: error there is ~ sigma, not ~ w^-1/2.
  EXPECT_FALSE(e.rows.back().reliable);
  // The fit on the reliable windows: the t^-1/2 law (windows from 5 tau_int on bias the
  // exponent of an AR(1) low by up to ~0.06; the scatter of the fit adds ~0.03).
  ASSERT_GE(e.fit.points, 4u);
  EXPECT_NEAR(e.fit.exponent, 0.5, 0.1);
  // Seconds: CPU seconds of the window, proportional to its samples; and the time for
  // the target from the t^-1/2 law.
  EXPECT_GT(e.seconds_per_sample, 0.0);
  EXPECT_NEAR(whole.seconds, e.steady_seconds, 1e-3 * e.steady_seconds + e.seconds_per_sample);
  EXPECT_NEAR(e.seconds_for_target, e.steady_seconds * std::pow(e.relative_error / 0.001, 2), 1e-9);
  const auto table = channel::format_table(report);
  EXPECT_NE(table.find("Time basis: CPU seconds"), std::string::npos);
  EXPECT_EQ(table.find("^--"), std::string::npos);
  EXPECT_NE(table.find("(CPU s)^-0."), std::string::npos) << table;  // a falling law, one sign
}

TEST(ErrorVsTime, GroupsRunsByResolutionAndScalesTheViscosity) {
  register_mock_method();
  TempDirectory dir;
  // Two "resolutions" (the mock's noise does not depend on N: the report reads N only).
  const auto small = dir / "small.h5", large = dir / "large.h5", large2 = dir / "large2.h5";
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 40000\n", "  particles: 100\n"), "s.yaml", quiet_control(small)).status,
            channel::RunStatus::finished);
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 30000\n", "  particles: 400\n"), "l.yaml", quiet_control(large)).status,
            channel::RunStatus::finished);
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 30000\nseed: 8\n", "  particles: 400\n"), "l2.yaml",
                               quiet_control(large2))
                .status,
            channel::RunStatus::finished);
  const auto report = channel::error_vs_time({small, large, large2}, 0.001);
  ASSERT_EQ(report.entries.size(), 3u);
  EXPECT_EQ(report.entries[0].scene_particles, 100);
  EXPECT_EQ(report.entries[1].scene_particles, 400);
  ASSERT_EQ(report.groups.size(), 2u);
  const auto& g100 = report.groups[0];
  const auto& g400 = report.groups[1];
  EXPECT_EQ(g100.scene_particles, 100);
  EXPECT_EQ(g400.scene_particles, 400);
  EXPECT_EQ(g400.members.size(), 2u);
  const MockParameters truth;
  EXPECT_NEAR(g400.viscosity, truth.viscosity, 4 * g400.viscosity_error);
  EXPECT_NEAR(g400.viscosity, 0.5 * (report.entries[1].viscosity + report.entries[2].viscosity), 1e-12);
  EXPECT_TRUE(std::isfinite(g400.viscosity_scatter_error));
  EXPECT_GE(g400.viscosity_error, g400.viscosity_internal_error);
  // mu sqrt(N / N0), N0 = 40000 when the method records no reference.
  EXPECT_NEAR(g400.scaled_viscosity, g400.viscosity * std::sqrt(400.0 / 40000.0), 1e-12);
  EXPECT_DOUBLE_EQ(report.common_seconds,
                   std::min({report.entries[0].steady_seconds, report.entries[1].steady_seconds,
                             report.entries[2].steady_seconds}));
  for (const auto& e : report.entries) {
    EXPECT_NEAR(e.error_at_common_time, e.relative_error * std::sqrt(e.steady_seconds / report.common_seconds), 1e-12);
    EXPECT_TRUE(std::isnan(e.temperature_ratio));  // the mock has no thermostat
  }
  const auto table = channel::format_table(report);
  EXPECT_NE(table.find("small.h5"), std::string::npos);
  EXPECT_NE(table.find("Against N"), std::string::npos);
  const auto csv = channel::format_csv(report);
  EXPECT_EQ(csv.substr(0, 12), "file,commit,");
  if (plot::available()) {
    channel::plot_report(report, dir / "report.png");
    EXPECT_TRUE(std::filesystem::exists(dir / "report.png"));
  }
}

TEST(ErrorVsTime, RejectsFilesThatAreNotResults) {
  TempDirectory dir;
  EXPECT_THROW(channel::error_vs_time({dir / "missing.h5"}), Error);
  EXPECT_THROW(channel::error_vs_time({}), Error);
}

}  // namespace
}  // namespace suspension::testing
