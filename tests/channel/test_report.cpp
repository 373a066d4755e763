// The error-against-run-time report on result files of the mock channel.
#include <suspension/channel/report.hpp>
#include <suspension/channel/run.hpp>
#include <suspension/common/error.hpp>
#include <suspension/common/plot.hpp>

#include <gtest/gtest.h>

#include "mock_simulation.hpp"
#include "test_support.hpp"

namespace suspension::testing {
namespace {

TEST(ErrorVsTime, ErrorFallsAsTheInverseSquareRootOfRunTime) {
  register_mock_method();
  TempDirectory dir;
  // Two "resolutions" (the mock's noise does not depend on N: the report reads N only).
  const auto small = dir / "small.h5", large = dir / "large.h5";
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 40000\n", "  particles: 100\n"), "s.yaml",
                               quiet_control(small))
                .status,
            channel::RunStatus::finished);
  ASSERT_EQ(channel::run_scene(mock_scene("steps: 30000\n", "  particles: 400\n"), "l.yaml", quiet_control(large)).status,
            channel::RunStatus::finished);
  const auto report = channel::error_vs_time({small, large}, 0.001);
  ASSERT_EQ(report.entries.size(), 2u);
  for (const auto& e : report.entries) {
    ASSERT_GE(e.table.rows.size(), 5u);
    // Prefix lengths double; the error of the mean of a stationary AR(1) series falls as
    // t^-1/2 once the prefix is much longer than its correlation time (2 samples here).
    EXPECT_NEAR(e.table.fit.exponent, 0.5, 0.2) << e.file;
    EXPECT_GT(e.steady_start_time, 0.0);
    EXPECT_GT(e.wall_seconds_per_sample, 0.0);
    EXPECT_GT(e.wall_for_target, 0.0);
    EXPECT_NEAR(e.viscosity, MockParameters{}.viscosity, 0.01 * MockParameters{}.viscosity);
    // The last row is the whole steady window.
    EXPECT_DOUBLE_EQ(e.table.rows.back().fraction, 1.0);
  }
  EXPECT_EQ(report.entries[0].fluid_particles, 100);
  EXPECT_EQ(report.entries[1].fluid_particles, 400);
  EXPECT_DOUBLE_EQ(report.common_wall_seconds,
                   std::min(report.entries[0].steady_wall_seconds, report.entries[1].steady_wall_seconds));
  const auto table = channel::format_table(report);
  EXPECT_NE(table.find("small.h5"), std::string::npos);
  EXPECT_NE(table.find("Against N"), std::string::npos);
  const auto csv = channel::format_csv(report);
  EXPECT_EQ(csv.substr(0, 12), "file,method,");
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
