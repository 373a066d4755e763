// Validated YAML reading (see yaml_reader.hpp).
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>

#include <cmath>
#include <set>
#include <sstream>

namespace suspension::yaml {

namespace {

std::string describe(const YAML::Node& node) {
  if (!node) return "<absent>";
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "<a list>";
  if (node.IsMap()) return "<a map>";
  return "<null>";
}

// yaml-cpp keeps both entries of a repeated key and node[key] returns the first, so a
// scene with "steps: 10" and later "steps: 1000" would silently run 10 steps: reject it.
void reject_repeated_keys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (!node) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      reject_repeated_keys(node[i], file, path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : describe(item.first);
    const std::string full = path.empty() ? key : path + "." + key;
    // A key must be a plain word: a list or map used as a key ("{[30, 100]: 1}", or
    // "times:,[30, 100]" in flow style) would make every later key lookup throw a
    // yaml-cpp conversion error instead of a clear message (found by fuzz_frac1d_scene).
    if (!item.first.IsScalar()) {
      throw InputError(file, full, describe(item.first), "a plain key (a word)",
                       "is not a plain key");
    }
    if (!seen.insert(key).second) {
      const auto mark = item.first.Mark();
      throw InputError(file, full, describe(item.second), "each key at most once per map",
                       "appears again" + (mark.line >= 0 ? " at line " + std::to_string(mark.line + 1) : std::string()) +
                           " (a repeated key would silently use only one of the values)");
    }
    reject_repeated_keys(item.second, file, full);
  }
}

}  // namespace

Reader Reader::load_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw InputError(path.string(), "<file>", path.string(), "an existing YAML file",
                     "does not exist");
  }
  try {
    return Reader(YAML::LoadFile(path.string()), path.string(), "");
  } catch (const YAML::Exception& e) {
    throw Error(path.string() + ": not valid YAML: " + e.what());
  }
}

Reader Reader::load_string(const std::string& text, const std::string& name) {
  try {
    return Reader(YAML::Load(text), name, "");
  } catch (const YAML::Exception& e) {
    throw Error(name + ": not valid YAML: " + e.what());
  }
}

Reader::Reader(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(key_path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap() && !node_.IsSequence() && path_.empty()) {
    throw InputError(file_, "<document>", describe(node_), "a map of keys", "is not a map");
  }
  if (path_.empty()) reject_repeated_keys(node_, file_, "");
}

std::string Reader::key_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void Reader::fail(const std::string& key, const std::string& value, const std::string& allowed,
                  const std::string& problem) const {
  throw InputError(file_, key_of(key), value, allowed, problem);
}

bool Reader::has(const std::string& key) const {
  used_.insert(key);
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node Reader::get(const std::string& key) {
  used_.insert(key);
  if (!node_ || node_.IsNull()) return YAML::Node();
  if (!node_.IsMap()) {
    throw InputError(file_, path_.empty() ? "<document>" : path_, describe(node_),
                     "a map of keys", "is not a map");
  }
  const YAML::Node& const_node = node_;
  return const_node[key];
}

double Reader::number(const std::string& key, double fallback, const Range& range) {
  const YAML::Node value = get(key);
  if (!value || value.IsNull()) return fallback;
  double result = 0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, result)) {
    fail(key, describe(value), "a number in " + range.text(), "is not a number");
  }
  if (!range.contains(result)) fail(key, describe(value), range.text(), "is out of range");
  return result;
}

double Reader::number_required(const std::string& key, const Range& range) {
  if (!has(key)) fail(key, "<absent>", "a number in " + range.text(), "is required");
  return number(key, 0.0, range);
}

