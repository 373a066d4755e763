// The method registry of channel::Simulation (simulation.hpp): "pd" and "sph" register
// their read and build functions explicitly (pd::register_method(), sph::register_method()) before a scene is
// run, never through static initialisers (a static library's unused objects are dropped
// by the linker, and with them such registrations).
#include <suspension/engine/simulation.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/core/error.hpp>

#include <map>
#include <optional>
#include <mutex>
#include <utility>

namespace suspension::channel {
namespace {
struct Entry {
  ReadParameters read;
  BuildSimulation build;
};
struct Registry {
  std::mutex mutex;
  std::map<std::string, Entry> methods;  // sorted: registered_methods() is stable
};
Registry& registry() {
  static Registry instance;
  return instance;
}
// The entry of `method`, or nullptr (under the lock; the copy is used outside it).
std::optional<Entry> find(const std::string& method) {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  const auto found = reg.methods.find(method);
  if (found == reg.methods.end()) return std::nullopt;
  return found->second;
}
}  // namespace

bool register_method(const std::string& name, ReadParameters read, BuildSimulation build) {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  // Registering the same name again replaces the functions (idempotent registration
  // calls from several commands are harmless); report whether it was new.
  const bool fresh = reg.methods.find(name) == reg.methods.end();
  reg.methods[name] = Entry{std::move(read), std::move(build)};
  return fresh;
}

std::vector<std::string> registered_methods() {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  std::vector<std::string> names;
  names.reserve(reg.methods.size());
  for (const auto& entry : reg.methods) names.push_back(entry.first);
  return names;
}

MethodParameters read_method_parameters(const std::string& method, yaml::Reader& scene,
                                        const CommonOptions& options) {
  const auto entry = find(method);
  if (!entry) {
    std::string allowed;
    for (const auto& name : registered_methods()) allowed += (allowed.empty() ? "" : ", ") + name;
    throw InputError(scene.file(), scene.key_of("method"), method,
                     allowed.empty() ? "(no method registered)" : allowed, "is not a known method");
  }
  MethodParameters parameters = entry->read(scene, options);
  parameters.method = method;
  if (parameters.file.empty()) parameters.file = scene.file();
  return parameters;
}

std::unique_ptr<Simulation> build_simulation(const MethodParameters& parameters, const CommonOptions& options) {
  const auto entry = find(parameters.method);
  if (!entry) throw Error("method '" + parameters.method + "' is not registered");
  if (!parameters.value) throw Error("method '" + parameters.method + "': no parameters were read");
  auto simulation = entry->build(parameters, options);
  if (!simulation) throw Error("method '" + parameters.method + "' built no simulation");
  return simulation;
}

std::unique_ptr<Simulation> make_simulation(const std::string& method, yaml::Reader& scene,
                                            const CommonOptions& options) {
  return build_simulation(read_method_parameters(method, scene, options), options);
}

}  // namespace suspension::channel
