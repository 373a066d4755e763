// frac1d: a PKN fracture carrying proppant, on SUNDIALS CVODE (issue 4).
//   frac1d run [SCENE.yaml] [-o OUT.h5]     one scene, or the embedded default per closure
//   frac1d convergence [-o DIR]              the work-precision report (Nordgren, pad-then-slurry)
#include <suspension/closure.hpp>
#include <suspension/core/error.hpp>
#include <suspension/frac1d/convergence.hpp>
#include <suspension/frac1d/default_run.hpp>
#include <suspension/frac1d/output.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/solver.hpp>
#include <suspension/version.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace suspension;
using namespace suspension::frac1d;

namespace {

fs::path executable_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : self.parent_path();
}

// Directories searched for fitted closures (*-closure.yaml): --tables, the installed
// share/suspension/tables next to the executable, the source tree's tables/.
std::vector<fs::path> closure_files(const std::string& tables_option) {
  std::vector<fs::path> dirs;
  if (!tables_option.empty()) {
    dirs.push_back(tables_option);
  } else {
    dirs.push_back(executable_dir() / ".." / "share" / "suspension" / "tables");
#ifdef FRAC1D_SOURCE_TABLES
    dirs.push_back(FRAC1D_SOURCE_TABLES);
#endif
  }
  std::vector<fs::path> files;
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && name.size() > 13 &&
          name.compare(name.size() - 13, 13, "-closure.yaml") == 0)
        files.push_back(entry.path());
    }
    if (!files.empty()) break;  // the first directory that has closures wins
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The closure files of the default run: those found by closure_files(--tables), then each
// --closure that is not one of them.
std::vector<fs::path> default_closure_files(const std::string& tables_option,
                                            const std::vector<std::string>& extra_closures) {
  std::vector<fs::path> files = closure_files(tables_option);
  for (const std::string& f : extra_closures) {
    // A closure given by --closure that the tables directory already holds runs once.
    const bool known = std::any_of(files.begin(), files.end(), [&](const fs::path& g) {
      std::error_code error;
      return fs::equivalent(g, f, error);
    });
    if (!known) files.emplace_back(f);
  }
  return files;
}

int run_command(const std::string& scene_path, std::string output, const std::string& tables,
                const std::vector<std::string>& closures, const std::vector<std::string>& models,
                bool plots, bool quiet) {
  RunOptions options;
  options.plots = plots;
  options.quiet = quiet;
  if (!scene_path.empty()) {
    options.output = output.empty() ? fs::path(scene_path).stem().string() + ".h5" : output;
    return run_scenes({read_scene_file(scene_path)}, options).status;
  }
  options.output = output.empty() ? std::string("frac1d-default.h5") : output;
  return run_default(models, default_closure_files(tables, closures), options).status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"frac1d: a PKN hydraulic fracture carrying proppant, integrated by SUNDIALS "
               "CVODE, with a slurry viscosity closure mu_s(c) = mu0 mu_r(c)"};
  app.set_version_flag("--version", std::string(suspension::version) + " (" +
                                        suspension::git_commit + ")");
  app.require_subcommand(1);

  auto* run_cmd = app.add_subcommand("run", "Run a scene (or, with none, the embedded default "
                                            "scene once per closure)");
  std::string scene, output, tables;
  std::vector<std::string> closures, models;
  bool no_plots = false, quiet = false;
  run_cmd->add_option("scene", scene, "scene file (YAML)")->check(CLI::ExistingFile);
  run_cmd->add_option("-o,--output", output, "result file (HDF5); default <scene>.h5 or "
                                             "frac1d-default.h5");
  run_cmd->add_option("--tables", tables, "directory searched for fitted *-closure.yaml "
                                          "(default run only)");
  run_cmd->add_option("--closure", closures, "extra closure file for the default run")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--model", models,
                      "extra law for the default run, at its scene defaults (comma separated): "
                      "mooney, eilers, thomas, zarraga, boyer")
      ->delimiter(',');
  run_cmd->add_flag("--no-plots", no_plots, "skip the PNG plots");
  run_cmd->add_flag("-q,--quiet", quiet, "only the summary");

  auto* conv = app.add_subcommand("convergence", "Work-precision report on Nordgren's problem and "
                                                 "three pad-then-slurry schedules: errors of l, "
                                                 "w(0), p(0) and the proppant front against "
                                                 "wall-clock time, observed orders");
  std::string conv_dir = "frac1d-convergence";
  bool quick = false;
  int repeats = 3;
  conv->add_option("-o,--output", conv_dir, "output directory (CSV, text, PNG)");
  conv->add_flag("--quick", quick, "fewer resolutions and tolerances (a smoke test)");
  conv->add_option("--repeats", repeats, "timing repeats (median)")->check(CLI::Range(1, 20));

  int status = 0;
  try {
    app.parse(argc, argv);
    if (run_cmd->parsed()) {
      status = run_command(scene, output, tables, closures, models, !no_plots, quiet);
    } else if (conv->parsed()) {
      WorkPrecisionOptions options;
      options.repeats = repeats;
      if (quick) {
        options.cells = {25, 50, 100, 200};
        options.rtols = {1e-6, 1e-9};
        options.repeats = 1;
        options.front_cells = {50, 100, 200};
        options.front_rtols = {1e-6, 1e-9};
        options.muscl_cells = {50};
      }
      std::string command = "frac1d convergence -o " + conv_dir + (quick ? " --quick" : "") +
                            " --repeats " + std::to_string(options.repeats);
      const WorkPrecisionReport report = work_precision(options);
      std::cout << write_work_precision(report, conv_dir, command);
      std::printf("frac1d: wrote %s/work_precision.{csv,txt,png}, work_precision_fronts.{csv,png}\n", conv_dir.c_str());
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const suspension::Error& e) {
    std::fprintf(stderr, "frac1d: error: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // a directory or file operation (create_directories, rename, copy) failed: its path
    // and the system's cause are in the message; like every failed write, status 1
    std::fprintf(stderr, "frac1d: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frac1d: internal error: %s\n", e.what());
    return 2;
  }
  return status;
}
