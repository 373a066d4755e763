// Internal: the tabulated closure with the file its table came from (for error messages).
#pragma once

#include <suspension/closure.hpp>

#include <memory>
#include <string>
#include <vector>

namespace suspension::closure::detail {

// As make_tabulated(); errors name `file` and the keys table.c[i] / table.mu_r[i].
std::unique_ptr<Closure> make_tabulated(std::vector<double> c, std::vector<double> mu_r,
                                        const std::string& file);

}  // namespace suspension::closure::detail
