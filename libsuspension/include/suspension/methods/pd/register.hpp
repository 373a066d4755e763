// Registration of the PD method with the channel run driver: `method: pd` in a scene.
// Called explicitly by the run command (no static-initialiser registration: a static
// library's unused objects are dropped by the linker).
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/pd/parameters.hpp>

namespace suspension::pd {

// channel::register_method("pd", factory). Idempotent.
void register_method();

// Read the PD keys of a scene into Parameters (the driver has read method, steps, seed,
// threads, target_error, output...). Keys, defaults and units: see src/methods/pd/README.md.
// Throws suspension::InputError naming the file, key, value and allowed range.
Parameters parameters_from_scene(yaml::Reader& scene, const channel::CommonOptions& options);

}  // namespace suspension::pd
