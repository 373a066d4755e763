// Number formatting shared by the closure library's messages and files (internal).
#pragma once

#include <string>

namespace suspension::closure::detail {

// The shortest text that reads back as exactly `value` ("0.77", "1e-05", "inf", "nan").
std::string format_number(double value);

}  // namespace suspension::closure::detail