std::int64_t Reader::integer(const std::string& key, std::int64_t fallback, std::int64_t low,
                             std::int64_t high) {
  const YAML::Node value = get(key);
  const std::string allowed = "an integer in [" + std::to_string(low) + ", " +
                              std::to_string(high) + "]";
  if (!value || value.IsNull()) return fallback;
  if (!value.IsScalar()) fail(key, describe(value), allowed, "is not an integer");
  long long parsed = 0;
  if (!YAML::convert<long long>::decode(value, parsed)) {
    // Accept 1e5-style integers written as floating point, when exact.
    double as_double = 0;
    if (!YAML::convert<double>::decode(value, as_double) || std::floor(as_double) != as_double ||
        std::fabs(as_double) > 9.0e18) {
      fail(key, describe(value), allowed, "is not an integer");
    }
    parsed = static_cast<long long>(as_double);
  }
  if (parsed < low || parsed > high) fail(key, describe(value), allowed, "is out of range");
  return parsed;
}

std::int64_t Reader::integer_required(const std::string& key, std::int64_t low, std::int64_t high) {
  if (!has(key)) {
    fail(key, "<absent>",
         "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]",
         "is required");
  }
  return integer(key, 0, low, high);
}

bool Reader::boolean(const std::string& key, bool fallback) {
  const YAML::Node value = get(key);
  if (!value || value.IsNull()) return fallback;
  bool result = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) {
    fail(key, describe(value), "true or false", "is not a boolean");
  }
  return result;
}

std::string Reader::string(const std::string& key, const std::string& fallback) {
  const YAML::Node value = get(key);
  if (!value || value.IsNull()) return fallback;
  if (!value.IsScalar()) fail(key, describe(value), "a string", "is not a string");
  return value.Scalar();
}

std::string Reader::string_required(const std::string& key) {
  if (!has(key)) fail(key, "<absent>", "a string", "is required");
  return string(key, "");
}

std::string Reader::choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) {
  const std::string value = string(key, fallback);
  for (const auto& option : allowed) {
    if (value == option) return value;
  }
  std::string list;
  for (const auto& option : allowed) list += (list.empty() ? "" : " | ") + option;
  fail(key, value, list, "is not one of the choices");
}

std::vector<double> Reader::numbers(const std::string& key, const std::vector<double>& fallback,
                                    const Range& range) {
  const YAML::Node value = get(key);
  if (!value || value.IsNull()) return fallback;
  if (!value.IsSequence()) fail(key, describe(value), "a list of numbers in " + range.text(),
                                "is not a list");
  std::vector<double> result;
  for (std::size_t i = 0; i < value.size(); ++i) {
    double item = 0;
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    if (!value[i].IsScalar() || !YAML::convert<double>::decode(value[i], item)) {
      fail(item_key, describe(value[i]), "a number in " + range.text(), "is not a number");
    }
    if (!range.contains(item)) fail(item_key, describe(value[i]), range.text(), "is out of range");
    result.push_back(item);
  }
  return result;
}

Reader Reader::child(const std::string& key) {
  const YAML::Node value = get(key);
  if (value && !value.IsNull() && !value.IsMap()) {
    fail(key, describe(value), "a map of keys", "is not a map");
  }
  return Reader(value ? value : YAML::Node(), file_, key_of(key));
}

std::vector<Reader> Reader::sequence(const std::string& key) {
  const YAML::Node value = get(key);
  std::vector<Reader> items;
  if (!value || value.IsNull()) return items;
  if (!value.IsSequence()) fail(key, describe(value), "a list", "is not a list");
  for (std::size_t i = 0; i < value.size(); ++i) {
    items.emplace_back(value[i], file_, key_of(key) + "[" + std::to_string(i) + "]");
  }
  return items;
}

double Reader::as_number(const Range& range) const {
  double result = 0;
  if (!node_ || !node_.IsScalar() || !YAML::convert<double>::decode(node_, result)) {
    throw InputError(file_, path_, describe(node_), "a number in " + range.text(),
                     "is not a number");
  }
  if (!range.contains(result)) {
    throw InputError(file_, path_, describe(node_), range.text(), "is out of range");
  }
  return result;
}

void Reader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& item : node_) {
    const std::string key = item.first.as<std::string>();
    if (used_.count(key) == 0) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(file_, key_of(key), describe(item.second),
                       known.empty() ? "no keys here" : "one of: " + known, "is an unknown key");
    }
  }
}

}  // namespace suspension::yaml
