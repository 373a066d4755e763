// Fuzz target: a frac1d scene (YAML text) read by frac1d::read_scene_text, closure and
// schedule included (a `closure: {file: ...}` is looked up relative to a directory that
// does not exist). The solver is not run.
#include <suspension/frac1d/scene.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  suspension::fuzz::expect_only_errors([&] {
    (void)suspension::frac1d::read_scene_text(suspension::fuzz::text_of(data, size), "fuzz-frac1d.yaml",
                                              "/nonexistent-fuzz-directory");
  });
  return 0;
}
