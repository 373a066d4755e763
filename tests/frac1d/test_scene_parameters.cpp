// frac1d's scene keys, described once (frac1d::scene_parameters(), issue 13): the table of
// keys in frac1d/README.md is exactly the text generated from the descriptions (the
// project's README-table checker, tests/channel/readme_table.hpp); keys and attributes are
// unique, each number states its SI units, defaults lie in their ranges; every key that the
// table reads, set alone to another allowed value, reads into exactly its member and is
// written to its /scene attribute (with its units) with that value; a value outside the
// range (or not one of the names) is an InputError naming the file, the key, the value and
// the allowed range; the keys read by scene.cpp's own code check the range their row states;
// every /scene attribute of earlier result files is still written.
//
// To regenerate the README table after changing a description:
//   SUSPENSION_UPDATE_README=1 build/bin/frac1d_scene_parameter_tests
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/frac1d/output.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/scene_parameters.hpp>

#include "channel/readme_table.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace suspension;
using namespace suspension::frac1d;
using engine::ParameterType;
using Entry = engine::Parameter<Scene>;

namespace {

const std::string this_test = "tests/frac1d/test_scene_parameters.cpp";
const std::string file_name = "keys.yaml";

// A valid scene with every group, as "key: value" lines per group ("" = the root map); a
// key of the table given in `set` replaces or adds its line.
std::string scene_text(const std::map<std::string, std::string>& set = {}) {
  std::map<std::string, std::map<std::string, std::string>> groups = {
      {"injection",
       {{"schedule", "[{until: 50.0, concentration: 0.0, rate: 0.02}, {until: 100.0, concentration: 0.3, rate: 0.02}]"}}},
      {"fluid", {{"closure", "{model: maron-pierce, c_star: 0.77}"}}},
      {"output", {{"times", "[10, 100]"}}},
  };
  for (const auto& [key, value] : set) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
      groups[""][key] = value;
    } else {
      groups[key.substr(0, dot)][key.substr(dot + 1)] = value;
    }
  }
  std::string text;
  for (const auto& [group, keys] : groups) {
    if (group.empty()) {
      for (const auto& [k, v] : keys) text += k + ": " + v + "\n";
      continue;
    }
    text += group + ":\n";
    for (const auto& [k, v] : keys) text += "  " + k + ": " + v + "\n";
  }
  return text;
}

Scene read(const std::map<std::string, std::string>& set = {}) {
  return read_scene_text(scene_text(set), file_name);
}

// The value of an entry as text (numbers to 17 digits), for comparing scenes entry by entry.
std::string value_of(const Entry& e, const Scene& s) {
  switch (e.type) {
    case ParameterType::integer: return std::to_string(e.get_integer(s));
    case ParameterType::text: return e.get_text(s);
    case ParameterType::choice: return std::string(e.choices.at(static_cast<std::size_t>(e.get(s))));
    case ParameterType::structured: return "";
    default: {
      std::ostringstream out;
      out.precision(17);
      out << e.get(s);
      return out.str();
    }
  }
}

yaml::Range range_in(const Entry& e, const Scene& s) { return e.range_of ? e.range_of(s) : e.range; }

// Another allowed value than the one `s` holds, as scene text (it reads back as value_of).
std::string other_value(const Entry& e, const Scene& s) {
  switch (e.type) {
    case ParameterType::number: {
      const double d = e.get(s);
      const yaml::Range r = range_in(e, s);
      double v = d * 1.0625 + 0.0625;  // exact in binary
      if (!r.contains(v)) v = r.low + (std::isfinite(r.high) ? 0.5 * (r.high - r.low) : 1.0);
      std::ostringstream out;
      out.precision(17);
      out << v;
      return out.str();
    }
    case ParameterType::integer: {
      const std::int64_t d = e.get_integer(s);
      return std::to_string(d < e.high ? d + 1 : d - 1);
    }
    case ParameterType::choice:
      return std::string(e.choices.at((static_cast<std::size_t>(e.get(s)) + 1) % e.choices.size()));
    case ParameterType::text: return "other";
    default: break;
  }
  ADD_FAILURE() << "no other value for " << e.key;
  return "";
}

}  // namespace

TEST(Frac1dSceneParameters, ReadmeTableIsGeneratedFromTheDescriptions) {
  check_readme("frac1d/README.md", "frac1d::scene_parameters()",
               engine::markdown_table(scene_parameters(), "`/scene` attribute"), this_test,
               "frac1d_scene_parameter_tests");
}

