// Reading a campaign scene and expanding it into runs (scene.hpp, README "Campaign scene").
#include <suspension/campaign/scene.hpp>
#include <suspension/campaign/campaign.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/engine/scene_keys.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace suspension::campaign {
namespace {

const std::vector<std::string> known_methods = {"pd", "sph"};

std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// A map-valued key as YAML text (empty when absent), checked to be a map whose keys the
// campaign does not own.
std::string map_text(yaml::Reader& parent, const std::string& key) {
  auto child = parent.child(key);  // throws for a non-map
  const YAML::Node& node = child.node();
  if (!node || node.IsNull() || node.size() == 0) return "";
  for (const auto& item : node) {
    const auto name = item.first.as<std::string>();
    const auto& owned = campaign_owned_run_keys();
    if (std::find(owned.begin(), owned.end(), name) != owned.end()) {
      const std::string own = name == "threads" ? "threads_per_run" : name == "output" ? "output_directory" : name;
      throw InputError(parent.file(), child.key_of(name), item.second.IsScalar() ? item.second.Scalar() : "<a map>",
                       "any key of the method except " + std::string("method, fluid_particles, concentration, seed, "
                                                                     "steps, target_error, min_steps, threads, "
                                                                     "checkpoint_interval, plots, output"),
                       "is set by the campaign for every run (use the campaign's key '" + own + "')");
    }
  }
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

// Deep merge of map `source` into map `target` (source wins; maps merge key by key).
void merge_into(YAML::Node target, const YAML::Node& source) {
  for (const auto& item : source) {
    const auto key = item.first.as<std::string>();
    YAML::Node existing = target[key];
    if (existing && existing.IsMap() && item.second.IsMap()) {
      merge_into(existing, item.second);
    } else {
      target[key] = YAML::Clone(item.second);
    }
  }
}

// The described key `key` of `table` (scene_parameters.cpp; "fit.x": x of the map `reader`)
// into `target`: its range, default and error text come from the description.
template <class P>
void read_key(yaml::Reader& reader, const std::vector<engine::Parameter<P>>& table, std::string_view key, P& target) {
  for (const auto& e : table) {
    if (e.key != key) continue;
    const auto dot = key.find('.');
    engine::read_parameter(reader, std::string(dot == std::string_view::npos ? key : key.substr(dot + 1)), e, target);
    return;
  }
  throw std::logic_error("campaign scene: no description of key " + std::string(key));
}

std::string concentration_tag(double c) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", c);
  return buffer;
}

}  // namespace

// fit.systematics / fit.comparisons: {kind: [campaign, ...]} (a single name may stand for a list).
std::vector<std::pair<std::string, std::vector<std::string>>> campaign_lists(yaml::Reader& fit,
                                                                             const std::string& key) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  if (!fit.has(key)) return out;
  const YAML::Node node = fit.node()[key];
  fit.accept(key);
  if (!node.IsMap()) fit.fail(key, "<not a map>", "{kind: [campaign, ...]}", "is not a map");
  for (const auto& item : node) {
    const std::string kind = item.first.Scalar();
    const std::string where = key + "." + kind;
    if (kind.empty() || kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz_0123456789") != std::string::npos ||
        kind == "definition" || kind == "window" || kind == "total") {
      fit.fail(key, kind, "a name of lower-case letters, digits and '_', not definition, window or total",
               "is not a systematic's name");
    }
    std::vector<std::string> names;
    const auto add = [&](const YAML::Node& n) {
      const std::string name = n.IsScalar() ? n.Scalar() : std::string();
      if (name.empty() || name.find('/') != std::string::npos) {
        fit.fail(where, n.IsScalar() ? name : "<not a name>", "a campaign name (its NAME.h5 in the output directory)",
                 "is not a campaign name");
      }
      names.push_back(name);
    };
    if (item.second.IsSequence()) {
      for (const auto& n : item.second) add(n);
    } else {
      add(item.second);
    }
    if (names.empty()) fit.fail(where, "[]", "at least one campaign", "is empty");
    out.emplace_back(kind, names);
  }
  return out;
}

