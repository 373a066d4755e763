// plot::to_png writes a real PNG (magic bytes), rejects inconsistent series, reports a PNG
// it could not finish, never lets a name become a command, and says what to install when
// gnuplot is missing.
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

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

// gnuplot is started without a shell and every string of its script is a single-quoted
// gnuplot literal, so neither the PNG's name, nor a title, nor the temporary directory
// ($TMPDIR, where the script and data live) can become a command: each holds quotes, spaces,
// `;`, `$(...)` and backquotes that, passed through `sh -c` or a double-quoted gnuplot string,
// would run `touch pwned-*`. Run in a child whose working directory is a fresh directory,
// which must afterwards hold nothing but the PNG and the (emptied) temporary directory.
TEST(Plot, QuotesSpacesAndBackquotesInNamesAreNotCommands) {
  if (!suspension::plot::available()) GTEST_SKIP() << "gnuplot not installed";
  test_support::TempDir base("plot-names");
  const fs::path tmp = base / "tmp $(touch pwned-shell) `touch pwned-tick` \"q\" 'a';x";
  const fs::path png = base / "a b'c\";x $(touch pwned-png).png";
  fs::create_directories(tmp);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (::chdir(base.path().c_str()) != 0) ::_exit(5);
    ::setenv("TMPDIR", tmp.c_str(), 1);
    suspension::plot::Figure f;
    f.title = "title `touch pwned-title` $(touch pwned-title2) \"q\" 'a'";
    f.x_label = "x 'quoted' \"doubly\"";
    f.series.push_back({"series `touch pwned-series`", {0, 0.5, 1}, {1, 2, 4}, {}, "lines", ""});
    try {
      suspension::plot::to_png(f, png);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "3: to_png threw, 5: chdir failed";
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
  std::vector<std::string> entries;
  for (const auto& entry : fs::directory_iterator(base.path())) entries.push_back(entry.path().filename().string());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{png.filename().string(), tmp.filename().string()}));
  EXPECT_TRUE(fs::is_empty(tmp)) << "the plot's temporary directory was not removed";
}

// Without a gnuplot on PATH: available() is false and to_png says what to install (the
// behaviour callers rely on to skip their PNGs). available() caches its answer per process,
// so the check runs in a fresh process: this test binary again, PATH emptied.
TEST(Plot, WithoutGnuplotOnPathNothingIsDrawn) {
  if (std::getenv("SUSPENSION_TEST_NO_GNUPLOT") == nullptr) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::setenv("SUSPENSION_TEST_NO_GNUPLOT", "1", 1);
      ::setenv("PATH", "/nonexistent", 1);
      const char* args[] = {"common_tests", "--gtest_filter=Plot.WithoutGnuplotOnPathNothingIsDrawn", nullptr};
      ::execv("/proc/self/exe", const_cast<char* const*>(args));
      ::_exit(7);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "the check without gnuplot failed (7: exec failed)";
    return;
  }
  EXPECT_FALSE(suspension::plot::available());
  test_support::TempDir dir("plot-none");
  suspension::plot::Figure f;
  f.series.push_back({"line", {0, 1}, {1, 2}, {}, "lines", ""});
  try {
    suspension::plot::to_png(f, dir / "x.png");
    ADD_FAILURE() << "no error without gnuplot";
  } catch (const suspension::Error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot with the pngcairo terminal is not installed"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir.path()));
}
