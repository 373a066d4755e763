// The parameter descriptions of PD and SPH (engine/parameter_table.hpp, issue 13): each
// README's table of scene keys is exactly the text generated from the table; every
// default lies in its allowed range; keys and attributes are unique; a scene that sets
// every key reads into the struct and is written to the attributes with the same values;
// a value outside its range is an error naming file, key, value and range.
//
// To regenerate the README tables after changing a description:
//   SUSPENSION_UPDATE_README=1 build/bin/parameter_table_tests
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/engine/channel_parameters.hpp>
#include <suspension/engine/scene_keys.hpp>
#include <suspension/engine/state_file.hpp>
#include <suspension/methods/pd/parameter_table.hpp>
#include <suspension/methods/sph/parameter_table.hpp>

#include "readme_table.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace suspension;

namespace {

// A scene text setting `key` ("group.key" in a sub-map) to `value`.
std::string scene_with(const std::string& key, const std::string& value) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return key + ": " + value + "\n";
  return key.substr(0, dot) + ":\n  " + key.substr(dot + 1) + ": " + value + "\n";
}

// A value inside the entry's allowed values and different from the default (or the
// default when the entry has only one value), as YAML text, and as the number get() gives.
template <class P>
std::pair<std::string, double> other_value(const engine::Parameter<P>& e, const P& defaults) {
  using engine::ParameterType;
  const double d = e.get(defaults);
  switch (e.type) {
    case ParameterType::number: {
      const yaml::Range r = e.range_of ? e.range_of(defaults) : e.range;
      double v = d * 1.0625 + 0.0625;  // exact in binary: the value round-trips as text
      if (!r.contains(v)) v = r.low + (std::isfinite(r.high) ? 0.5 * (r.high - r.low) : 1.0);
      std::ostringstream text;
      text.precision(17);  // the text reads back as the same double
      text << v;
      return {text.str(), v};
    }
    case ParameterType::integer: {
      const double v = d + 1 <= e.range.high ? d + 1 : d - 1;
      return {std::to_string(static_cast<long long>(v)), v};
    }
    case ParameterType::flag: return {d != 0.0 ? "false" : "true", d != 0.0 ? 0.0 : 1.0};
    case ParameterType::named_flag: return {std::string(e.choices.at(d != 0.0 ? 1 : 0)), d != 0.0 ? 0.0 : 1.0};
    case ParameterType::choice: {
      const std::size_t i = (static_cast<std::size_t>(d) + 1) % e.choices.size();
      return {std::string(e.choices.at(i)), static_cast<double>(i)};
    }
    case ParameterType::text:
    case ParameterType::structured: break;  // not in the PD and SPH tables
  }
  ADD_FAILURE() << e.key << ": a text or structured entry in a method's table";
  return {};
}

template <class P>
P read_scene(const std::vector<engine::Parameter<P>>& table, const std::string& text) {
  auto scene = yaml::Reader::load_string(text, "scene.yaml");
  channel::CommonOptions options;
  P p = engine::parameters_from_table(scene, options, table);
  scene.finish();
  return p;
}

template <class P>
void check_descriptions(const std::vector<engine::Parameter<P>>& table) {
  using engine::ParameterType;
  const P defaults{};
  check_unique_and_readable(table);
  for (const auto& e : table) {
    SCOPED_TRACE(std::string(e.key));
    const double d = e.get(defaults);
    if (e.type == ParameterType::number || e.type == ParameterType::integer) {
      const yaml::Range r = e.range_of ? e.range_of(defaults) : e.range;
      EXPECT_TRUE(r.contains(d)) << "default " << d << " outside " << r.text();
    }
    if (e.type == ParameterType::number) {
      EXPECT_FALSE(e.units.empty()) << "a number states its units";
    }
    if (e.type == ParameterType::choice || e.type == ParameterType::named_flag) {
      EXPECT_LT(static_cast<std::size_t>(d), e.choices.size());
    }
  }
}

