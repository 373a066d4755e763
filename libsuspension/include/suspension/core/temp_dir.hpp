// The project's one temporary-directory helper: a fresh private directory (mkdtemp: mode
// 0700, a name no other process can take), removed with everything in it when the object
// goes out of scope. Used by the plotting (gnuplot's script and picture are drawn there,
// then the picture is renamed into place) and by the tests (tests/support/temp_dir.hpp).
//   suspension::TempDir dir("plot");      // $TMPDIR/suspension-plot-XXXXXX
//   write(dir / "figure.gp"); ... dir.path() ...
// Header-only, so that a target that links nothing of the project's (a test of the
// closure's C API) can use it.
#pragma once

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include <suspension/core/error.hpp>

namespace suspension {

class TempDir {
 public:
  // `tag` names the directory (suspension-<tag>-XXXXXX) so a leftover says whose it is.
  explicit TempDir(const std::string& tag = "tmp") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("suspension-" + tag + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw Error("cannot create a temporary directory " + pattern + ": " + std::strerror(errno));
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

}  // namespace suspension
