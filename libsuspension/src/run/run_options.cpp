// The driver's scene keys (run.hpp), described once: the reading here, the
// /parameters/driver attributes (result_file.cpp) and the README table ("Scene keys of the
// driver", generated: tests/channel/test_parameter_tables.cpp) come from
// run_option_parameters(). Every other key belongs to the method's factory; finish() after
// both rejects the unknown ones.
#include <suspension/run/run.hpp>
#include <suspension/engine/simulation.hpp>
#include <suspension/engine/scene_keys.hpp>

#include <limits>

namespace suspension::channel {

namespace {
std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "(no method registered)" : text;
}
}  // namespace

const std::vector<engine::Parameter<RunOptions>>& run_option_parameters() {
  using O = RunOptions;
  using namespace engine;
  constexpr auto max_int = std::numeric_limits<std::int64_t>::max();
  static const std::vector<Parameter<O>> table = {
      text<O, &O::method>("method", "method", {}, "the method of the run: particle dynamics (src/methods/pd) or SPH (src/methods/sph)")
          .with_choices_of(&registered_methods)
          .with_default_text("required")
          .with_allowed_text("one of the registered methods (pd, sph)"),
      integer<O, &O::steps>("steps", "steps", 0, max_int,
                            "total integrator steps, the paper's s_max; with `target_error` the maximum "
                            "(the attribute: the last step, larger when a campaign continued the run)")
          .with_units("steps")
          .with_allowed_text("integer >= 0"),
      integer<O, &O::seed>("seed", "seed", 0, max_int, "initial conditions (placement, random velocities)")
          .with_allowed_text("integer >= 0"),
      integer<O, &O::threads>("threads", "threads", 0, 4096,
                              "OpenMP threads (0: all cores); the series is bit-identical for equal counts "
                              "(the attribute: the count used, after `-t`)")
          .with_units("OpenMP threads"),
      number<O, &O::target_error>("target_error", "target_error", "1 (relative standard error of mu_s; 0 = off)",
                                  yaml::Range{0.0, 1.0, false, true},
                                  "stop when stderr(mu_s)/mu_s <= this (the **relative** standard error)"),
      integer<O, &O::min_steps>("min_steps", "min_steps", 0, max_int, "the adaptive stop never acts before this step")
          .with_units("steps")
          .with_allowed_text("integer >= 0"),
      integer<O, &O::sample_interval>("sample_interval", "sample_interval", 1, 1'000'000'000,
                                      "steps between samples of the series (and of the profile, unless `profile_interval` is given)")
          .with_units("steps"),
      integer<O, &O::profile_interval>("profile_interval", "profile_interval", 0, 1'000'000'000,
                                       "steps between samples of the velocity and temperature profile: its noise is the "
                                       "bins' fast thermal noise, which a denser profile averages away, while the series "
                                       "(v_av, tau_int >= the flux-mode floor) needs no dense sampling (src/run/README.md)")
          .with_units("steps (0 = sample_interval)")
          .with_default_text("0 (= `sample_interval`)")
          .with_allowed_text("integer >= 0"),
      integer<O, &O::profile_bins>("profile_bins", "profile_bins", 3, 100'000,
                                   "bins of the profile across the channel, y in [0, L]")
          .with_units("bins"),
      number<O, &O::profile_fit_margin>("profile_fit_margin", "profile_fit_margin", "1 (fraction of L at each wall)",
                                        yaml::closed(0.0, 0.45),
                                        "bins within this of a wall are left out of the curvature fit"),
      number<O, &O::checkpoint_interval>("checkpoint_interval", "checkpoint_interval", "s (wall clock)",
                                         yaml::positive(), "wall seconds between periodic checkpoints"),
      integer<O, &O::snapshot_interval>("snapshots.interval", "snapshot_interval", 1, max_int,
                                        "H5MD frames every this many steps (the attribute: 0 without snapshots)")
          .with_units("steps (0 = no snapshots)")
          .with_default_text("off; 1000 when `snapshots` is given")
          .with_allowed_text("integer >= 1"),
      text<O, &O::snapshot_file>("snapshots.file", "snapshot_file", {},
                                 "the H5MD file; a relative path is relative to the result file's folder")
          .with_default_text("`RESULT.h5md`"),
      text<O, &O::output>("output", "", {}, "the result file (`-o` overrides)").with_default_text("`SCENE.h5` (cwd)"),
      flag<O, &O::plots>("plots", "", "PNGs next to the result at the end"),
  };
  return table;
}

RunOptions read_run_options(yaml::Reader& scene) {
  RunOptions o;
  if (!scene.has("method")) scene.fail("method", "(missing)", join(registered_methods()), "is required");
  if (scene.has("snapshots")) o.snapshot_interval = 1000;  // the default once the map is given
  engine::read_parameters(scene, run_option_parameters(), o);
  return o;
}

RunScene read_run_scene(const std::string& text, const std::string& file) {
  auto reader = yaml::Reader::load_string(text, file);
  RunScene scene;
  scene.file = file;
  scene.text = text;
  scene.options = read_run_options(reader);
  CommonOptions common;
  common.seed = scene.options.seed;
  common.threads = scene.options.threads;
  scene.method = read_method_parameters(scene.options.method, reader, common);
  reader.finish();  // unknown keys: errors, after both the driver and the method have read theirs
  return scene;
}

}  // namespace suspension::channel