TEST(Frac1dSceneParameters, DescriptionsAreComplete) {
  const auto& table = scene_parameters();
  check_unique_and_readable(table);
  const Scene defaults{};
  for (const Entry& e : table) {
    SCOPED_TRACE(std::string(e.key));
    if (e.type == ParameterType::number || e.type == ParameterType::integer) {
      EXPECT_FALSE(e.units.empty()) << "a number states its SI units ('1': dimensionless)";
    }
    if (e.type == ParameterType::structured) {
      EXPECT_FALSE(e.default_text.empty());
      EXPECT_FALSE(e.allowed_text.empty());
      // scene.cpp checks the plain range of such a key as the row states it
      if (std::isfinite(e.range.low) || std::isfinite(e.range.high)) {
        EXPECT_EQ(std::string(e.allowed_text).rfind(e.range.text(), 0), 0u) << e.allowed_text;
      }
      continue;
    }
    // every key the table reads has its /scene attribute, but injection.rate: the file
    // has always given each stage's rate instead (injection.schedule.rate)
    EXPECT_EQ(e.attribute.empty(), e.key == "injection.rate");
    if (e.type == ParameterType::number && e.default_text.empty()) {
      EXPECT_TRUE(e.range.contains(e.get(defaults))) << e.range.text();
    }
    if (e.type == ParameterType::integer) {
      EXPECT_GE(e.get_integer(defaults), e.low);
      EXPECT_LE(e.get_integer(defaults), e.high);
    }
  }
  EXPECT_THROW(scene_parameter("fracture.width"), Error);
}

// Each key of the table alone: another allowed value reads into exactly its member and is
// written to its attribute; a bad value is an error naming file, key, value and range.
TEST(Frac1dSceneParameters, KeysRoundTripThroughSceneAndAttributes) {
  const auto& table = scene_parameters();
  const Scene base = read();
  test_support::TempDir dir("frac1d-scene-keys");
  auto file = h5::File::create(dir / "attributes.h5");
  int checked = 0;
  for (const Entry& e : table) {
    if (e.type == ParameterType::structured) continue;
    const std::string key(e.key);
    SCOPED_TRACE(key);
    ++checked;
    if (e.default_text.empty()) {
      EXPECT_EQ(value_of(e, base), value_of(e, Scene{})) << "a scene without the key gives the default";
    }
    const std::string text = other_value(e, base);
    const Scene s = read({{key, text}});
    EXPECT_EQ(value_of(e, s), text) << "scene value " << text;
    for (const Entry& other : table) {
      if (other.key != e.key && other.type != ParameterType::structured) {
        EXPECT_EQ(value_of(other, s), value_of(other, base)) << "and only it: " << other.key;
      }
    }
    const std::string group = "/k" + std::to_string(checked);
    write_scene_attributes(file, group, s);
    const std::string a(e.attribute);
    switch (a.empty() ? ParameterType::structured : e.type) {
      case ParameterType::number:
      case ParameterType::integer:
        EXPECT_EQ(yaml::number_text(file.attribute_double(group, a)), yaml::number_text(e.get(s)));
        EXPECT_EQ(file.attribute_string(group, a + ".units"), std::string(e.units));
        break;
      case ParameterType::choice:
      case ParameterType::text: EXPECT_EQ(file.attribute_string(group, a), text); break;
      case ParameterType::structured: break;  // no attribute
      default: ADD_FAILURE() << "no such entries in frac1d's table";
    }
    // A bad value: outside the range, or not one of the names (any text is a name).
    std::string bad, range;
    if (e.type == ParameterType::number) {
      const yaml::Range r = range_in(e, base);
      bad = yaml::number_text(std::isfinite(r.high) ? r.high + 1.0 : r.low - 1.0);
      range = r.text();
    } else if (e.type == ParameterType::integer) {
      bad = std::to_string(e.high + 1);
      range = "[" + std::to_string(e.low) + ", " + std::to_string(e.high) + "]";
    } else if (e.type == ParameterType::choice) {
      bad = "nonsense";
      range = std::string(e.choices.front());
    } else {
      continue;
    }
    try {
      read({{key, bad}});
      ADD_FAILURE() << "value " << bad << " accepted";
    } catch (const InputError& error) {
      const std::string m = error.what();
      EXPECT_EQ(error.file(), file_name) << m;
      EXPECT_EQ(error.key(), key) << m;
      EXPECT_EQ(error.value(), bad) << m;
      EXPECT_NE(m.find(range), std::string::npos) << m;
    }
  }
  file.discard();
  EXPECT_EQ(checked, 20) << "the keys the table reads (the rest are structured)";
}

