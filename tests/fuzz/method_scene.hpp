// Shared piece of the scene fuzz targets (pd_scene, sph_scene, campaign_scene): the two
// methods registered once, and a run scene read as `suspension run` reads it: the driver's
// keys (channel::read_run_options), then the method's (its parameters_from_scene, with its
// checks), then finish() (unknown keys). The particle state is not built (a scene may ask
// for 10^8 particles); the reading and all its range checks are.
#pragma once

#include <suspension/run/run.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/pd/register.hpp>
#include <suspension/methods/sph/register.hpp>

#include "fuzz_support.hpp"

namespace suspension::fuzz {

inline void register_methods_once() {
  static const bool registered = [] {
    suspension::pd::register_method();
    suspension::sph::register_method();
    return true;
  }();
  (void)registered;
}

// `parameters_from_scene(scene, common)` is the method's reader (pd:: or sph::).
template <class ReadParameters>
void read_run_scene(const std::uint8_t* data, std::size_t size, const char* name,
                    ReadParameters&& parameters_from_scene) {
  register_methods_once();
  expect_only_errors([&] {
    auto scene = suspension::yaml::Reader::load_string(text_of(data, size), name);
    const auto options = suspension::channel::read_run_options(scene);
    suspension::channel::CommonOptions common;
    common.seed = options.seed;
    common.threads = 1;
    (void)parameters_from_scene(scene, common);
    scene.finish();
  });
}

}  // namespace suspension::fuzz
