// The HDF5 attributes of a table of scene keys (engine/parameter_table.hpp) outside the
// methods' /parameters/<method> groups: the driver's /parameters/driver (src/run) and
// the campaign's /campaign (src/campaign). The conventions are those these files have had
// since they were first written, which users' scripts read: a number or an integer as
// `<attribute>` (double, int64) with `<attribute>_units` when the entry states units; a flag
// as 1 / 0; a choice or a text as its name; structured keys are written by their owner.
#pragma once

#include <suspension/io/hdf5.hpp>
#include <suspension/engine/parameter_table.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace suspension::channel {

template <class P>
void write_parameter_attributes(h5::File& file, const std::string& group,
                                const std::vector<engine::Parameter<P>>& table, const P& p) {
  using engine::ParameterType;
  for (const auto& e : table) {
    if (e.attribute.empty()) continue;
    const std::string name(e.attribute);
    switch (e.type) {
      case ParameterType::number: file.set_attribute(group, name, e.get(p)); break;
      case ParameterType::integer: file.set_attribute(group, name, e.get_integer(p)); break;
      case ParameterType::flag:
      case ParameterType::named_flag: file.set_attribute(group, name, std::int64_t{e.get(p) != 0.0 ? 1 : 0}); break;
      case ParameterType::choice:
        file.set_attribute(group, name, std::string(e.choices.at(static_cast<std::size_t>(e.get(p)))));
        break;
      case ParameterType::text: file.set_attribute(group, name, e.get_text(p)); break;
      case ParameterType::structured: continue;
    }
    const bool has_units = e.type == ParameterType::number || e.type == ParameterType::integer;
    if (has_units && !e.units.empty()) file.set_attribute(group, name + "_units", std::string(e.units));
  }
}

}  // namespace suspension::channel
