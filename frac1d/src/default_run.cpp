// frac1d's default run (default_run.hpp): the embedded scene once per closure.
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/frac1d/default_run.hpp>
#include <suspension/frac1d/output.hpp>
#include <suspension/frac1d/solver.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>

#include "default_scene.hpp"

namespace suspension::frac1d {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

std::vector<Scene> default_scenes(const std::vector<std::string>& models,
                                  const std::vector<fs::path>& closure_files) {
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
  // any other law of the closure library at its scene defaults (default_c_star, A = 2 where
  // it has one), e.g. the laws other codes use: thomas, zarraga, boyer.
  for (const std::string& name : models) {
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
  for (const fs::path& file : closure_files) {
    YAML::Node n;
    n["file"] = fs::absolute(file).string();
    const std::string name = file.stem().string();
    const double c_star = closure::load(file).closure->domain_end();
    scenes.push_back(default_variant(name, n, c_star));
  }
  return scenes;
}

RunOutcome run_scenes(std::vector<Scene> scenes, const RunOptions& options) {
  RunOutcome outcome;
  std::vector<SceneRun> runs;
  for (Scene& scene : scenes) {
    if (!options.quiet) std::printf("frac1d: running %s (closure: %s)\n", scene.name.c_str(),
                                    scene.closure_source.c_str());
    Result result = run(scene.params);
    if (!options.quiet) std::printf("  %s\n", statistics_text(result.statistics).c_str());
    for (const auto& s : result.screenouts)
      if (!options.quiet) std::printf("  screen-out: %s at t = %.6g s, x = %.6g m\n", s.kind.c_str(), s.time, s.position);
    if (!options.quiet && result.max_fraction_above_valid_range > 0.0)
      std::printf("  closure valid range: up to %.3g %% of the proppant lay above c = %.4g, where the "
                  "closure is extrapolated (t = %.6g s)\n",
                  100.0 * result.max_fraction_above_valid_range, result.closure_valid_max,
                  result.time_of_max_fraction_above_valid_range);
    if (result.status != Status::completed) {
      std::fprintf(stderr, "frac1d: %s: %s (what was computed up to there is saved)\n",
                   scene.name.c_str(), result.message.c_str());
      if (result.status == Status::failed) outcome.status = 3;
    }
    runs.push_back({std::move(scene), std::move(result)});
  }
  write_result_file(options.output, runs);
  outcome.written.push_back(options.output);
  std::printf("\n%s\n", summary_table(runs).c_str());
  std::printf("frac1d: wrote %s\n", options.output.c_str());
  if (options.plots) {
    fs::path stem = options.output;
    stem.replace_extension();
    for (const fs::path& png : plot_runs(runs, stem)) {
      std::printf("frac1d: wrote %s\n", png.c_str());
      outcome.written.push_back(png);
    }
  }
  if (options.summary_file) {
    fs::path table = options.output;
    table.replace_extension(".txt");
    suspension::write_text_atomically(table, summary_table(runs));
    std::printf("frac1d: wrote %s\n", table.c_str());
    outcome.written.push_back(table);
  }
  return outcome;
}

RunOutcome run_default(const std::vector<std::string>& models,
                       const std::vector<fs::path>& closure_files, RunOptions options) {
  options.summary_file = true;
  return run_scenes(default_scenes(models, closure_files), options);
}

}  // namespace suspension::frac1d