const std::vector<std::string>& campaign_owned_run_keys() {
  static const std::vector<std::string> keys = {"method",       "fluid_particles", "concentration",
                                                "seed",         "steps",           "target_error",
                                                "min_steps",    "threads",         "checkpoint_interval",
                                                "plots",        "output"};
  return keys;
}

std::vector<double> default_concentrations() {
  std::vector<double> c;
  for (int i = 0; i <= 12; ++i) c.push_back(i / 20.0);
  return c;
}

std::uint64_t run_seed(std::uint64_t first_seed, double concentration, int realization) {
  const auto permille = static_cast<std::uint64_t>(std::llround(concentration * 1000.0));
  return first_seed + static_cast<std::uint64_t>(realization - 1) + 100 * permille;
}

CampaignScene read_campaign_scene(const std::string& text, const std::string& file,
                                  const std::filesystem::path& relative_to) {
  auto root = yaml::Reader::load_string(text, file);
  CampaignScene s;
  s.file = file;
  s.text = text;
  const std::string stem = std::filesystem::path(file).stem().string();
  const auto& keys = scene_parameters();
  const auto& fit_keys = fit_parameters();
  const auto key = [&](std::string_view name) { read_key(root, keys, name, s); };
  s.name = stem.empty() || file.front() == '<' ? "campaign" : stem;
  key("name");
  if (s.name.empty() || s.name.find_first_of("/\\ \t") != std::string::npos || s.name.front() == '.') {
    root.fail("name", s.name, "a file name without '/', blanks or a leading '.'", "cannot name the products");
  }

  // methods: a list, or one name, or "both".
  if (root.has("methods")) {
    const YAML::Node node = root.node()["methods"];
    root.accept("methods");
    std::vector<std::string> names;
    if (node.IsScalar()) {
      names.push_back(node.Scalar());
    } else if (node.IsSequence()) {
      for (const auto& item : node) {
        if (!item.IsScalar()) root.fail("methods", "<a map>", "pd, sph or both", "is not a method name");
        names.push_back(item.Scalar());
      }
    } else {
      root.fail("methods", "<a map>", "a list of: pd, sph (or 'both')", "is not a list");
    }
    for (const auto& n : names) {
      if (n == "both") {
        s.methods = known_methods;
        continue;
      }
      if (std::find(known_methods.begin(), known_methods.end(), n) == known_methods.end()) {
        root.fail("methods", n, "pd | sph | both", "is not a method");
      }
      if (std::find(s.methods.begin(), s.methods.end(), n) == s.methods.end()) s.methods.push_back(n);
    }
    if (s.methods.empty()) root.fail("methods", "[]", "pd, sph or both", "is empty");
  } else {
    s.methods = {"pd"};
  }

  key("fluid_particles");
  key("mu0_from");
  if (!s.mu0_from.empty() &&
      (s.mu0_from.find_first_of("/\\ \t") != std::string::npos || s.mu0_from.front() == '.' || s.mu0_from == s.name)) {
    root.fail("mu0_from", s.mu0_from,
              "the name of another campaign in the output directory (its runs in NAME.runs/), without '/', blanks "
              "or a leading '.'",
              s.mu0_from == s.name ? "is this campaign itself" : "is not a campaign name");
  }
  auto default_c = default_concentrations();
  if (!s.mu0_from.empty()) default_c.erase(default_c.begin());  // c = 0 comes from mu0_from
  auto concentrations = root.numbers("concentrations", default_c, yaml::closed(0.0, 0.7));
  if (concentrations.empty()) root.fail("concentrations", "[]", "a list of numbers in [0, 0.7]", "is empty");
  if (!s.mu0_from.empty()) {
    // mu0 is taken from campaign mu0_from's c = 0 runs: this campaign does not run c = 0 again.
    for (double c : concentrations) {
      if (c == 0.0) {
        root.fail("concentrations", "0", "numbers in (0, 0.7] with mu0_from (c = 0 comes from campaign " +
                                             s.mu0_from + "'s runs)",
                  "lists c = 0 together with mu0_from: " + s.mu0_from + " (drop one of the two)");
      }
    }
  } else {
    // mu0 is measured in the same campaign, at the same N: c = 0 is always part of it.
    concentrations.push_back(0.0);
  }
  std::sort(concentrations.begin(), concentrations.end());
  for (std::size_t i = 1; i < concentrations.size(); ++i) {
    // Seeds and file names resolve c to 0.001 (run_seed, "pd-c0.300-r1.h5").
    if (concentrations[i] - concentrations[i - 1] < 0.0005 && concentrations[i] != concentrations[i - 1]) {
      root.fail("concentrations", number_text(concentrations[i]), "values at least 0.001 apart",
                "is too close to " + number_text(concentrations[i - 1]));
    }
  }
  concentrations.erase(std::unique(concentrations.begin(), concentrations.end()), concentrations.end());
  s.concentrations = concentrations;
  key("realizations");
  key("seed");
  key("steps");
  {
    auto per = root.child("steps_per_method");
    const YAML::Node& node = per.node();
    if (node && node.IsMap()) {
      for (const auto& item : node) {
        const auto method = item.first.as<std::string>();
        if (std::find(s.methods.begin(), s.methods.end(), method) == s.methods.end()) {
          per.fail(method, item.second.IsScalar() ? item.second.Scalar() : "<a map>", "one of the campaign's methods",
                   "is not a method of this campaign");
        }
        s.steps_per_method.emplace_back(method,
                                        per.integer(method, s.steps, 1, std::numeric_limits<std::int64_t>::max()));
      }
    }
    per.finish();
  }
  key("target_error");
  key("min_steps");
  std::int64_t fewest_steps = s.steps;
  for (const auto& [m, n] : s.steps_per_method) fewest_steps = std::min(fewest_steps, n);
  if (s.min_steps > fewest_steps) {
    root.fail("min_steps", std::to_string(s.min_steps), "[0, steps = " + std::to_string(s.steps) + "]",
              "is larger than steps (the cap of every run)");
  }
  key("max_steps");
  if (s.max_steps > 0 && s.max_steps < fewest_steps) {
    root.fail("max_steps", std::to_string(s.max_steps), "0 (no continuation) or >= steps = " + std::to_string(fewest_steps),
              "is below the steps every run makes anyway");
  }
  key("min_window_correlation_times");
  key("require_steady_state");
  key("threads_per_run");
  key("checkpoint_interval");
  key("run_plots");
  s.output_directory = ".";
  key("output_directory");
  const std::filesystem::path out = s.output_directory;
  s.output_directory = out.is_absolute() || relative_to.empty() ? out : relative_to / out;
  s.output_directory = s.output_directory.lexically_normal();

  s.base_yaml = map_text(root, "base");
  {
    auto per = root.child("per_method");
    const YAML::Node& node = per.node();
    if (node && node.IsMap()) {
      for (const auto& item : node) {
        const auto method = item.first.as<std::string>();
        if (std::find(s.methods.begin(), s.methods.end(), method) == s.methods.end()) {
          per.fail(method, "<a map>", "one of the campaign's methods", "is not a method of this campaign");
        }
        s.per_method_yaml.emplace_back(method, map_text(per, method));
      }
    }
  }
  {
    auto fit = root.child("fit");
    if (fit.has("models")) {
      const YAML::Node node = fit.node()["models"];
      fit.accept("models");
      if (!node.IsSequence() || node.size() == 0) {
        fit.fail("models", "<not a list>", "a list of: einstein, mooney, maron-pierce, krieger-dougherty, eilers",
                 "is not a non-empty list");
      }
      s.fit.models.clear();
      static const std::vector<std::string> allowed = {"einstein", "mooney", "maron-pierce", "krieger-dougherty",
                                                       "eilers"};
      for (const auto& item : node) {
        const std::string m = item.IsScalar() ? item.Scalar() : "<a map>";
        if (std::find(allowed.begin(), allowed.end(), m) == allowed.end()) {
          fit.fail("models", m, "einstein | mooney | maron-pierce | krieger-dougherty | eilers", "is not a model");
        }
        s.fit.models.push_back(m);
      }
    }
    for (const char* k : {"fit.criterion", "fit.bootstrap_samples", "fit.scale_errors", "fit.seed",
                          "fit.max_concentration"}) {
      read_key(fit, fit_keys, k, s.fit);
    }
    if (fit.has("closure_from")) {
      std::vector<std::string> sets = {"all"};
      for (const auto& m : s.methods) sets.push_back(m);
      s.fit.closure_from = fit.choice("closure_from", "all", sets);
    }
    read_key(fit, fit_keys, "fit.concentration_axis", s.fit);
    s.fit.systematics = campaign_lists(fit, "systematics");
    s.fit.comparisons = campaign_lists(fit, "comparisons");
    fit.finish();
  }
  root.finish();
  return s;
}

