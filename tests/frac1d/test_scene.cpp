// Scenes (the issue's example, errors naming file/key/value/range) and the result file.
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/frac1d/output.hpp>
#include <suspension/frac1d/scene.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cases.hpp"
#include "support/temp_dir.hpp"

using namespace frac1d_test;
namespace fs = std::filesystem;

namespace {

// The scene of issue 4, verbatim (with fewer cells for the test).
const char* issue_scene = R"(
fracture: {height: 20.0, plane_strain_modulus: 2.5e10, leakoff_coefficient: 0.0}
injection:
  rate: 0.02                 # m3/s, one wing
  schedule: [{until: 50.0, concentration: 0.0}, {until: 500.0, concentration: 0.5}]
fluid:
  viscosity: 0.1             # mu0, Pa s
  closure: {model: maron-pierce, c_star: 0.77}   # or {file: path/to/closure.yaml}
proppant: {diameter: 6.0e-4, bridging_factor: 3.0}
output: {times: [10, 50, 100, 500]}
solver: {cells: 60, rtol: 1.0e-6, atol: 1.0e-10}
)";

using TempDir = test_support::TempDir;

// The InputError of reading `text`, or fail.
suspension::InputError error_of(const std::string& text) {
  try {
    read_scene_text(text, "bad.yaml");
  } catch (const suspension::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return suspension::InputError("", "", "", "");
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST(Frac1dScene, TheIssueExample) {
  const Scene s = read_scene_text(issue_scene, "issue.yaml");
  const Params& p = s.params;
  EXPECT_EQ(p.height, 20.0);
  EXPECT_EQ(p.plane_strain_modulus, 2.5e10);
  EXPECT_EQ(p.leakoff_coefficient, 0.0);
  ASSERT_EQ(p.schedule.size(), 2u);
  EXPECT_EQ(p.schedule[1].until, 500.0);
  EXPECT_EQ(p.schedule[1].concentration, 0.5);
  EXPECT_EQ(p.schedule[1].rate, 0.02);
  EXPECT_EQ(p.viscosity, 0.1);
  EXPECT_EQ(p.closure->model(), "maron-pierce");
  EXPECT_EQ(p.closure->critical_concentration(), 0.77);
  // regularised at c_max (0.6 by default) so that Newton iterates past it stay finite
  EXPECT_EQ(p.max_concentration, 0.6);
  ASSERT_TRUE(p.closure->regularization().has_value());
  EXPECT_EQ(p.closure->regularization()->c_cap, 0.6);
  EXPECT_NEAR(p.closure->relative_viscosity(0.5), std::pow(1 - 0.5 / 0.77, -2), 1e-12);
  EXPECT_EQ(p.proppant_diameter, 6e-4);
  EXPECT_EQ(p.output_times.size(), 4u);
  EXPECT_EQ(p.cells, 60);
  EXPECT_EQ(p.rtol, 1e-6);
  EXPECT_EQ(p.atol, 1e-10);
  EXPECT_EQ(s.name, "issue");
}

// Each bad scene names its key (and the file); the value and allowed range are in the text.
TEST(Frac1dScene, ErrorsNameTheKey) {
  struct Bad {
    const char* from;
    const char* to;
    const char* key;
  };
  const Bad cases[] = {
      {"height: 20.0", "height: -20.0", "fracture.height"},
      {"height: 20.0", "hieght: 20.0", "fracture.hieght"},  // unknown keys are errors
      {"concentration: 0.5}", "concentration: 0.65}", "injection.schedule[1].concentration"},
      {"until: 500.0", "until: 40.0", "injection.schedule[1].until"},
      {"model: maron-pierce", "model: maron-pearce", "fluid.closure.model"},
      {"bridging_factor: 3.0}", "bridging_factor: 3.0, max_concentration: 0.8}",
       "proppant.max_concentration"},  // above c* = 0.77
      {"times: [10, 50, 100, 500]", "times: [10, 600]", "output.times[1]"},
      {"cells: 60", "cells: 2", "solver.cells"},
      {"rate: 0.02 ", "rate: 0.0 ", "injection.rate"},
      {"closure: {model: maron-pierce, c_star: 0.77}", "closure: {file: no-such-closure.yaml}",
       "fluid.closure.file"},
  };
  for (const Bad& bad : cases) {
    const auto e = error_of(replace(issue_scene, bad.from, bad.to));
    EXPECT_EQ(e.key(), bad.key) << bad.to;
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_NE(std::string(e.what()).find(bad.key), std::string::npos) << e.what();
  }
  const auto e = error_of(replace(issue_scene, "height: 20.0", "height: -20.0"));
  EXPECT_EQ(e.value(), "-20.0");
  const auto c = error_of(replace(issue_scene, "concentration: 0.5}", "concentration: 0.65}"));
  EXPECT_NE(std::string(c.what()).find("max_concentration"), std::string::npos) << c.what();
}

// A closure file, relative to the scene: the law comes from the closure library's loader.
TEST(Frac1dScene, ClosureFile) {
  TempDir dir;
  {
    std::ofstream(dir / "kd-closure.yaml")
        << "model: krieger-dougherty\nparameters: {c_star: 0.67, A: 2}\ndimension: 2D\n"
           "mu0: {value: 1.0, units: Pa s}\n";
    std::ofstream(dir / "scene.yaml")
        << replace(issue_scene, "closure: {model: maron-pierce, c_star: 0.77}",
                   "closure: {file: kd-closure.yaml}");
  }
  const Scene s = read_scene_file(dir / "scene.yaml");
  EXPECT_EQ(s.params.closure->model(), "krieger-dougherty");
  EXPECT_NEAR(s.params.closure->relative_viscosity(0.3), std::pow(1 - 0.3 / 0.67, -1.34), 1e-12);
  EXPECT_NE(s.closure_source.find("kd-closure.yaml"), std::string::npos);
}

// The laws other codes use, by scene key, with their published defaults and their own keys.
TEST(Frac1dScene, LawsOfOtherCodes) {
  const Scene boyer = read_scene_text(
      replace(issue_scene, "closure: {model: maron-pierce, c_star: 0.77}",
              "closure: {model: boyer, mu2: 0.8}"),
      "boyer.yaml");
  EXPECT_EQ(boyer.params.closure->model(), "boyer");
  EXPECT_EQ(boyer.params.closure->critical_concentration(), 0.585);
  EXPECT_NEAR(boyer.params.closure->relative_viscosity(0.3),
              suspension::closure::make("boyer", {{"mu2", 0.8}})->relative_viscosity(0.3), 1e-15);
  EXPECT_NE(boyer.closure_source.find("mu2=0.8"), std::string::npos) << boyer.closure_source;
  const Scene thomas = read_scene_text(
      replace(issue_scene, "closure: {model: maron-pierce, c_star: 0.77}", "closure: {model: thomas}"),
      "thomas.yaml");
  EXPECT_NEAR(thomas.params.closure->relative_viscosity(0.3), 3.0516450619143556, 1e-13);
  const Scene zarraga = read_scene_text(
      replace(issue_scene, "closure: {model: maron-pierce, c_star: 0.77}", "closure: {model: zarraga}"),
      "zarraga.yaml");
  EXPECT_EQ(zarraga.params.closure->critical_concentration(), 0.62);
  EXPECT_EQ(suspension::frac1d::default_c_star("maron-pierce"), 0.77);
  // boyer has no A: an unknown key such as its typo is still an error.
  EXPECT_THROW(read_scene_text(replace(issue_scene, "closure: {model: maron-pierce, c_star: 0.77}",
                                       "closure: {model: boyer, mu3: 0.8}"),
                               "bad.yaml"),
               suspension::InputError);
}

// SceneRun the issue's scene and write the result: the datasets the issue names, with units, the
// scene as attributes, the solver statistics; written atomically (no temporary left).
TEST(Frac1dScene, ResultFile) {
  TempDir dir;
  SceneRun one{read_scene_text(issue_scene, "issue.yaml"), {}};
  one.result = run(one.scene.params);
  ASSERT_EQ(one.result.status, Status::completed) << one.result.message;
  const fs::path out = dir / "issue.h5";
  write_result_file(out, {one});
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);  // only the result: the temporary was renamed

  auto f = suspension::h5::File::open_read(out);
  for (const char* name : {"time", "length", "inlet_width", "inlet_net_pressure",
                           "proppant_front", "fracture_volume", "leaked_volume"}) {
    const std::string path = std::string("/history/") + name;
    ASSERT_TRUE(f.exists(path)) << path;
    EXPECT_EQ(f.read_doubles(path).size(), one.result.history.time.size());
    EXPECT_TRUE(f.has_attribute(path, "units")) << path;
  }
  EXPECT_EQ(f.attribute_string("/history/length", "units"), "m");
  EXPECT_EQ(f.attribute_string("/history/inlet_net_pressure", "units"), "Pa");
  EXPECT_EQ(f.read_doubles("/history/length").back(), one.result.history.length.back());
  ASSERT_EQ(f.list("/profiles").size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const std::string g = "/profiles/" + std::to_string(k);
    // Front tracking: the pad zone's cells until the slurry's zone is born at 50 s, then all
    // 60 (profiles at 10, 50, 100, 500 s).
    const std::size_t cells = f.read_doubles(g + "/x").size();
    EXPECT_EQ(cells == 60u, k >= 2) << cells;
    EXPECT_EQ(f.read_doubles(g + "/width").size(), cells);
    EXPECT_EQ(f.read_doubles(g + "/concentration").size(), cells);
    EXPECT_TRUE(f.exists(g + "/net_pressure"));
  }
  EXPECT_EQ(f.attribute_double("/profiles/3", "time"), 500.0);
  EXPECT_EQ(f.attribute_double("/scene", "fracture.height"), 20.0);
  EXPECT_EQ(f.attribute_string("/scene", "fracture.height.units"), "m");
  EXPECT_EQ(f.attribute_double("/scene", "fluid.viscosity"), 0.1);
  EXPECT_NE(f.read_string("/scene/yaml").find("maron-pierce"), std::string::npos);
  EXPECT_EQ(f.attribute_int("/solver", "steps"), one.result.statistics.steps);
  EXPECT_GT(f.attribute_int("/solver", "jacobian_evaluations"), 0);
  EXPECT_EQ(f.attribute_string("/solver", "status"), "completed");
  EXPECT_TRUE(f.has_attribute("/", "commit"));
}

// Several runs go to /runs/<name>/ of one file (the default scene's comparison).
TEST(Frac1dScene, SeveralRuns) {
  TempDir dir;
  std::vector<SceneRun> runs;
  for (const char* model : {"einstein", "maron-pierce"}) {
    std::string text = replace(issue_scene, "model: maron-pierce", std::string("model: ") + model);
    text = replace(text, "until: 500.0", "until: 60.0");
    text = replace(text, "times: [10, 50, 100, 500]", "times: [60]");
    SceneRun r{read_scene_text(text, std::string(model) + ".yaml"), {}};
    r.result = run(r.scene.params);
    runs.push_back(std::move(r));
  }
  write_result_file(dir / "two.h5", runs);
  auto f = suspension::h5::File::open_read(dir / "two.h5");
  EXPECT_TRUE(f.exists("/runs/einstein/history/length"));
  EXPECT_TRUE(f.exists("/runs/maron-pierce/profiles/0/width"));
  const std::string table = summary_table(runs);
  EXPECT_NE(table.find("einstein"), std::string::npos);
  EXPECT_NE(table.find("maron-pierce"), std::string::npos);
}

// Issue 12: the run records how much of its proppant lay above the closure's valid range.
// A closure file stating valid_range [0, 0.45] under the issue's scene (slurry at c = 0.5, no
// leak-off, so every zone keeps its c exactly): from the slurry's birth on all the proppant in
// the fracture is above 0.45 (fraction 1, to round-off), in the result, the HDF5 file (dataset
// with units, attributes with the bound) and the summary table. With valid_range [0, 0.6] none
// is (exactly 0). A law by name holds on [0, c*): the bound is c* = 0.77.
TEST(Frac1dScene, ProppantAboveTheClosuresValidRange) {
  TempDir dir;
  const auto scene_with_range = [&](const std::string& range) {
    std::ofstream(dir / "mp-closure.yaml")
        << "model: maron-pierce\nparameters: {c_star: 0.77}\ndimension: 2D\n"
           "valid_range: " << range << "\nmu0: {value: 1.0, units: Pa s}\n";
    std::ofstream(dir / "scene.yaml")
        << replace(issue_scene, "closure: {model: maron-pierce, c_star: 0.77}",
                   "closure: {file: mp-closure.yaml}");
    return read_scene_file(dir / "scene.yaml");
  };
  SceneRun above{scene_with_range("[0.0, 0.45]"), {}};
  above.result = run(above.scene.params);
  const Result& r = above.result;
  ASSERT_EQ(r.status, Status::completed) << r.message;
  EXPECT_EQ(r.closure_valid_max, 0.45);
  EXPECT_NEAR(r.max_fraction_above_valid_range, 1.0, 1e-12);
  EXPECT_GT(r.time_of_max_fraction_above_valid_range, 50.0);  // the slurry is born at 50 s
  EXPECT_LT(r.time_of_max_fraction_above_valid_range, 50.1);
  const History& h = r.history;
  ASSERT_EQ(h.proppant_above_valid_range.size(), h.time.size());
  EXPECT_GT(h.fracture_proppant.back(), 0.0);
  EXPECT_NEAR(h.proppant_above_valid_range.back(), h.fracture_proppant.back(),
              1e-12 * h.fracture_proppant.back());
  const fs::path out = dir / "above.h5";
  write_result_file(out, {above});
  auto f = suspension::h5::File::open_read(out);
  const std::string path = "/history/proppant_above_valid_range";
  ASSERT_TRUE(f.exists(path));
  EXPECT_EQ(f.read_doubles(path).back(), h.proppant_above_valid_range.back());
  EXPECT_EQ(f.attribute_string(path, "units"), "m^3");
  EXPECT_EQ(f.attribute_double(path, "closure_valid_max"), 0.45);
  EXPECT_TRUE(f.has_attribute(path, "meaning"));
  EXPECT_EQ(f.attribute_double("/solver", "max_fraction_above_valid_range"),
            r.max_fraction_above_valid_range);
  EXPECT_EQ(f.attribute_string("/solver", "time_of_max_fraction_above_valid_range.units"), "s");
  EXPECT_NE(summary_table({above}).find("c>valid %"), std::string::npos);

  const Result inside = run(scene_with_range("[0.0, 0.6]").params);
  ASSERT_EQ(inside.status, Status::completed) << inside.message;
  EXPECT_EQ(inside.closure_valid_max, 0.6);
  EXPECT_EQ(inside.max_fraction_above_valid_range, 0.0);
  for (double m : inside.history.proppant_above_valid_range) EXPECT_EQ(m, 0.0);

  const Scene by_name = read_scene_text(issue_scene, "issue.yaml");
  ASSERT_TRUE(by_name.params.closure_valid_range.has_value());
  EXPECT_EQ(by_name.params.closure_valid_range->hi, 0.77);
}
