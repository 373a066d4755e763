// The README tables generated from a table of scene-key descriptions
// (engine/parameter_table.hpp): a README's section between the marker lines must equal the
// generated text; with SUSPENSION_UPDATE_README set in the environment it is rewritten.
#pragma once

#include <suspension/engine/parameter_table.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string begin_marker = "<!-- parameter table generated from ";
const std::string end_marker = "<!-- end of the generated parameter table -->";

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The README's generated section for `table_name` must equal `expected`; with
// SUSPENSION_UPDATE_README set, the section is rewritten instead.
// `test_file`: the test that generates and checks it (named in the marker line);
// `test_binary`: its executable (named in the failure message).
inline void check_readme(const std::string& readme, const std::string& table_name, const std::string& expected,
                         const std::string& test_file = "tests/channel/test_parameter_tables.cpp",
                         const std::string& test_binary = "parameter_table_tests") {
  const std::string path = std::string(SUSPENSION_SOURCE_DIR) + "/" + readme;
  std::string text = read_text(path);
  const std::string begin_line = begin_marker + table_name + " by " + test_file + " -->\n";
  const auto begin = text.find(begin_line);
  ASSERT_NE(begin, std::string::npos) << path << " has no line\n" << begin_line;
  const auto body = begin + begin_line.size();
  const auto end = text.find(end_marker, body);
  ASSERT_NE(end, std::string::npos) << path << " has no line " << end_marker;
  if (std::getenv("SUSPENSION_UPDATE_README") != nullptr) {
    text.replace(body, end - body, expected);
    std::ofstream(path) << text;
    return;
  }
  EXPECT_EQ(text.substr(body, end - body), expected)
      << path << ": the table differs from " << table_name
      << "; regenerate it with SUSPENSION_UPDATE_README=1 build/bin/" << test_binary;
}

// Every table: each key and each attribute described once, every entry has a meaning, and
// no text would split a README row.
template <class P>
void check_unique_and_readable(const std::vector<suspension::engine::Parameter<P>>& table) {
  std::set<std::string> keys, attributes;
  for (const auto& e : table) {
    SCOPED_TRACE(std::string(e.key));
    EXPECT_TRUE(keys.insert(std::string(e.key)).second) << "key described twice";
    if (!e.attribute.empty()) {
      EXPECT_TRUE(attributes.insert(std::string(e.attribute)).second) << "attribute described twice";
    }
    EXPECT_FALSE(e.meaning.empty());
    for (const auto& text : {e.meaning, e.default_text, e.allowed_text, e.units}) {
      EXPECT_EQ(std::string(text).find('|'), std::string::npos) << "a '|' would split the README table row";
    }
  }
}

}  // namespace
