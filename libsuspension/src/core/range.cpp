// Range (range.hpp): the text of an allowed range and the test of a value against it, and
// number_text, the form in which ranges and messages print numbers.
#include <suspension/core/range.hpp>

#include <cmath>
#include <sstream>

namespace suspension::yaml {

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

std::string Range::text() const {
  return std::string(low_open ? "(" : "[") + number_text(low) + ", " + number_text(high) +
         (high_open ? ")" : "]");
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = low_open ? v > low : v >= low;
  const bool below = high_open ? v < high : v <= high;
  return above && below;
}

}  // namespace suspension::yaml
