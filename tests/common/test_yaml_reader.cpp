// yaml::Reader: every error names the file, the full key, the value and the range.
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>

#include <gtest/gtest.h>

using suspension::InputError;
using suspension::yaml::Reader;

namespace {
// Runs `body`, expects an InputError whose message holds every one of `parts`.
template <class Body>
void expect_input_error(Body body, std::initializer_list<const char*> parts) {
  try {
    body();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    for (const char* part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "missing '" << part << "' in: " << e.what();
    }
  }
}
}  // namespace

TEST(YamlReader, ReadsValuesAndDefaults) {
  auto r = Reader::load_string(
      "concentration: 0.3\nsteps: 1e5\nplacement: lattice\nthermostat: {time_constant: 2}\n"
      "times: [1, 2.5]\nflag: true\n",
      "scene.yaml");
  EXPECT_DOUBLE_EQ(r.number("concentration", 0, suspension::yaml::closed(0, 0.7)), 0.3);
  EXPECT_EQ(r.integer("steps", 1, 1), 100000);
  EXPECT_EQ(r.choice("placement", "auto", {"random", "lattice", "auto"}), "lattice");
  EXPECT_EQ(r.integer("seed", 7), 7);
  auto th = r.child("thermostat");
  EXPECT_DOUBLE_EQ(th.number("time_constant", 1.0, suspension::yaml::positive()), 2.0);
  EXPECT_DOUBLE_EQ(th.number("strip_width", 5.0), 5.0);
  EXPECT_EQ(r.numbers("times", {}), (std::vector<double>{1, 2.5}));
  EXPECT_TRUE(r.boolean("flag", false));
  auto absent = r.child("absent");
  EXPECT_DOUBLE_EQ(absent.number("x", 4.0), 4.0);
  EXPECT_NO_THROW(th.finish());
  EXPECT_NO_THROW(r.finish());
}

TEST(YamlReader, OutOfRangeNamesKeyValueAndRange) {
  auto r = Reader::load_string("concentration: 0.8\n", "scene.yaml");
  expect_input_error([&] { r.number("concentration", 0, suspension::yaml::closed(0, 0.7)); },
                     {"scene.yaml", "concentration", "0.8", "[0, 0.7]"});
}

TEST(YamlReader, WrongTypeAndUnknownKeysAreErrors) {
  auto r = Reader::load_string("steps: many\nthermostat: {time_constnat: 1}\n", "s.yaml");
  expect_input_error([&] { r.integer("steps", 1); }, {"s.yaml", "steps", "many", "integer"});
  auto th = r.child("thermostat");
  (void)th.number("time_constant", 1.0);
  expect_input_error([&] { th.finish(); }, {"thermostat.time_constnat", "unknown", "time_constant"});
  auto r2 = Reader::load_string("placement: diagonal\n", "s.yaml");
  expect_input_error([&] { r2.choice("placement", "auto", {"random", "lattice", "auto"}); },
                     {"placement", "diagonal", "random | lattice | auto"});
  auto r3 = Reader::load_string("times: [1, x]\n", "s.yaml");
  expect_input_error([&] { r3.numbers("times", {}); }, {"times[1]", "x"});
  auto r4 = Reader::load_string("steps: 2.5\n", "s.yaml");
  expect_input_error([&] { r4.integer("steps", 1); }, {"steps", "2.5"});
  auto r5 = Reader::load_string("x: 1\n", "s.yaml");
  expect_input_error([&] { r5.number_required("c_star"); }, {"c_star", "required"});
}

// A key the reader only asks about (has(), e.g. an optional block such as `snapshots`) is a
// known key: a misspelt key's error lists it among the allowed ones (it was left out).
TEST(YamlReader, KeysAskedByHasAreListedAsAllowed) {
  auto r = Reader::load_string("snapshot_interval: 5\n", "s.yaml");
  (void)r.integer("steps", 1);
  EXPECT_FALSE(r.has("snapshots"));
  expect_input_error([&] { r.finish(); }, {"snapshot_interval", "unknown", "snapshots", "steps"});
}

TEST(YamlReader, BrokenYamlAndMissingFilesAreErrors) {
  EXPECT_THROW(Reader::load_string("a: [1, 2\n", "bad.yaml"), suspension::Error);
  EXPECT_THROW(Reader::load_file("/nonexistent/scene.yaml"), InputError);
  EXPECT_THROW(Reader::load_string("just a string", "scalar.yaml"), InputError);
}

TEST(YamlReader, RepeatedKeysAreErrorsAtAnyDepth) {
  // yaml-cpp would keep both and return the first: "steps: 10 ... steps: 1000" must not
  // silently run 10 steps.
  expect_input_error([] { (void)Reader::load_string("steps: 10\nseed: 1\nsteps: 1000\n", "s.yaml"); },
                     {"s.yaml", "'steps'", "1000", "at most once", "line 3"});
  expect_input_error(
      [] { (void)Reader::load_string("thermostat:\n  time_constant: 1\n  time_constant: 2\n", "s.yaml"); },
      {"thermostat.time_constant", "'2'"});
  expect_input_error([] { (void)Reader::load_string("runs:\n  - {c: 0.1}\n  - {c: 0.2, c: 0.3}\n", "s.yaml"); },
                     {"runs[1].c", "'0.3'"});
  EXPECT_NO_THROW((void)Reader::load_string("a: {x: 1}\nb: {x: 2}\n", "s.yaml"));  // same key, different maps
}

TEST(YamlReader, AListOrMapAsAKeyIsAnErrorNamingIt) {
  // "times:,[30, 100]" in a flow map makes the list [30, 100] a key (fuzz_frac1d_scene found
  // it); every later key lookup would have thrown yaml-cpp's "bad conversion" instead.
  expect_input_error([] { (void)Reader::load_string("output: {times:,[30, 100]}\n", "s.yaml"); },
                     {"s.yaml", "output.<a list>", "a plain key", "is not a plain key"});
  expect_input_error([] { (void)Reader::load_string("? {a: 1}\n: 2\n", "s.yaml"); },
                     {"s.yaml", "<a map>", "is not a plain key"});
}
