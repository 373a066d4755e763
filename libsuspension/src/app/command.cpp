#include "command.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace suspension::app {
namespace {
std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> setups;  // built before main, read in main
  return setups;
}
int& status() {
  static int value = 0;
  return value;
}
}  // namespace

bool register_command(int order, CommandSetup setup) {
  registry().emplace_back(order, std::move(setup));
  return true;
}

void setup_commands(CLI::App& app) {
  auto& setups = registry();
  std::stable_sort(setups.begin(), setups.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : setups) setup(app);
}

void set_exit_status(int value) { status() = value; }
int exit_status() { return status(); }

}  // namespace suspension::app
