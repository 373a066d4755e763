// AtomicFile: the final path only ever holds a complete file.
#include <suspension/common/atomic_file.hpp>
#include <suspension/common/error.hpp>

#include <gtest/gtest.h>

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
