// The description of every SPH scene key (engine/parameter_table.hpp): the shared channel
// keys (engine::channel_parameters) and SPH's own, from which the scene reader
// (src/methods/sph/scene.cpp), the /parameters/sph attributes and the table in src/methods/sph/README.md
// come. No YAML or HDF5 here.
#pragma once

#include <suspension/engine/parameter_table.hpp>
#include <suspension/methods/sph/parameters.hpp>

#include <vector>

namespace suspension::sph {

// The table, in reading order (the same object on every call).
const std::vector<engine::Parameter<Parameters>>& parameter_table();

}  // namespace suspension::sph
