// The scene keys of frac1d, each described once (issue 13), in the table format of the
// suspension package (suspension/engine/parameter_table.hpp, installed with the component
// `common`): key, type, SI units, default, allowed values, meaning, and the attribute of
// /scene in the result file. From this one table come
//   - the reading of the scene (scene.cpp: read_scene_text),
//   - the /scene attributes of the result file (output.cpp: write_scene_attributes),
//   - the table "Scene keys" in frac1d/README.md (tests/frac1d/test_scene_parameters.cpp
//     checks that the README shows exactly markdown_table(scene_parameters())).
// Entries of type `structured` (the schedule and its stages, the closure map and its keys,
// output.times) need code of their own: scene.cpp reads them and output.cpp writes them;
// the table describes them for the README. Two ranges depend on keys read before
// (`range_of`): proppant.bridging_concentration < proppant.max_concentration and
// solver.start_time < the first stage's until; proppant.max_concentration < c* of the
// closure is checked by scene.cpp (c* is not a member of the scene).
//
// To add a key: a member (in Params, or in Scene for a key Params does not hold), one entry
// in src/scene_parameters.cpp, then regenerate the README table:
//   SUSPENSION_UPDATE_README=1 build/bin/frac1d_scene_parameter_tests
#pragma once

#include <suspension/engine/parameter_table.hpp>
#include <suspension/frac1d/scene.hpp>

#include <string_view>
#include <vector>

namespace suspension::frac1d {

// Every scene key, in reading order (also the README's row order).
const std::vector<engine::Parameter<Scene>>& scene_parameters();

// The entry of `key` ("fracture.height"); throws suspension::Error when none describes it.
const engine::Parameter<Scene>& scene_parameter(std::string_view key);

}  // namespace suspension::frac1d
