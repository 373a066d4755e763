// suspension: the command-line entry of libsuspension.
//   suspension demo                 the main job on its embedded default
//   suspension closure eval|fit|plot
//   suspension run SCENE.yaml [-o RESULT.h5] | --resume RESULT.h5
// Each subcommand lives in its component's command file (see command.hpp).
#include <suspension/core/error.hpp>
#include <suspension/version.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"suspension: effective viscosity of fluid-proppant slurries by particle "
               "simulation (Kuzkin, Krivtsov & Linkov), and the closures fitted to it"};
  app.set_version_flag("--version", std::string(suspension::version) + " (" +
                                        suspension::git_commit + ")");
  app.require_subcommand(1);
  suspension::app::setup_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const suspension::Error& e) {
    std::fprintf(stderr, "suspension: error: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // a directory or file operation (create_directories, rename, copy) failed: its path
    // and the system's cause are in the message; like every failed write, status 1
    std::fprintf(stderr, "suspension: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "suspension: internal error: %s\n", e.what());
    return 2;
  }
  return suspension::app::exit_status();
}
