// Reading scene keys from a table of their descriptions (parameter_table.hpp): one key, or
// every key of a table, from a validated YAML map (io/yaml_reader.hpp). Used by the channel
// methods (engine/scene_keys.hpp) and by frac1d (frac1d/src/scene.cpp), so that a key is read
// the same way, with the same errors, wherever it is described.
//
// It includes core and io only: tests/common/source_rules.sh files it in the layer io, and it
// is installed with the package's component `common` beside parameter_table.hpp (C++17), so
// that a consumer of the installed package reads its keys with it.
#pragma once

#include <suspension/engine/parameter_table.hpp>
#include <suspension/io/yaml_reader.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace suspension::engine {

// One key of `table` (parameter_table.hpp) from `reader`, named `name` there; absent: the
// value p already holds (the default). Errors name file, key, value and allowed range.
template <class P>
void read_parameter(yaml::Reader& reader, const std::string& name, const Parameter<P>& e, P& p) {
  switch (e.type) {
    case ParameterType::integer:
      e.set_integer(p, e.required ? reader.integer_required(name, e.low, e.high)
                                  : reader.integer(name, e.get_integer(p), e.low, e.high));
      return;
    case ParameterType::text: {
      const auto names = choice_names(e);
      const std::string current = e.get_text(p);
      e.set_text(p, names.empty() ? reader.string(name, current) : reader.choice(name, current, names));
      return;
    }
    case ParameterType::structured: return;  // the scene's own code reads it
    default: break;
  }
  const double current = e.get(p);
  switch (e.type) {
    case ParameterType::number:
      e.set(p, reader.number(name, current, e.range_of ? e.range_of(p) : e.range));
      return;
    case ParameterType::flag:
      e.set(p, reader.boolean(name, current != 0.0) ? 1.0 : 0.0);
      return;
    case ParameterType::choice:
    case ParameterType::named_flag: {
      const std::vector<std::string> names(e.choices.begin(), e.choices.end());
      const bool named = e.type == ParameterType::named_flag;
      const std::size_t fallback = named ? (current != 0.0 ? 0 : 1) : static_cast<std::size_t>(current);
      const std::string value = reader.choice(name, names.at(fallback), names);
      std::size_t index = 0;
      while (names[index] != value) ++index;
      e.set(p, named ? (index == 0 ? 1.0 : 0.0) : static_cast<double>(index));
      return;
    }
    case ParameterType::integer:
    case ParameterType::text:
    case ParameterType::structured: return;  // above
  }
}

// Every key of `table` from `scene`, in table order ("group.key": from the sub-map
// `group`, which is then finished: unknown keys in it are errors), over the defaults p
// holds. The root map is finished by the driver (it reads keys of its own).
template <class P>
void read_parameters(yaml::Reader& scene, const std::vector<Parameter<P>>& table, P& p) {
  std::map<std::string, yaml::Reader> groups;
  for (const auto& e : table) {
    const std::string key(e.key);
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
      read_parameter(scene, key, e, p);
      continue;
    }
    const std::string group = key.substr(0, dot);
    auto it = groups.find(group);
    if (it == groups.end()) it = groups.emplace(group, scene.child(group)).first;
    read_parameter(it->second, key.substr(dot + 1), e, p);
  }
  for (const auto& [name, reader] : groups) reader.finish();
}

}  // namespace suspension::engine
