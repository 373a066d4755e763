// Fuzz target: a PD scene (YAML text) read as `suspension run` reads it (method_scene.hpp),
// with PD's pd::parameters_from_scene and the checks of derive().
#include "method_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  suspension::fuzz::read_run_scene(data, size, "fuzz-pd.yaml", suspension::pd::parameters_from_scene);
  return 0;
}
