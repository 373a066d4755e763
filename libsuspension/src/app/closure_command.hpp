// Internal to the `suspension closure` command (closure_command.cpp: eval, info and the
// registration; closure_fit_command.cpp: fit and plot).
#pragma once

#include <suspension/closure.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace suspension::app::closure_cli {

// `value` with `precision` significant digits (%g).
std::string number(double value, int precision = 6);
// "2D" | "3D" (also 2d, 2, 3d, 3); InputError naming --dimension otherwise.
closure::Dimension parse_dimension(const std::string& text);
// Adds `closure fit` and `closure plot` to the `closure` command.
void add_fit_commands(CLI::App* closure);

}  // namespace suspension::app::closure_cli
