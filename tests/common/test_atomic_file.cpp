// AtomicFile: the final path only ever holds a complete file.
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("suspension-test-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicFile, CommitRenamesIntoPlace) {
  const auto path = scratch("a.txt");
  suspension::write_text_atomically(path, "first");
  EXPECT_EQ(slurp(path), "first");
  suspension::write_text_atomically(path, "second");
  EXPECT_EQ(slurp(path), "second");
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndTheTempIsRemoved) {
  const auto path = scratch("b.txt");
  suspension::write_text_atomically(path, "complete");
  fs::path temp;
  {
    suspension::AtomicFile file(path);
    temp = file.temp_path();
    std::ofstream(temp) << "half";
    // an exception here would skip commit(); the scope ending does the same
  }
  EXPECT_EQ(slurp(path), "complete");
  EXPECT_FALSE(fs::exists(temp));
}

TEST(AtomicFile, CommitWithoutWritingIsAnError) {
  suspension::AtomicFile file(scratch("never.txt"));
  EXPECT_THROW(file.commit(), suspension::Error);
}

// write_file reports the cause (strerror) and the final path, leaves no partial file, and
// the old file stays (a full disk here is a file-size limit in a child process).
TEST(AtomicFile, AFailedWriteNamesTheFileAndTheCauseAndKeepsTheOldFile) {
  const auto path = scratch("limited.txt");
  suspension::write_text_atomically(path, "old");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      suspension::write_text_atomically(path, std::string(5000, 'x'));
    } catch (const suspension::WriteError& e) {
      const std::string what = e.what();
      const bool named = what.find(path.string() + " (as ") != std::string::npos &&
                         what.find(std::strerror(EFBIG)) != std::string::npos &&
                         what.find(path.string() + " is unchanged") != std::string::npos && e.error_number() == EFBIG;
      ::_exit(named ? 0 : 2);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: wrong message, 3: another exception, 4: no error";
  EXPECT_EQ(slurp(path), "old");
  for (const auto& e : fs::directory_iterator(path.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("limited.txt.tmp."), std::string::npos) << e.path();
  }
}

TEST(AtomicFile, AMissingFolderIsAWriteErrorWithItsCause) {
  try {
    suspension::write_text_atomically(scratch("no-such-folder") / "x.txt", "text");
    FAIL() << "no error";
  } catch (const suspension::WriteError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOENT)), std::string::npos) << e.what();
  }
}
