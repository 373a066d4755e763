// Reading YAML at the edge: a scene or closure file is read here into plain parameter
// structs; the physics never sees YAML.
//
// A Reader is a node plus where it came from (file name, key path). Every getter
// validates type and range and throws suspension::InputError naming the file, the full
// key, the bad value and the allowed range. `finish()` rejects keys nobody asked for
// (typos are errors, not silently ignored defaults).
//
//   auto root = yaml::Reader::load_file("scene.yaml");
//   double c = root.number("concentration", 0.0, {0.0, 0.7});
//   auto th = root.child("thermostat");          // absent -> empty map
//   double tau = th.number("time_constant", 1.0, {1e-6, 1e6}, yaml::Range::open_low);
//   th.finish(); root.finish();
#pragma once

#include <suspension/core/range.hpp>

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace suspension::yaml {

class Reader {
 public:
  static Reader load_file(const std::filesystem::path& path);  // throws InputError on parse error
  static Reader load_string(const std::string& text, const std::string& name);  // name e.g. "<embedded>"
  Reader(YAML::Node node, std::string file, std::string key_path);

  // Whether the key is present (and not null); asking makes the key known, so that finish()'s
  // list of allowed keys names it even when it is absent.
  bool has(const std::string& key) const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_null() const { return !node_ || node_.IsNull(); }
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return path_; }
  std::string key_of(const std::string& key) const;  // full key path of a child
  const YAML::Node& node() const { return node_; }

  // Scalars. The `_required` forms throw when the key is absent.
  double number(const std::string& key, double fallback, const Range& range = {});
  double number_required(const std::string& key, const Range& range = {});
  std::int64_t integer(const std::string& key, std::int64_t fallback,
                       std::int64_t low = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t high = std::numeric_limits<std::int64_t>::max());
  std::int64_t integer_required(const std::string& key,
                                std::int64_t low = std::numeric_limits<std::int64_t>::min(),
                                std::int64_t high = std::numeric_limits<std::int64_t>::max());
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string string_required(const std::string& key);
  // A string that must be one of `allowed`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              const Range& range = {});

  // Sub-maps and sequences. child() of an absent key is an empty map (all defaults).
  Reader child(const std::string& key);
  std::vector<Reader> sequence(const std::string& key);  // absent -> empty
  // This node's value as a number (for sequence elements).
  double as_number(const Range& range = {}) const;

  // Throw InputError for any key of this map that no getter asked for.
  void finish() const;
  // Mark a key as known without reading it (read elsewhere).
  void accept(const std::string& key) { used_.insert(key); }

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& allowed, const std::string& problem) const;

 private:
  YAML::Node get(const std::string& key);
  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;  // the keys asked for (has() asks too)
};

}  // namespace suspension::yaml
