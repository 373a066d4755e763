// Tests that assert simulated physics (issue 12): short PD runs through the channel
// driver (`suspension run`'s code path), checked against what the physics says, each with
// its tolerance and why. Label: slow, no-sanitize (tens of seconds of Release CPU).
#include <suspension/channel/run.hpp>
#include <suspension/common/hdf5.hpp>
#include <suspension/pd/register.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <filesystem>
#include <string>

using namespace suspension;

namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("suspension_pd_physics_" + std::to_string(::getpid()) + "_" + name);
}

// Runs a PD scene to the end and returns the result file's path.
std::filesystem::path run(const std::string& scene, const std::string& name) {
  pd::register_method();
  const auto out = temp_file(name + ".h5");
  channel::RunControl control;
  control.output = out;
  control.force = true;
  const auto outcome = channel::run_scene(scene, name + ".yaml", control);
  EXPECT_EQ(outcome.status, channel::RunStatus::finished) << outcome.message;
  return out;
}

}  // namespace

// "What c means": a single disc in a wide channel. The fluid is kept off by the outer
// ring at R_r = R + ring_offset a and its first layer sits about a outside the ring (the
// equilibrium distance of (6)), so the Gibbs dividing radius must lie between the ring
// and one a beyond it, for the paper's ring (offset 0) and for the surface-at-R
// convention (offset -0.5); and the two must differ by the offset (the fluid sees the
// ring, not R) to within 0.15 a (the two runs' errors, ~0.02 a each, plus the change of
// the ring's curvature and member count, measured 0.0x a).
// Measured (N = 4900, one disc, 3000 steps): see the README of src/channel.
TEST(PdPhysics, HydrodynamicRadiusOfASingleDiscLiesWithinOneSpacingOfTheRing) {
  double radius[2] = {0, 0}, ring[2] = {0, 0};
  const double offsets[2] = {0.0, -0.5};
  for (int k = 0; k < 2; ++k) {
    const std::string scene = "method: pd\nfluid_particles: 4900\nconcentration: 0.008\nsteps: 10000\nseed: 2\n"
                              "threads: 1\nplots: false\ncheckpoint_interval: 1e9\nring_offset: " +
                              std::to_string(offsets[k]) + "\n";
    const auto path = run(scene, "single-disc-" + std::to_string(k));
    auto f = h5::File::open_read(path);
    ASSERT_EQ(f.attribute_int("/parameters/pd", "discs"), 1);
    const double a = f.attribute_double("/parameters/pd", "distance");
    ring[k] = f.attribute_double("/parameters/pd", "ring_radius") / a;
    EXPECT_NEAR(ring[k], f.attribute_double("/parameters/pd", "radius") / a + offsets[k], 1e-12);
    radius[k] = f.read_scalar("/result/hydrodynamic_radius");
    const double se = f.read_scalar("/result/hydrodynamic_radius_stderr");
    EXPECT_GT(radius[k], ring[k]) << "offset " << offsets[k];
    EXPECT_LT(radius[k], ring[k] + 1.0) << "offset " << offsets[k];
    std::printf("ring_offset %.1f: R_r = %.3f a, R_h = %.3f +- %.3f a\n", offsets[k], ring[k], radius[k], se);
    EXPECT_TRUE(std::isfinite(se));
    EXPECT_LT(se, 0.1);  // a single disc, 15 measurements: well below the (R_r, R_r + a) band
    // c_eff = N_p pi R_h^2 / L^2 in the file, consistent with R_h.
    const double length = f.attribute_double("/parameters/channel", "length") / a;
    EXPECT_NEAR(f.read_scalar("/result/effective_concentration"),
                std::numbers::pi * radius[k] * radius[k] / (length * length), 1e-12);
    std::filesystem::remove(path);
  }
  EXPECT_NEAR(radius[0] - radius[1], 0.5, 0.15);
}
