// The one temporary-directory helper of the test suite: a fresh private directory
// (mkdtemp: mode 0700, a name no other test or process can take), removed with everything
// in it when the helper goes out of scope. Every test target has tests/ on its include
// path (tests/CMakeLists.txt, suspension_add_test), so a test writes
//   #include "support/temp_dir.hpp"
//   test_support::TempDir dir("closure");      // $TMPDIR/suspension-closure-XXXXXX
//   write(dir / "scene.yaml"); ... dir.path() ...
#pragma once

#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace test_support {

class TempDir {
 public:
  // `tag` names the directory (suspension-<tag>-XXXXXX) so a leftover says whose it is.
  explicit TempDir(const std::string& tag = "test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("suspension-" + tag + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("mkdtemp failed for " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace test_support
