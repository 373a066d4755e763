// Fuzz target: an SPH scene (YAML text) read as `suspension run` reads it (method_scene.hpp),
// with SPH's sph::parameters_from_scene and its cross-key checks.
#include "method_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  suspension::fuzz::read_run_scene(data, size, "fuzz-sph.yaml", suspension::sph::parameters_from_scene);
  return 0;
}
