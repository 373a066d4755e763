// Reading a method's scene keys at the edge (YAML in, a plain parameter struct out; the
// physics never sees YAML) from its table of parameter descriptions (parameter_table.hpp,
// channel_parameters.hpp: the keys PD and SPH share). Also shared: the checks that need
// several keys and the factory registered with the channel driver.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/engine/parameter_table.hpp>
#include <suspension/rigid/disc_shape.hpp>
#include <suspension/rigid/placement.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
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

// A method's Parameters from its scene: the driver's seed and threads, then the table.
template <class P>
P parameters_from_table(yaml::Reader& scene, const channel::CommonOptions& options,
                        const std::vector<Parameter<P>>& table) {
  P p;
  p.seed = options.seed;
  p.threads = options.threads;
  read_parameters(scene, table, p);
  return p;
}

// derive(p) (eq. 8), its error turned into an InputError on fluid_particles.
template <class P, class Derive>
auto derive_from_scene(const yaml::Reader& scene, const P& p, Derive&& derive) {
  try {
    return derive(p);
  } catch (const Error& e) {
    throw InputError(scene.file(), scene.key_of("fluid_particles"), std::to_string(p.fluid_particles),
                     ">= 9 (3 x 3 lattice)", e.what());
  }
}

// R > 2a and R + ring_offset a > 2a when the scene builds discs (rigid::check_disc_geometry).
template <class P, class D>
void check_disc_keys(const yaml::Reader& scene, const P& p, const D& d) {
  if (d.discs > 0) {
    rigid::check_disc_geometry(scene.file(), scene.key_of("radius_over_length"), p.radius_over_length,
                               scene.key_of("ring_offset"), p.ring_offset, d.radius, d.ring_radius, d.distance,
                               d.length);
  }
}

// channel::register_method(name, ...) for a method whose parameters are a struct P read by
// `read` (scene, options) -> P, and whose Simulation is constructed from P. The build takes
// the run's seed and thread count into a copy of P (they may differ from the scene's: a
// resumed run's threads, a command line's override); a construction failure that depends on
// the scene alone (disc placement) becomes an InputError on the scene's `concentration`.
template <class Simulation, class Read>
void register_channel_method(const std::string& name, Read read) {
  using P = std::decay_t<decltype(read(std::declval<yaml::Reader&>(), std::declval<const channel::CommonOptions&>()))>;
  channel::register_method(
      name,
      [read](yaml::Reader& scene, const channel::CommonOptions& options) {
        channel::MethodParameters out;
        out.file = scene.file();
        out.value = std::make_shared<const P>(read(scene, options));
        return out;
      },
      [](const channel::MethodParameters& parameters, const channel::CommonOptions& options)
          -> std::unique_ptr<channel::Simulation> {
        P p = *std::static_pointer_cast<const P>(parameters.value);
        p.seed = options.seed;
        p.threads = options.threads;
        try {
          return std::make_unique<Simulation>(p);
        } catch (const InputError&) {
          throw;
        } catch (const Error& e) {
          throw InputError(parameters.file, "concentration", std::to_string(p.concentration),
                           "a concentration whose discs can be placed (see the message)", e.what());
        }
      });
}

}  // namespace suspension::engine