// Each key on its own: set to another allowed value, read, written to HDF5 attributes and
// read back; then a value outside the range is an error naming file, key, value, range.
template <class P>
void check_round_trip(const std::vector<engine::Parameter<P>>& table) {
  using engine::ParameterType;
  const P defaults{};
  const P read_defaults = read_scene(table, "{}\n");
  test_support::TempDir dir("parameter-tables");
  auto file = h5::File::create(dir / "parameters.h5");
  file.create_group("/parameters/m");
  for (const auto& e : table) {
    SCOPED_TRACE(std::string(e.key));
    EXPECT_EQ(e.get(read_defaults), e.get(defaults)) << "an empty scene gives the struct's default";
    const auto [text, value] = other_value(e, defaults);
    const P p = read_scene(table, scene_with(std::string(e.key), text));
    EXPECT_EQ(e.get(p), value) << "scene value " << text;
    for (const auto& other : table) {
      // (an entry whose range depends on other keys may take its default from them)
      if (other.key != e.key && !other.range_of) {
        EXPECT_EQ(other.get(p), other.get(defaults)) << "and only it: " << other.key;
      }
    }
    engine::write_parameter_attributes(engine::AttributeWriter{file, "/parameters/m"}, table, p);
    if (!e.attribute.empty()) {
      const std::string a(e.attribute);
      switch (e.type) {
        case ParameterType::number:
          EXPECT_EQ(file.attribute_double("/parameters/m", a), value);
          EXPECT_EQ(file.attribute_string("/parameters/m", a + "_units"), std::string(e.units));
          break;
        case ParameterType::integer:
          if (e.written_as_number) {
            EXPECT_EQ(file.attribute_double("/parameters/m", a), value);
          } else {
            EXPECT_EQ(static_cast<double>(file.attribute_int("/parameters/m", a)), value);
          }
          break;
        case ParameterType::flag:
        case ParameterType::named_flag:
          EXPECT_EQ(static_cast<double>(file.attribute_int("/parameters/m", a)), value);
          break;
        case ParameterType::choice:
          EXPECT_EQ(file.attribute_string("/parameters/m", a), text);
          break;
        case ParameterType::text:
        case ParameterType::structured: break;
      }
    }
    if (e.type == ParameterType::number || e.type == ParameterType::integer) {
      const yaml::Range r = e.range_of ? e.range_of(defaults) : e.range;
      const double bad = std::isfinite(r.high) ? r.high + 1.0 : r.low - 1.0;
      const std::string bad_text =
          e.type == ParameterType::integer ? std::to_string(static_cast<long long>(bad)) : yaml::number_text(bad);
      try {
        read_scene(table, scene_with(std::string(e.key), bad_text));
        ADD_FAILURE() << "value " << bad_text << " accepted";
      } catch (const InputError& error) {
        const std::string m = error.what();
        EXPECT_NE(m.find("scene.yaml"), std::string::npos) << m;
        EXPECT_NE(m.find("'" + std::string(e.key) + "'"), std::string::npos) << m;
        EXPECT_NE(m.find(bad_text), std::string::npos) << m;
        const std::string range_text = e.type == ParameterType::integer
                                           ? std::to_string(static_cast<long long>(r.high)) + "]"
                                           : r.text();
        EXPECT_NE(m.find(range_text), std::string::npos) << m;
      }
    }
  }
  file.discard();
}

}  // namespace

TEST(ParameterTables, PdReadmeTableIsGeneratedFromTheDescriptions) {
  check_readme("libsuspension/src/methods/pd/README.md", "pd::parameter_table()", engine::markdown_table(pd::parameter_table()));
}

TEST(ParameterTables, SphReadmeTableIsGeneratedFromTheDescriptions) {
  check_readme("libsuspension/src/methods/sph/README.md", "sph::parameter_table()",
               engine::markdown_table(sph::parameter_table()));
}

TEST(ParameterTables, PdDescriptionsAreComplete) { check_descriptions(pd::parameter_table()); }
TEST(ParameterTables, SphDescriptionsAreComplete) { check_descriptions(sph::parameter_table()); }

TEST(ParameterTables, PdKeysRoundTripThroughSceneAndAttributes) { check_round_trip(pd::parameter_table()); }
TEST(ParameterTables, SphKeysRoundTripThroughSceneAndAttributes) { check_round_trip(sph::parameter_table()); }

TEST(ParameterTables, PdAndSphShareTheChannelKeysWithOneMeaning) {
  // The shared entries come first in both tables, with the same key, attribute, units,
  // range and meaning (only the defaults, the struct's, may differ).
  const auto& pd_table = pd::parameter_table();
  const auto& sph_table = sph::parameter_table();
  const auto shared = engine::channel_parameters<pd::Parameters>().size();
  ASSERT_GE(pd_table.size(), shared);
  ASSERT_GE(sph_table.size(), shared);
  for (std::size_t i = 0; i < shared; ++i) {
    SCOPED_TRACE(std::string(pd_table[i].key));
    EXPECT_EQ(pd_table[i].key, sph_table[i].key);
    EXPECT_EQ(pd_table[i].attribute, sph_table[i].attribute);
    EXPECT_EQ(pd_table[i].units, sph_table[i].units);
    EXPECT_EQ(pd_table[i].meaning, sph_table[i].meaning);
    EXPECT_EQ(pd_table[i].range.text(), sph_table[i].range.text());
  }
  // A key both methods have outside the shared list keeps one attribute name and unit.
  for (const auto& a : pd_table) {
    for (const auto& b : sph_table) {
      if (a.key == b.key) {
        EXPECT_EQ(a.attribute, b.attribute) << a.key;
      }
    }
  }
}
