// The descriptions of the run driver's and the campaign's scene keys
// (channel::run_option_parameters(), campaign::scene_parameters(), campaign::fit_parameters();
// engine/parameter_table.hpp, issue 13): each README's table of keys is exactly the text
// generated from them; keys and attributes are unique; defaults lie in their ranges; every
// key, set alone to another allowed value, reads into exactly its member and is written to
// its attribute (with its units) with that value; a value outside the range (or not one of
// the choices) is an InputError naming the file, the key, the value and the allowed range.
//
// To regenerate the README tables after changing a description:
//   SUSPENSION_UPDATE_README=1 build/bin/parameter_table_tests
#include <suspension/campaign/campaign.hpp>
#include <suspension/campaign/scene.hpp>
#include <suspension/run/parameter_attributes.hpp>
#include <suspension/run/run.hpp>
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>

#include "readme_table.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>

using namespace suspension;
using engine::ParameterType;

namespace {

const std::string this_test = "tests/channel/test_scene_key_tables.cpp";

// "key: value", or "group:\n  key: value" for "group.key".
std::string key_text(const std::string& key, const std::string& value) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return key + ": " + value + "\n";
  return key.substr(0, dot) + ":\n  " + key.substr(dot + 1) + ": " + value + "\n";
}

// The value of an entry as text (numbers to 17 digits), for comparing structs entry by entry.
template <class P>
std::string value_of(const engine::Parameter<P>& e, const P& p) {
  switch (e.type) {
    case ParameterType::integer: return std::to_string(e.get_integer(p));
    case ParameterType::text: return e.get_text(p);
    case ParameterType::structured: return "";
    default: {
      std::ostringstream s;
      s.precision(17);
      s << e.get(p);
      return s.str();
    }
  }
}

// Another allowed value than the default, as scene text (it reads back as value_of gives it).
template <class P>
std::string other_value(const engine::Parameter<P>& e, const P& defaults) {
  switch (e.type) {
    case ParameterType::number: {
      const double d = e.get(defaults);
      double v = d * 1.0625 + 0.0625;  // exact in binary
      if (!e.range.contains(v)) v = e.range.low + (std::isfinite(e.range.high) ? 0.5 * (e.range.high - e.range.low) : 1.0);
      std::ostringstream s;
      s.precision(17);
      s << v;
      return s.str();
    }
    case ParameterType::integer: {
      const std::int64_t d = e.get_integer(defaults);
      return std::to_string(d < e.high ? std::max(d + 1, e.low) : d - 1);
    }
    case ParameterType::flag: return e.get(defaults) != 0.0 ? "false" : "true";
    case ParameterType::named_flag: return std::string(e.choices.at(e.get(defaults) != 0.0 ? 1 : 0));
    case ParameterType::choice:
      return std::string(e.choices.at((static_cast<std::size_t>(e.get(defaults)) + 1) % e.choices.size()));
    case ParameterType::text: {
      const auto names = engine::choice_names(e);
      if (names.empty()) return "other";
      for (const auto& n : names)
        if (n != e.get_text(defaults)) return n;
      return names.front();
    }
    case ParameterType::structured: break;
  }
  return "";
}

template <class P>
void check_descriptions(const std::vector<engine::Parameter<P>>& table) {
  const P defaults{};
  check_unique_and_readable(table);
  for (const auto& e : table) {
    SCOPED_TRACE(std::string(e.key));
    if (e.type == ParameterType::structured) {
      EXPECT_FALSE(e.default_text.empty());
      EXPECT_FALSE(e.allowed_text.empty());
      continue;
    }
    // (a default_text says the default is not P{}'s: it follows another key or the file name)
    if (e.type == ParameterType::number && e.default_text.empty()) {
      EXPECT_TRUE(e.range.contains(e.get(defaults))) << e.range.text();
    }
    if (e.type == ParameterType::integer && e.default_text.empty() && !e.required) {
      EXPECT_GE(e.get_integer(defaults), e.low);
      EXPECT_LE(e.get_integer(defaults), e.high);
    }
  }
}

