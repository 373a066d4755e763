// plot::to_png writes a real PNG (magic bytes), rejects inconsistent series and reports a
// PNG it could not finish.
#include <suspension/common/error.hpp>
#include <suspension/common/plot.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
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

// A PNG that gnuplot cannot finish (a file-size limit in a child process, as a full disk:
// gnuplot itself still exits 0) is reported as a WriteError and leaves no picture.
TEST(Plot, AnIncompletePngIsReportedNotIgnored) {
  if (!suspension::plot::available()) GTEST_SKIP() << "gnuplot not installed";
  const auto png = fs::temp_directory_path() / ("suspension-test-plot-cut-" + std::to_string(::getpid()) + ".png");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};  // the data and script fit, the 900 x 600 PNG does not
    ::setrlimit(RLIMIT_FSIZE, &limit);
    suspension::plot::Figure f;
    f.series.push_back({"line", {0, 0.5, 1}, {1, 2, 4}, {}, "lines", ""});
    try {
      suspension::plot::to_png(f, png);
    } catch (const suspension::WriteError& e) {
      const std::string what = e.what();
      ::_exit(what.find("incomplete PNG") != std::string::npos && what.find(png.string()) != std::string::npos ? 0 : 2);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);  // not reported
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: wrong message, 3: another exception, 4: no error";
  EXPECT_FALSE(fs::exists(png));
}
