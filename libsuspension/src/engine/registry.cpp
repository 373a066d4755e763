// The method registry of channel::Simulation (simulation.hpp): "pd" and "sph" register
// a factory explicitly (pd::register_method(), sph::register_method()) before a scene is
// run, never through static initialisers (a static library's unused objects are dropped
// by the linker, and with them such registrations).
#include <suspension/engine/simulation.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/core/error.hpp>

#include <map>
#include <mutex>
#include <utility>

namespace suspension::channel {
namespace {
struct Registry {
  std::mutex mutex;
  std::map<std::string, Factory> factories;  // sorted: registered_methods() is stable
};
Registry& registry() {
  static Registry instance;
  return instance;
}
}  // namespace

bool register_method(const std::string& name, Factory factory) {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  // Registering the same name again replaces the factory (idempotent registration
  // calls from several commands are harmless); report whether it was new.
  const bool fresh = reg.factories.find(name) == reg.factories.end();
  reg.factories[name] = std::move(factory);
  return fresh;
}

std::vector<std::string> registered_methods() {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  std::vector<std::string> names;
  names.reserve(reg.factories.size());
  for (const auto& entry : reg.factories) names.push_back(entry.first);
  return names;
}

std::unique_ptr<Simulation> make_simulation(const std::string& method, yaml::Reader& scene,
                                            const CommonOptions& options) {
  Factory factory;
  {
    auto& reg = registry();
    std::lock_guard lock(reg.mutex);
    const auto found = reg.factories.find(method);
    if (found == reg.factories.end()) {
      std::string allowed;
      for (const auto& entry : reg.factories) allowed += (allowed.empty() ? "" : ", ") + entry.first;
      throw InputError(scene.file(), scene.key_of("method"), method,
                       allowed.empty() ? "(no method registered)" : allowed, "is not a known method");
    }
    factory = found->second;
  }
  auto simulation = factory(scene, options);
  if (!simulation) throw Error("method '" + method + "' built no simulation");
  return simulation;
}

}  // namespace suspension::channel
