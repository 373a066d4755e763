// frac1d results at the edge: the HDF5 result file (written atomically), the PNG plots,
// the text reports. Layout of a result (at the file root, or under a group):
//   /history/{time, length, front_speed, inlet_width, inlet_net_pressure, proppant_front,
//             injected_volume, fracture_volume, leaked_volume, leaked_volume_closed_form,
//             scheduled_proppant, injected_proppant, fracture_proppant, max_concentration}
//   /profiles/<k>/{x, width, concentration, net_pressure, flux}  (attributes time, length)
//   /screenout/{time, position, kind}
//   /solver   attributes: the CVODE statistics, wall time, status, message
//   /scene    attributes: every resolved parameter (and "<key>.units"), named and written as
//             frac1d::scene_parameters() describes them; dataset /scene/yaml
// Every dataset carries a `units` attribute.
#pragma once

#include <suspension/io/hdf5.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/solver.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::frac1d {

struct SceneRun {
  Scene scene;
  Result result;
};

// Write one run at `group` ("" = the root) of an open file.
void write_run(h5::File& file, const std::string& group, const SceneRun& run);
// The /scene group of a run at `group_path` (created): the scene text, its source, and an
// attribute for every key of scene_parameters() that names one.
void write_scene_attributes(h5::File& file, const std::string& group_path, const Scene& scene);
// One run -> its own file; several runs -> /runs/<name>/... in one file. Atomic.
void write_result_file(const std::filesystem::path& path, const std::vector<SceneRun>& runs);

// PNGs: <stem>-history.png (l, w(0), p(0) against t) and <stem>-profiles.png (w(x), c(x) at
// the output times), one series (or panel row) per run. Returns the files written.
std::vector<std::filesystem::path> plot_runs(const std::vector<SceneRun>& runs,
                                             const std::filesystem::path& stem);

// Short text table: one line per run (final l, w(0), p(0), front, screen-out, balances, cost).
std::string summary_table(const std::vector<SceneRun>& runs);
// The solver statistics of one run, several lines.
std::string statistics_text(const SolverStatistics& s);

}  // namespace suspension::frac1d
