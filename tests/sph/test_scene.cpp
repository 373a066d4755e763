// `method: sph` through the channel registry and run driver: the scene keys and their
// errors, a run that finishes with a result file holding the SPH parameters, and a run
// stopped mid-way and resumed whose series equals the uninterrupted run's bit for bit.
#include <suspension/run/run.hpp>
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/sph/register.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace suspension;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "suspension-sph-scene-tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// A small SPH channel: 20 x 20 fluid particles, pure fluid, slow drive.
const std::string small_scene =
    "method: sph\n"
    "fluid_particles: 400\n"
    "body_force: 3.0e-6\n"
    "steps: 400\n"
    "sample_interval: 10\n"
    "profile_bins: 10\n"
    "threads: 1\n"
    "seed: 4\n"
    "plots: false\n"
    "checkpoint_interval: 1e9\n";

std::string expect_input_error(const std::string& extra, const std::string& key) {
  sph::register_method();
  const bool sized = extra.find("fluid_particles") != std::string::npos;
  auto scene = yaml::Reader::load_string(std::string("method: sph\n") + (sized ? "" : "fluid_particles: 400\n") + extra,
                                         "bad.yaml");
  channel::CommonOptions options;
  try {
    scene.accept("method");
    auto sim = channel::make_simulation("sph", scene, options);
    scene.finish();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << extra;
  return "";
}

// Runs `scene` uninterrupted into `whole` (overwriting it); asserts that it finished.
void run_to_the_end(const std::string& scene, const std::string& name, const std::filesystem::path& whole) {
  channel::RunControl control;
  control.force = true;
  control.output = whole;
  const auto done = channel::run_scene(scene, name, control);
  ASSERT_EQ(done.status, channel::RunStatus::finished) << done.message;
}

// Run `scene` again into `parts`, stopped at the stop_poll-th poll and resumed to the end:
// its /series/v_av must equal that of the uninterrupted run in `whole`, bit for bit.
void expect_stopped_and_resumed_equal(const std::string& scene, const std::string& name,
                                      const std::filesystem::path& whole, const std::filesystem::path& parts,
                                      int stop_poll, std::int64_t steps) {
  int polls = 0;
  channel::RunControl stopping;
  stopping.force = true;
  stopping.output = parts;
  stopping.stop_requested = [&polls, stop_poll] { return ++polls == stop_poll; };
  const auto stopped = channel::run_scene(scene, name, stopping);
  ASSERT_EQ(stopped.status, channel::RunStatus::stopped) << stopped.message;
  ASSERT_LT(stopped.steps, steps);
  channel::RunControl resuming;
  const auto resumed = channel::resume_run(parts, resuming);
  ASSERT_EQ(resumed.status, channel::RunStatus::finished) << resumed.message;
  const auto a = h5::File::open_read(whole), b = h5::File::open_read(parts);
  const auto va = a.read_doubles("/series/v_av"), vb = b.read_doubles("/series/v_av");
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) ASSERT_EQ(va[i], vb[i]) << "sample " << i;
}

}  // namespace

TEST(SphScene, BadKeysNameTheKeyAndTheRange) {
  expect_input_error("concentration: 0.9\n", "concentration");
  const auto ring = expect_input_error("fluid_particles: 10000\nconcentration: 0.1\nring_offset: -3.5\n", "ring_offset");
  EXPECT_NE(ring.find("(-3, 2]"), std::string::npos) << ring;  // R = 5 a (a0 = a in SPH)
  expect_input_error("placement: dense\n", "placement");
  expect_input_error("walls:\n  velocity: sideways\n", "walls.velocity");
  const auto solid = expect_input_error("solid_boundary: noslip\n", "solid_boundary");
  EXPECT_NE(solid.find("noslip"), std::string::npos) << solid;
  EXPECT_NE(solid.find("no-slip"), std::string::npos) << solid;  // the allowed values are named
  EXPECT_NE(solid.find("paper"), std::string::npos) << solid;
  const auto start = expect_input_error("fluid_start: melted\n", "fluid_start");
  EXPECT_NE(start.find("lattice"), std::string::npos) << start;  // the allowed values are named
  EXPECT_NE(start.find("random"), std::string::npos) << start;
  // The random start is for the pure fluid only.
  const auto start_c = expect_input_error("fluid_particles: 10000\nconcentration: 0.1\nfluid_start: random\n",
                                          "fluid_start");
  EXPECT_NE(start_c.find("concentration 0"), std::string::npos) << start_c;
  expect_input_error("equilibration:\n  compression: 0.2\n", "equilibration.compression");
  expect_input_error("core:\n  cutoff: -1\n", "core.cutoff");
  // (6) between rings and fluid: 1 (repulsive branch) or a spline cut-off in (1.12, cutoff].
  const auto spline = expect_input_error("disc_fluid:\n  cutoff: 1.05\n", "disc_fluid.cutoff");
  EXPECT_NE(spline.find("(1.12, cutoff]"), std::string::npos) << spline;
  expect_input_error("disc_fluid:\n  cutoff: 3.0\n", "disc_fluid.cutoff");  // beyond the kernel's 2.5 a
  // An SPH scene builds no thermostat: the PD key is unknown here.
  expect_input_error("thermostat:\n  strip_width: 5\n", "thermostat");
  // Too few particles for three interaction ranges across the channel.
  const auto text = expect_input_error("fluid_particles: 100\ncutoff: 4.0\n", "fluid_particles");
  EXPECT_NE(text.find("narrower than 3 interaction ranges"), std::string::npos) << text;
}