CampaignScene load_campaign_scene(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), "<file>", path.string(), "an existing, readable campaign scene",
                     "cannot be read");
  }
  std::stringstream text;
  text << in.rdbuf();
  return read_campaign_scene(text.str(), path.string(), path.parent_path());
}

std::int64_t CampaignScene::steps_of(const std::string& method) const {
  for (const auto& [m, n] : steps_per_method) {
    if (m == method) return n;
  }
  return steps;
}

std::string CampaignScene::steps_text() const {
  if (steps_per_method.empty()) return std::to_string(steps) + " steps per run";
  std::string out;
  for (const auto& m : methods) out += (out.empty() ? "" : ", ") + m + " " + std::to_string(steps_of(m));
  return out + " steps per run";
}

std::filesystem::path runs_directory(const CampaignScene& scene) {
  return scene.output_directory / (scene.name + ".runs");
}

void read_scene_of(RunSpec& run, std::string text, const std::string& campaign_file) {
  run.scene = {};
  run.scene.text = std::move(text);  // by value: `text` may be run.scene.text itself
  run.scene.file = campaign_file + " [run " + run.label + "]";
  run.scene_error = nullptr;
  try {
    run.scene = channel::read_run_scene(run.scene.text, run.scene.file);
  } catch (const std::exception&) {
    run.scene_error = std::current_exception();
  }
}

