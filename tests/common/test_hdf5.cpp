// h5::File: round trips of every kind of value we store, and errors that name the path.
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;
using suspension::h5::File;

namespace {
fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("suspension-test-h5-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(Hdf5, RoundTripsDatasetsAttributesAndStrings) {
  const auto path = scratch("round.h5");
  {
    auto f = File::create(path);
    f.write("/series/time", std::vector<double>{0.0, 0.5, 1.0e-300, -2.5}, "t*");
    f.write("/series/step", std::vector<std::int64_t>{1, 2, std::numeric_limits<std::int64_t>::max()});
    f.write_scalar("/result/viscosity", 0.123456789012345678, "m/(a t*)");
    f.write_matrix("/m", {1, 2, 3, 4, 5, 6}, 2, 3);
    f.write_string("/scene", "method: pd\nconcentration: 0.3\n");
    f.set_attribute("/parameters", "a", 0.3);
    f.set_attribute("/parameters", "n", std::int64_t{40000});
    f.set_attribute("/parameters", "placement", "random");
    f.set_attribute("/parameters", "box", std::vector<double>{1.0, 2.0});
    suspension::h5::write_provenance(f, "test");
    f.close();
  }
  auto f = File::open_read(path);
  EXPECT_EQ(f.read_doubles("/series/time"), (std::vector<double>{0.0, 0.5, 1.0e-300, -2.5}));
  EXPECT_EQ(f.read_ints("/series/step").back(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(f.read_scalar("/result/viscosity"), 0.123456789012345678);  // bit-exact
  EXPECT_EQ(f.attribute_string("/result/viscosity", "units"), "m/(a t*)");
  EXPECT_EQ(f.read_doubles("/m").size(), 6u);
  EXPECT_EQ(f.read_string("/scene"), "method: pd\nconcentration: 0.3\n");
  EXPECT_EQ(f.attribute_double("/parameters", "a"), 0.3);
  EXPECT_EQ(f.attribute_int("/parameters", "n"), 40000);
  EXPECT_EQ(f.attribute_string("/parameters", "placement"), "random");
  EXPECT_TRUE(f.has_attribute("/", "commit"));
  EXPECT_FALSE(f.has_attribute("/", "nonexistent"));
  EXPECT_TRUE(f.exists("/series/time"));
  EXPECT_FALSE(f.exists("/series/nothing"));
  EXPECT_FALSE(f.exists("/nothing/deeper"));
  const auto names = f.list("/series");
  EXPECT_EQ(names, (std::vector<std::string>{"step", "time"}));
}

TEST(Hdf5, OverwritingADatasetReplacesIt) {
  const auto path = scratch("over.h5");
  auto f = File::create(path);
  f.write("/x", std::vector<double>{1, 2, 3});
  f.write("/x", std::vector<double>{4});
  EXPECT_EQ(f.read_doubles("/x"), std::vector<double>{4});
  f.write("/empty", std::vector<double>{});
  EXPECT_TRUE(f.read_doubles("/empty").empty());
}

TEST(Hdf5, ErrorsNameTheFileAndObject) {
  const auto path = scratch("err.h5");
  { auto f = File::create(path); f.write("/a", std::vector<double>{1}); }
  auto f = File::open_read(path);
  try {
    (void)f.read_doubles("/missing");
    FAIL() << "no exception";
  } catch (const suspension::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/missing"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("err.h5"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)f.read_scalar("/a/b"), suspension::Error);
  EXPECT_THROW(File::open_read(scratch("does-not-exist.h5")), suspension::Error);
  const auto text = scratch("not-hdf5.h5");
  { std::FILE* out = std::fopen(text.c_str(), "w"); std::fputs("hello", out); std::fclose(out); }
  EXPECT_THROW(File::open_read(text), suspension::Error);
}

// The crash of issue 18: with HDF5's own file driver a close that failed for lack of space
// left a freed file in HDF5's identifier table, and HDF5's shutdown at exit closed it
// again (SIGSEGV). Now a failed write is a WriteError naming the file and the cause, the
// process exits normally (exit() runs HDF5's shutdown), and nothing is left on disk.
TEST(Hdf5, AFailedWriteIsReportedAndTheProcessExitsCleanly) {
  const auto path = scratch("limited.h5"), after = scratch("after.h5");
  fs::remove(path);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 << 10, 64 << 10};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 4;  // no error
    try {
      auto f = File::create(path);
      f.write("/big", std::vector<double>(100000, 1.0), "1");
      f.close();
    } catch (const suspension::WriteError& e) {
      const std::string what = e.what();
      code = what.find(path.string()) != std::string::npos && what.find(std::strerror(EFBIG)) != std::string::npos ? 0 : 2;
    } catch (...) {
      code = 3;
    }
    // A second file after the failure still works, and exit() shuts HDF5 down.
    {
      auto g = File::create(after);
      g.write_scalar("/x", 1.0);
      g.close();
    }
    std::exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: wrong message, 3: another exception, 4: no error";
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(File::open_read(after).read_scalar("/x"), 1.0);
}

// A writable file is written by close(); dropped during an exception, nothing is written.
TEST(Hdf5, AFileAbandonedByAnExceptionIsNotWritten) {
  const auto path = scratch("abandoned.h5");
  fs::remove(path);
  try {
    auto f = File::create(path);
    f.write_scalar("/x", 1.0);
    throw std::runtime_error("stop");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(path));
}

// open_copy reads one file and writes the changed copy to another; the source is untouched.
TEST(Hdf5, OpenCopyLeavesTheSourceUnchanged) {
  const auto source = scratch("source.h5"), target = scratch("target.h5");
  {
    auto f = File::create(source);
    f.write_scalar("/x", 1.0);
    f.close();
  }
  {
    auto f = File::open_copy(source, target);
    f.write_scalar("/x", 2.0);
    f.close();
  }
  EXPECT_EQ(File::open_read(source).read_scalar("/x"), 1.0);
  EXPECT_EQ(File::open_read(target).read_scalar("/x"), 2.0);
}