// Reads a scene text through the code under test into P (throws InputError).
template <class P>
using SceneReader = std::function<P(const std::string& text)>;

// Each key alone: another allowed value reads into exactly its member and is written to
// its attribute; a bad value is an error naming file, key, value and range. `prefix`: keys
// every scene needs (the campaign's fluid_particles, the driver's method).
template <class P>
void check_round_trip(const std::vector<engine::Parameter<P>>& table, const SceneReader<P>& read,
                      const std::string& prefix, const std::string& file_name,
                      const std::function<std::string(const engine::Parameter<P>&, std::string)>& adjust) {
  const P defaults{};
  const P read_defaults = read(prefix);
  test_support::TempDir dir("scene-key-tables");
  auto file = h5::File::create(dir / "attributes.h5");
  for (const auto& e : table) {
    if (e.type == ParameterType::structured) continue;
    const std::string key(e.key);
    SCOPED_TRACE(key);
    const bool in_prefix = prefix.find(key + ":") != std::string::npos;
    if (e.default_text.empty() && !e.required) {
      EXPECT_EQ(value_of(e, read_defaults), value_of(e, defaults)) << "an empty scene gives the struct's default";
    }
    const std::string text = adjust(e, other_value(e, defaults));
    const P p = read((in_prefix ? std::string() : prefix) + key_text(key, text));
    const std::string expected = e.type == ParameterType::flag ? (text == "true" ? "1" : "0") : text;
    EXPECT_EQ(value_of(e, p), expected) << "scene value " << text;
    for (const auto& other : table) {
      // (an entry with a default_text may take its default from another key: snapshots.interval)
      if (other.key != e.key && other.type != ParameterType::structured && other.default_text.empty()) {
        EXPECT_EQ(value_of(other, p), value_of(other, read_defaults)) << "and only it: " << other.key;
      }
    }
    const std::string group = "/k" + std::to_string(&e - table.data());
    file.create_group(group);
    channel::write_parameter_attributes(file, group, table, p);
    if (!e.attribute.empty()) {
      const std::string a(e.attribute);
      switch (e.type) {
        case ParameterType::number: EXPECT_EQ(yaml::number_text(file.attribute_double(group, a)), yaml::number_text(e.get(p))); break;
        case ParameterType::integer: EXPECT_EQ(file.attribute_int(group, a), e.get_integer(p)); break;
        case ParameterType::flag: EXPECT_EQ(file.attribute_int(group, a), text == "true" ? 1 : 0); break;
        case ParameterType::text: EXPECT_EQ(file.attribute_string(group, a), text); break;
        default: ADD_FAILURE() << "no such entries in these tables";
      }
      const bool units = !e.units.empty() && (e.type == ParameterType::number || e.type == ParameterType::integer);
      EXPECT_EQ(file.has_attribute(group, a + "_units"), units);
      if (units) {
        EXPECT_EQ(file.attribute_string(group, a + "_units"), std::string(e.units));
      }
    }
    // A bad value: outside the range, or not one of the names.
    std::string bad, range;
    if (e.type == ParameterType::number) {
      const double v = std::isfinite(e.range.high) ? e.range.high + 1.0 : e.range.low - 1.0;
      bad = yaml::number_text(v);
      range = e.range.text();
    } else if (e.type == ParameterType::integer) {
      bad = std::to_string(e.high < std::numeric_limits<std::int64_t>::max() ? e.high + 1 : e.low - 1);
      range = "[" + std::to_string(e.low) + ", " + std::to_string(e.high) + "]";
    } else if (e.type == ParameterType::text && !engine::choice_names(e).empty()) {
      bad = "nonsense";
      range = engine::choice_names(e).front();
    } else if (e.type == ParameterType::flag) {
      bad = "maybe";
      range = "true or false";
    } else {
      continue;  // any text is allowed
    }
    try {
      read((in_prefix ? std::string() : prefix) + key_text(key, bad));
      ADD_FAILURE() << "value " << bad << " accepted";
    } catch (const InputError& error) {
      const std::string m = error.what();
      EXPECT_NE(m.find(file_name), std::string::npos) << m;
      EXPECT_NE(m.find("'" + key + "'"), std::string::npos) << m;
      EXPECT_NE(m.find(bad), std::string::npos) << m;
      EXPECT_NE(m.find(range), std::string::npos) << m;
    }
  }
  file.discard();
}

