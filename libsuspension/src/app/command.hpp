// Subcommands of the `suspension` executable register themselves here, so main.cpp
// does not need to know them (no dispatch ladder). A command file does
//
//   namespace {
//   const bool registered = suspension::app::register_command(20, [](CLI::App& app) {
//     auto* cmd = app.add_subcommand("run", "Run one simulation scene");
//     ...
//     cmd->callback([=] { ... });   // throw suspension::Error on failure
//   });
//   }
// `order` sorts the subcommands in --help. Callbacks report failure by throwing
// suspension::Error (printed as "suspension: error: ..." with exit status 1), or set an
// exit status with set_exit_status().
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace suspension::app {

using CommandSetup = std::function<void(CLI::App&)>;
bool register_command(int order, CommandSetup setup);
// Apply every registered setup to `app` (in order).
void setup_commands(CLI::App& app);
// Exit status a command wants (default 0).
void set_exit_status(int status);
int exit_status();

}  // namespace suspension::app
