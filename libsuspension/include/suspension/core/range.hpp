// An allowed range of a number, as a scene key states it: "[0, 0.7]", "(0, inf)". Used by
// the YAML reader (yaml_reader.hpp) to check a value and by the parameter descriptions
// (engine/parameter_table.hpp) to document it; this header needs neither YAML nor HDF5.
#pragma once

#include <limits>
#include <string>

namespace suspension::yaml {

struct Range {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;   // true: value must be > low
  bool high_open = false;  // true: value must be < high
  std::string text() const;  // "[0, 0.7]", "(0, inf)" (range.cpp)
  bool contains(double v) const;
};
// A number as ranges and messages print it: 12 significant digits, "inf" (range.cpp).
std::string number_text(double v);

inline Range closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }

}  // namespace suspension::yaml
