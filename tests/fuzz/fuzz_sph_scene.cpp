// Fuzz target: an SPH scene (YAML text) read as `suspension run` reads it: the driver's
// keys (channel::read_run_options), then SPH's (sph::parameters_from_scene, with its
// cross-key checks), then finish() (unknown keys). The particle state is not built
// (a scene may ask for 10^8 particles); the reading and all its range checks are.
#include <suspension/channel/run.hpp>
#include <suspension/common/yaml_reader.hpp>
#include <suspension/pd/register.hpp>
#include <suspension/sph/register.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool registered = [] {
    suspension::pd::register_method();
    suspension::sph::register_method();
    return true;
  }();
  (void)registered;
  suspension::fuzz::expect_only_errors([&] {
    auto scene = suspension::yaml::Reader::load_string(suspension::fuzz::text_of(data, size), "fuzz-sph.yaml");
    const auto options = suspension::channel::read_run_options(scene);
    suspension::channel::CommonOptions common;
    common.seed = options.seed;
    common.threads = 1;
    (void)suspension::sph::parameters_from_scene(scene, common);
    scene.finish();
  });
  return 0;
}
