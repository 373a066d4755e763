// The description of every PD scene key (engine/parameter_table.hpp): the shared channel
// keys (engine::channel_parameters) and PD's own, from which the scene reader
// (src/methods/pd/scene.cpp), the /parameters/pd attributes and the table in src/methods/pd/README.md
// come. No YAML or HDF5 here.
#pragma once

#include <suspension/engine/parameter_table.hpp>
#include <suspension/methods/pd/parameters.hpp>

#include <vector>

namespace suspension::pd {

// The table, in reading order (the same object on every call).
const std::vector<engine::Parameter<Parameters>>& parameter_table();

}  // namespace suspension::pd
