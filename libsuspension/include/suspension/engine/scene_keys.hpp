// Reading a method's scene keys at the edge (YAML in, a plain parameter struct out; the
// physics never sees YAML) from its table of parameter descriptions (parameter_table.hpp,
// channel_parameters.hpp: the keys PD and SPH share; the generic reader of a table:
// parameter_reader.hpp). Also shared: the checks that need
// several keys and the factory registered with the channel driver.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/engine/parameter_table.hpp>
#include <suspension/engine/parameter_reader.hpp>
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
