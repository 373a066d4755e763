// The test suite's temporary directory is the project's one helper,
// suspension::TempDir (libsuspension/include/suspension/core/temp_dir.hpp). Every test
// target has tests/ on its include path (tests/CMakeLists.txt, suspension_add_test), so a
// test writes
//   #include "support/temp_dir.hpp"
//   test_support::TempDir dir("closure");      // $TMPDIR/suspension-closure-XXXXXX
//   write(dir / "scene.yaml"); ... dir.path() ...
#pragma once

#include <suspension/core/temp_dir.hpp>

namespace test_support {

using TempDir = suspension::TempDir;

}  // namespace test_support