RunSpec compose_run(const CampaignScene& scene, const std::string& method, double c, int r, std::size_t index) {
  RunSpec run;
  run.index = index;
  run.group = method;
  run.method = method;
  run.concentration = c;
  run.realization = r;
  run.seed = run_seed(scene.seed, c, r);
  run.file = method + "-c" + concentration_tag(c) + "-r" + std::to_string(r) + ".h5";
  run.label = method + " c=" + concentration_tag(c) + " #" + std::to_string(r);
  run.max_steps = scene.max_steps;
  run.min_window = scene.min_window;
  run.require_steady = scene.require_steady;

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "method" << YAML::Value << method;
  out << YAML::Key << "fluid_particles" << YAML::Value << scene.fluid_particles;
  out << YAML::Key << "concentration" << YAML::Value << number_text(c);
  out << YAML::Key << "seed" << YAML::Value << run.seed;
  out << YAML::Key << "steps" << YAML::Value << scene.steps_of(method);
  if (scene.target_error > 0) {
    out << YAML::Key << "target_error" << YAML::Value << number_text(scene.target_error);
    out << YAML::Key << "min_steps" << YAML::Value << scene.min_steps;
  }
  out << YAML::Key << "threads" << YAML::Value << scene.threads_per_run;
  out << YAML::Key << "checkpoint_interval" << YAML::Value << number_text(scene.checkpoint_interval);
  out << YAML::Key << "plots" << YAML::Value << scene.run_plots;
  YAML::Node method_keys(YAML::NodeType::Map);
  if (!scene.base_yaml.empty()) merge_into(method_keys, YAML::Load(scene.base_yaml));
  for (const auto& [m, text] : scene.per_method_yaml) {
    if (m == method && !text.empty()) merge_into(method_keys, YAML::Load(text));
  }
  for (const auto& item : method_keys) out << YAML::Key << item.first << YAML::Value << item.second;
  out << YAML::EndMap;
  read_scene_of(run, std::string(out.c_str()) + "\n", scene.file);
  return run;
}

std::vector<RunSpec> plan_runs(const CampaignScene& scene) {
  register_methods();
  std::vector<RunSpec> runs;
  for (int r = 1; r <= scene.realizations; ++r) {
    for (double c : scene.concentrations) {
      for (const auto& method : scene.methods) runs.push_back(compose_run(scene, method, c, r, runs.size()));
    }
  }
  return runs;
}

}  // namespace suspension::campaign