channel::RunOptions read_driver(const std::string& text) {
  auto scene = yaml::Reader::load_string(text, "run.yaml");
  auto o = channel::read_run_options(scene);
  scene.finish();
  return o;
}

}  // namespace

TEST(SceneKeyTables, DriverReadmeTableIsGeneratedFromTheDescriptions) {
  check_readme("libsuspension/src/run/README.md", "channel::run_option_parameters()",
               engine::markdown_table(channel::run_option_parameters(), "`/parameters/driver` attribute"), this_test);
}

TEST(SceneKeyTables, CampaignReadmeTablesAreGeneratedFromTheDescriptions) {
  check_readme("libsuspension/src/campaign/README.md", "campaign::scene_parameters()",
               engine::markdown_table(campaign::scene_parameters(), "`/campaign` attribute"), this_test);
  check_readme("libsuspension/src/campaign/README.md", "campaign::fit_parameters()",
               engine::markdown_table(campaign::fit_parameters(), "`/campaign` attribute"), this_test);
}

TEST(SceneKeyTables, DescriptionsAreComplete) {
  check_descriptions(channel::run_option_parameters());
  check_descriptions(campaign::scene_parameters());
  check_descriptions(campaign::fit_parameters());
}

TEST(SceneKeyTables, DriverKeysRoundTripThroughSceneAndAttributes) {
  campaign::register_methods();
  ASSERT_FALSE(channel::registered_methods().empty());
  const std::string method = channel::registered_methods().front();
  check_round_trip<channel::RunOptions>(
      channel::run_option_parameters(), read_driver, "method: " + method + "\n", "run.yaml",
      [](const engine::Parameter<channel::RunOptions>&, std::string v) { return v; });
}

TEST(SceneKeyTables, DriverKeysKeepTheirErrorsAndDefaults) {
  try {
    read_driver("steps: 10\n");
    ADD_FAILURE() << "a scene without method accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'method'"), std::string::npos) << e.what();
  }
  campaign::register_methods();
  const std::string method = "method: " + channel::registered_methods().front() + "\n";
  EXPECT_EQ(read_driver(method).snapshot_interval, 0) << "no snapshots without the map";
  EXPECT_EQ(read_driver(method + "snapshots: {file: s.h5md}\n").snapshot_interval, 1000) << "the map's default";
  EXPECT_THROW(read_driver(method + "snapshots: {intervall: 5}\n"), InputError) << "unknown key in the map";
}

TEST(SceneKeyTables, CampaignKeysRoundTripThroughSceneAndAttributes) {
  const auto read = [](const std::string& text) { return campaign::read_campaign_scene(text, "campaign.yaml"); };
  // max_steps: 0 or at least steps (a multi-key check of scene.cpp).
  const auto adjust = [](const engine::Parameter<campaign::CampaignScene>& e, std::string v) {
    return e.key == "max_steps" ? std::to_string(campaign::CampaignScene{}.steps + 1) : v;
  };
  check_round_trip<campaign::CampaignScene>(campaign::scene_parameters(), read, "fluid_particles: 3600\n",
                                            "campaign.yaml", adjust);
  check_round_trip<campaign::FitSettings>(
      campaign::fit_parameters(), [&](const std::string& text) { return read(text).fit; }, "fluid_particles: 3600\n",
      "campaign.yaml", [](const engine::Parameter<campaign::FitSettings>&, std::string v) { return v; });
}

TEST(SceneKeyTables, CampaignRequiresFluidParticles) {
  try {
    campaign::read_campaign_scene("realizations: 2\n", "campaign.yaml");
    ADD_FAILURE() << "a campaign without fluid_particles accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'fluid_particles'"), std::string::npos) << m;
    EXPECT_NE(m.find("[100, 100000000]"), std::string::npos) << m;
  }
}
