// frac1d's default run as a library call: the embedded default scene (a field-like
// pad-then-slurry treatment, src/default_scene.hpp) once per closure, its result file, PNGs
// and summary table. `frac1d run` (no scene) is this call after it has gathered the closure
// files (--tables, --closure); `suspension demo` calls it directly with the closure files it
// names, so the demo needs no frac1d executable and no shell.
#pragma once

#include <suspension/frac1d/scene.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::frac1d {

// The default scene once per closure, in this order: the built-in laws einstein (A = 2),
// maron-pierce (c* = 0.77), krieger-dougherty (c* = 0.67); each law named in `models` at its
// scene defaults (default_c_star; the three above are not repeated); each file of
// `closure_files`, named by its stem. A closure that diverges below the default packing
// limit 0.6 packs at 0.95 c* in its run (said on stderr). Throws InputError for an unknown
// model, and what closure::load throws for a bad file.
std::vector<Scene> default_scenes(const std::vector<std::string>& models,
                                  const std::vector<std::filesystem::path>& closure_files);

struct RunOptions {
  std::filesystem::path output;  // the HDF5 result file (one run: at the root; several: /runs/<name>)
  bool plots = true;             // <stem>-history.png and <stem>-profiles.png
  bool summary_file = false;     // <stem>.txt: the summary table
  bool quiet = false;            // print only the summary table
};

struct RunOutcome {
  int status = 0;  // 0, or 3 when a run failed (what it computed up to there is saved)
  std::vector<std::filesystem::path> written;  // the result file, the PNGs, the summary text
};

// Run each scene, write the products of options, print progress and the summary table to
// stdout (a failed or stopped run is reported on stderr).
RunOutcome run_scenes(std::vector<Scene> scenes, const RunOptions& options);

// The default run: run_scenes(default_scenes(models, closure_files), options) with the
// summary text written.
RunOutcome run_default(const std::vector<std::string>& models,
                       const std::vector<std::filesystem::path>& closure_files, RunOptions options);

}  // namespace suspension::frac1d
