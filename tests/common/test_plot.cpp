// plot::to_png writes a real PNG (magic bytes) and rejects inconsistent series.
#include <suspension/common/error.hpp>
#include <suspension/common/plot.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;

TEST(Plot, WritesAPngFile) {
  if (!suspension::plot::available()) GTEST_SKIP() << "gnuplot not installed";
  const auto png = fs::temp_directory_path() / ("suspension-test-plot-" + std::to_string(::getpid()) + ".png");
  suspension::plot::Figure f;
  f.title = "test";
  f.x_label = "c";
  f.y_label = "mu_r";
  f.series.push_back({"line", {0, 0.5, 1}, {1, 2, 4}, {}, "lines", ""});
  f.series.push_back({"points", {0, 0.5}, {1, 2}, {0.1, 0.2}, "yerrorbars", ""});
  suspension::plot::to_png(f, png);
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  fs::remove(png);
}

TEST(Plot, MismatchedSeriesIsAnErrorAndLeavesNoFile) {
  if (!suspension::plot::available()) GTEST_SKIP() << "gnuplot not installed";
  const auto png = fs::temp_directory_path() / ("suspension-test-plot-bad-" + std::to_string(::getpid()) + ".png");
  suspension::plot::Figure f;
  f.series.push_back({"bad", {0, 1}, {1}, {}, "lines", ""});
  EXPECT_THROW(suspension::plot::to_png(f, png), suspension::Error);
  EXPECT_FALSE(fs::exists(png));
}