TEST(SphScene, RunFinishesAndResumesBitForBit) {
  sph::register_method();
  const auto whole = scratch("whole.h5"), parts = scratch("parts.h5");
  ASSERT_NO_FATAL_FAILURE(run_to_the_end(small_scene, "small.yaml", whole));
  {
    const auto f = h5::File::open_read(whole);
    EXPECT_EQ(f.attribute_string("/parameters/sph", "method"), "sph");
    EXPECT_GT(f.attribute_double("/parameters/sph", "kinematic_viscosity"), 0.0);
    EXPECT_TRUE(f.exists("/result/viscosity"));
    EXPECT_GT(f.attribute_int("/parameters/sph", "equilibration_steps"), 0);
  }
  ASSERT_NO_FATAL_FAILURE(expect_stopped_and_resumed_equal(small_scene, "small.yaml", whole, parts, 17, 400));
  EXPECT_EQ(h5::File::open_read(whole).read_scalar("/result/viscosity"),
            h5::File::open_read(parts).read_scalar("/result/viscosity"));
}

TEST(SphScene, NoSlipSuspensionRunResumesBitForBit) {
  // solid_boundary: no-slip with discs (c = 0.1, N = 50^2, R = 2.5 a): the boundary
  // pressure uses the discs' accelerations of the previous force evaluation, which the
  // checkpoint must carry; a stopped and resumed run equals the uninterrupted one bit for bit.
  sph::register_method();
  const std::string scene = "method: sph\n"
                            "fluid_particles: 2500\n"
                            "concentration: 0.1\n"
                            "solid_boundary: no-slip\n"
                            "body_force: 1.0e-5\n"
                            "steps: 300\n"
                            "sample_interval: 10\n"
                            "profile_bins: 10\n"
                            "threads: 1\n"
                            "seed: 4\n"
                            "plots: false\n"
                            "checkpoint_interval: 1e9\n";
  const auto whole = scratch("noslip-whole.h5"), parts = scratch("noslip-parts.h5");
  ASSERT_NO_FATAL_FAILURE(run_to_the_end(scene, "noslip.yaml", whole));
  {
    const auto f = h5::File::open_read(whole);
    EXPECT_EQ(f.attribute_string("/parameters/sph", "solid_boundary"), "no-slip");
  }
  ASSERT_NO_FATAL_FAILURE(expect_stopped_and_resumed_equal(scene, "noslip.yaml", whole, parts, 13, 300));
}

TEST(SphScene, FixedDiscRunRecordsItsDragAndResumesBitForBit) {
  // fixed_discs: true (src/methods/sph/fixed_discs.hpp): one disc held at the centre (N = 40^2,
  // R/L = 0.1, lattice placement), no-slip. The result file carries the drag record with
  // units (4 blocks of 100 steps and an open block of 50); a stopped and resumed run gives
  // the same series and the same record, bit for bit (the open block's sums are in the checkpoint).
  sph::register_method();
  const std::string scene = "method: sph\n"
                            "fluid_particles: 1600\n"
                            "radius_over_length: 0.1\n"
                            "concentration: 0.031415926535897934\n"
                            "placement: lattice\n"
                            "solid_boundary: no-slip\n"
                            "fixed_discs: true\n"
                            "steps: 450\n"
                            "sample_interval: 10\n"
                            "profile_bins: 10\n"
                            "threads: 1\n"
                            "seed: 4\n"
                            "plots: false\n"
                            "checkpoint_interval: 1e9\n";
  const auto whole = scratch("fixed-whole.h5"), parts = scratch("fixed-parts.h5");
  ASSERT_NO_FATAL_FAILURE(run_to_the_end(scene, "fixed.yaml", whole));
  const std::string g = "/checkpoint/simulation/fixed_discs";
  {
    const auto f = h5::File::open_read(whole);
    EXPECT_EQ(f.attribute_int("/parameters/sph", "fixed_discs"), 1);
    EXPECT_EQ(f.read_doubles(g + "/force_x").size(), 4u);
    EXPECT_EQ(f.attribute_int(g, "steps_in_open_block"), 50);
    EXPECT_EQ(f.attribute_int(g, "recorded_steps"), 450);
    EXPECT_NE(f.attribute_string(g + "/force_x", "units").find("force per unit length"), std::string::npos);
    EXPECT_GT(f.attribute_double(g, "second_half_mean_force_x"), 0.0);  // the flow drags the disc along +x
  }
  ASSERT_NO_FATAL_FAILURE(expect_stopped_and_resumed_equal(scene, "fixed.yaml", whole, parts, 13, 450));
  const auto a = h5::File::open_read(whole), b = h5::File::open_read(parts);
  for (const char* name : {"/force_x", "/force_y", "/torque", "/open_block_sums", "/time"}) {
    EXPECT_EQ(a.read_doubles(g + name), b.read_doubles(g + name)) << name;
  }
}