// The keys scene.cpp reads with its own code take the plain range of their row
// (scene_parameter(key).range): a value outside it is refused with that range.
TEST(Frac1dSceneParameters, StructuredKeysCheckTheRangeOfTheirRow) {
  struct Case {
    const char* key;  // the row
    std::map<std::string, std::string> set;
    const char* error_key;
  };
  const Case cases[] = {
      {"injection.schedule[k].concentration",
       {{"injection.schedule", "[{until: 50.0, concentration: 1.5}]"}}, "injection.schedule[0].concentration"},
      {"injection.schedule[k].rate", {{"injection.schedule", "[{until: 50.0, rate: -1.0}]"}},
       "injection.schedule[0].rate"},
      {"fluid.closure.c_star", {{"fluid.closure", "{model: maron-pierce, c_star: 1.5}"}}, "fluid.closure.c_star"},
      {"fluid.closure.PARAMETER", {{"fluid.closure", "{model: krieger-dougherty, c_star: 0.67, A: -1}"}},
       "fluid.closure.A"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    const Entry& e = scene_parameter(c.key);
    try {
      read(c.set);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), c.error_key) << error.what();
      EXPECT_EQ(error.allowed(), e.range.text()) << error.what();
    }
  }
}

// The defaults that follow other keys (the rows' default texts): name, the packing limit,
// the bridging concentration, each stage's rate.
TEST(Frac1dSceneParameters, DefaultsThatFollowOtherKeys) {
  const Scene s = read();
  EXPECT_EQ(s.name, "keys");  // the file's stem
  EXPECT_EQ(s.params.max_concentration, 0.6);  // min(0.6, 0.99 c*)
  EXPECT_EQ(read({{"fluid.closure", "{model: krieger-dougherty, c_star: 0.5}"}}).params.max_concentration,
            0.99 * 0.5);
  EXPECT_EQ(s.params.bridging_concentration, 0.15);  // half the first slurry's 0.3
  EXPECT_EQ(s.params.front_concentration(), 0.15);
  const Scene rate = read({{"injection.rate", "0.03"}, {"injection.schedule", "[{until: 50.0}, {until: 100.0, rate: 0.01}]"}});
  EXPECT_EQ(rate.params.schedule.at(0).rate, 0.03);  // injection.rate
  EXPECT_EQ(rate.params.schedule.at(1).rate, 0.01);
  // the ranges that follow other keys
  EXPECT_THROW(read({{"proppant.bridging_concentration", "0.6"}}), InputError);  // [0, max_concentration)
  EXPECT_THROW(read({{"solver.start_time", "50"}}), InputError);                 // [0, first until)
  EXPECT_NO_THROW(read({{"solver.start_time", "49.5"}}));
}

// The /scene attributes that result files have always carried (users' scripts read them by
// name): every one is still written, with its type (a double, a list of doubles, a string).
TEST(Frac1dSceneParameters, TheSceneAttributesOfEarlierResultFilesAreAllWritten) {
  const Scene s = read();
  test_support::TempDir dir("frac1d-scene-attributes");
  auto file = h5::File::create(dir / "scene.h5");
  write_scene_attributes(file, "/scene", s);
  for (const char* name :
       {"fluid.viscosity", "fracture.height", "fracture.leakoff_coefficient", "fracture.plane_strain_modulus",
        "proppant.bridging_concentration", "proppant.bridging_factor", "proppant.diameter",
        "proppant.max_concentration", "solver.atol", "solver.bridging_ramp", "solver.cells", "solver.closed_width",
        "solver.max_steps", "solver.rtol", "solver.start_time"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(file.attribute_double("/scene", name), scene_parameter(name).get(s));
    EXPECT_FALSE(file.attribute_string("/scene", std::string(name) + ".units").empty());
  }
  EXPECT_EQ(file.attribute_string("/scene", "solver.cells.units"), "1");
  EXPECT_EQ(file.attribute_string("/scene", "fracture.leakoff_coefficient.units"), "m s^-1/2");
  EXPECT_EQ(file.attribute_string("/scene", "name"), "keys");
  EXPECT_EQ(file.attribute_string("/scene", "source"), file_name);
  EXPECT_EQ(file.attribute_string("/scene", "fluid.closure"), "model maron-pierce c*=0.77");
  EXPECT_EQ(file.attribute_string("/scene", "proppant.on_screenout"), "continue");
  EXPECT_EQ(file.attribute_string("/scene", "solver.jacobian"), "bordered");
  EXPECT_EQ(file.attribute_string("/scene", "solver.proppant_scheme"), "front-tracking");
  for (const char* name : {"injection.schedule.until", "injection.schedule.concentration", "injection.schedule.rate",
                           "output.times"}) {
    EXPECT_TRUE(file.has_attribute("/scene", name)) << name;
  }
  EXPECT_EQ(file.attribute_string("/scene", "injection.schedule.until.units"), "s");
  EXPECT_EQ(file.attribute_string("/scene", "injection.schedule.rate.units"), "m^3/s (one wing)");
  EXPECT_EQ(file.attribute_string("/scene", "output.times.units"), "s");
  EXPECT_FALSE(file.has_attribute("/scene", "injection.schedule.concentration.units"));
  EXPECT_EQ(file.read_string("/scene/yaml"), s.text);
  file.discard();
}
