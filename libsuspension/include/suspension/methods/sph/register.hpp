// Registration of the SPH method with the channel run driver: `method: sph` in a scene.
// Called explicitly by the run command (no static-initialiser registration: a static
// library's unused objects are dropped by the linker).
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/sph/parameters.hpp>

namespace suspension::sph {

// channel::register_method("sph", factory). Idempotent.
void register_method();

// Read the SPH keys of a scene into Parameters (the driver has read method, steps, seed,
// threads, target_error, output...). Keys, defaults and units: src/methods/sph/README.md.
// Throws suspension::InputError naming the file, key, value and allowed range.
Parameters parameters_from_scene(yaml::Reader& scene, const channel::CommonOptions& options);

}  // namespace suspension::sph
