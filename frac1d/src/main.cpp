// frac1d: a PKN fracture carrying proppant, on SUNDIALS CVODE (issue 4).
//   frac1d run [SCENE.yaml] [-o OUT.h5]     one scene, or the embedded default per closure
//   frac1d convergence [-o DIR]              the work-precision report (Nordgren, pad-then-slurry)
#include <suspension/closure.hpp>
#include <suspension/common/atomic_file.hpp>
#include <suspension/common/error.hpp>
#include <suspension/frac1d/convergence.hpp>
#include <suspension/frac1d/output.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/solver.hpp>
#include <suspension/version.hpp>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

#include "default_scene.hpp"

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

// The default scene with its closure (and name) replaced. A closure that diverges below the
// default packing limit (proppant.max_concentration 0.6), e.g. a fitted Krieger-Dougherty with
// c* = 0.56, packs at 0.95 c* in its variant instead (the schedule's 0.4 stays below): the
// slurry of that law is immobile before 0.6, and a scene that asked for 0.6 with it is an
// input error (scene.cpp), which the embedded default must not turn into a failed run.
Scene default_variant(const std::string& name, const YAML::Node& closure, double c_star = 1.0) {
  YAML::Node root = YAML::Load(default_scene_yaml);
  root["name"] = name;
  root["fluid"]["closure"] = closure;
  const double packing = root["proppant"]["max_concentration"].as<double>();
  if (!(packing < c_star)) {
    root["proppant"]["max_concentration"] = 0.95 * c_star;
    std::fprintf(stderr, "frac1d: closure %s diverges at c* = %.4g, below the default packing limit %.2g: "
                 "its run packs at 0.95 c* = %.4g\n", name.c_str(), c_star, packing, 0.95 * c_star);
  }
  YAML::Emitter out;
  out << root;
  return read_scene_text(std::string("# frac1d default scene, closure variant\n") + out.c_str(),
                         "<embedded default: " + name + ">");
}

std::vector<Scene> default_scenes(const std::string& tables_option,
                                  const std::vector<std::string>& extra_closures,
                                  const std::vector<std::string>& extra_models) {
  std::vector<Scene> scenes;
  const auto model = [](const char* name, double c_star) {
    YAML::Node n;
    n["model"] = name;
    if (c_star > 0) n["c_star"] = c_star;
    n["A"] = 2.0;  // the seed paper's 2D Einstein coefficient (its fits are 2D)
    return n;
  };
  scenes.push_back(default_variant("einstein", model("einstein", 0)));
  scenes.push_back(default_variant("maron-pierce", model("maron-pierce", 0.77)));
  scenes.push_back(default_variant("krieger-dougherty", model("krieger-dougherty", 0.67)));
  // --model: any other law of the closure library at its scene defaults (default_c_star,
  // A = 2 where it has one), e.g. the laws other codes use: thomas, zarraga, boyer.
  for (const std::string& name : extra_models) {
    const std::vector<std::string>& known = closure::analytic_models();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : " | ") + k;
      throw suspension::InputError("<command line>", "--model", name, list, "is not a model");
    }
    if (name == "einstein" || name == "maron-pierce" || name == "krieger-dougherty") continue;
    YAML::Node n;
    n["model"] = name;
    scenes.push_back(default_variant(name, n, default_c_star(name)));
  }
  std::vector<fs::path> files = closure_files(tables_option);
  for (const std::string& f : extra_closures) {
    // A closure given by --closure that the tables directory already holds runs once.
    const bool known = std::any_of(files.begin(), files.end(), [&](const fs::path& g) {
      std::error_code error;
      return fs::equivalent(g, f, error);
    });
    if (!known) files.emplace_back(f);
  }
  for (const fs::path& file : files) {
    YAML::Node n;
    n["file"] = fs::absolute(file).string();
    std::string name = file.stem().string();
    const double c_star = closure::load(file).closure->domain_end();
    scenes.push_back(default_variant(name, n, c_star));
  }
  return scenes;
}

int run_command(const std::string& scene_path, std::string output, const std::string& tables,
                const std::vector<std::string>& closures, const std::vector<std::string>& models,
                bool plots, bool quiet) {
  std::vector<Scene> scenes;
  if (!scene_path.empty()) {
    scenes.push_back(read_scene_file(scene_path));
    if (output.empty()) output = fs::path(scene_path).stem().string() + ".h5";
  } else {
    scenes = default_scenes(tables, closures, models);
    if (output.empty()) output = "frac1d-default.h5";
  }
  std::vector<SceneRun> runs;
  int status = 0;
  for (Scene& scene : scenes) {
    if (!quiet) std::printf("frac1d: running %s (closure: %s)\n", scene.name.c_str(),
                            scene.closure_source.c_str());
    Result result = run(scene.params);
    if (!quiet) std::printf("  %s\n", statistics_text(result.statistics).c_str());
    for (const auto& s : result.screenouts)
      if (!quiet) std::printf("  screen-out: %s at t = %.6g s, x = %.6g m\n", s.kind.c_str(), s.time, s.position);
    if (!quiet && result.max_fraction_above_valid_range > 0.0)
      std::printf("  closure valid range: up to %.3g %% of the proppant lay above c = %.4g, where the "
                  "closure is extrapolated (t = %.6g s)\n",
                  100.0 * result.max_fraction_above_valid_range, result.closure_valid_max,
                  result.time_of_max_fraction_above_valid_range);
    if (result.status != Status::completed) {
      std::fprintf(stderr, "frac1d: %s: %s (what was computed up to there is saved)\n",
                   scene.name.c_str(), result.message.c_str());
      if (result.status == Status::failed) status = 3;
    }
    runs.push_back({std::move(scene), std::move(result)});
  }
  write_result_file(output, runs);
  std::printf("\n%s\n", summary_table(runs).c_str());
  std::printf("frac1d: wrote %s\n", output.c_str());
  if (plots) {
    fs::path stem = fs::path(output);
    stem.replace_extension();
    for (const fs::path& png : plot_runs(runs, stem)) std::printf("frac1d: wrote %s\n", png.c_str());
  }
  if (scene_path.empty()) {
    fs::path table = fs::path(output);
    table.replace_extension(".txt");
    suspension::write_text_atomically(table, summary_table(runs));
    std::printf("frac1d: wrote %s\n", table.c_str());
  }
  return status;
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
