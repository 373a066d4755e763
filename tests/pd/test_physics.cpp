// Tests that assert simulated physics (issue 12): short PD runs through the channel
// driver (`suspension run`'s code path), checked against what the physics says, each with
// its tolerance and why. Label: slow, no-sanitize (tens of seconds of Release CPU).
#include <suspension/run/run.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/methods/pd/register.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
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
// Measured (N = 4900, one disc, 3000 steps): see the README of src/run.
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

// Eq. (5) against the curvature of the profile (issue 12). Eq. (5) assumes the Poiseuille
// parabola vanishes exactly at the wall planes y = 0 and y = L; the curvature estimate
// -rho g / (2 c2) does not care where it vanishes. If the fluid's no-slip planes lie at
// y = delta and L - delta (delta < 0: slip, the parabola extrapolates to zero outside the
// channel), the mean of the parabola over the channel is rho g L^2 (1 - 6 delta/L +
// 6 delta^2/L^2) / (12 mu), so mu_eq5 / mu_profile = 1 / (1 - 6 delta/L + 6 delta^2/L^2).
// Measured (pure fluid, seed 7): N = 2500, 1.2e5 steps: delta = -0.018 (-0.015 a),
// mu_eq5 = 1.2805 +- 0.0069, mu_profile = 1.2844 +- 0.0042, the parabola's channel mean
// gives 1.2820; N = 4900, 1e5 steps: delta = -0.157 (-0.18 a: slip), mu_eq5 = 0.9839 +-
// 0.0078, mu_profile = 0.9957 +- 0.0052 (1.2% apart), the parabola's channel mean gives
// 0.9800 (0.4% from eq. 5). So the two estimates differ by the wall position of the
// no-slip planes, and the bulk parabola, extended into the margin bins left out of its fit,
// carries the channel's whole flow. In this test's own window (9e4 steps) the two estimates
// came out 2.1% apart (1.2686 +- 0.0060 against 1.2950 +- 0.0049, 3.4 sigma), delta =
// -0.154 a, factor 0.9814, the parabola's mean 1.2710: the explained relation holds where
// the naive one (mu_eq5 = mu_profile) fails; delta itself is noisy (from the fitted c0, c1,
// c2), so only the explained relation is asserted. Asserted here at N = 2500 (9e4 steps, ~25 s):
//  * mu_eq5 = rho g L^2 / (12 <u_fit>_[0, L]) within 3 stderr(mu_eq5) (the two share every
//    particle of the window; their difference comes only from the margin bins, so the
//    window's error bounds it from above);
//  * |delta| < a/2: the no-slip planes lie within half a spacing of the wall planes (the
//    walls' surface sits half a lattice spacing from their first row by construction);
//  * the ratio mu_eq5 / mu_profile equals the wall-position factor within the combined
//    errors (3 sigma).
// The pure fluid at N = 2500, 9e4 steps, the default body force: run once, shared by the
// two tests below (removed at exit).
const std::filesystem::path& pure_fluid_2500() {
  static const std::filesystem::path path = [] {
    const std::string scene = "method: pd\nfluid_particles: 2500\nconcentration: 0\nsteps: 90000\nseed: 7\n"
                              "threads: 1\nplots: false\ncheckpoint_interval: 1e9\n";
    auto p = run(scene, "mu0-profile");
    std::atexit([] { std::filesystem::remove(temp_file("mu0-profile.h5")); });
    return p;
  }();
  return path;
}

TEST(PdPhysics, EquationFiveAgainstTheProfileCurvatureDifferOnlyByTheWallPosition) {
  const auto& path = pure_fluid_2500();
  auto f = h5::File::open_read(path);
  const double mu5 = f.read_scalar("/result/viscosity"), se5 = f.read_scalar("/result/viscosity_stderr");
  const double mup = f.read_scalar("/result/viscosity_profile"), sep = f.read_scalar("/result/viscosity_profile_stderr");
  // The fitted parabola c0 + c1 y + c2 y^2 from its values at three bin centres.
  const auto y = f.read_doubles("/profile/y"), fit = f.read_doubles("/profile/vx_fit");
  ASSERT_GE(y.size(), 3u);
  const std::size_t i0 = 0, i1 = y.size() / 2, i2 = y.size() - 1;
  const double d01 = (fit[i1] - fit[i0]) / (y[i1] - y[i0]), d12 = (fit[i2] - fit[i1]) / (y[i2] - y[i1]);
  double c[3];
  c[2] = (d12 - d01) / (y[i2] - y[i0]);
  c[1] = d01 - c[2] * (y[i0] + y[i1]);
  c[0] = fit[i0] - c[1] * y[i0] - c[2] * y[i0] * y[i0];
  const double length = f.attribute_double("/parameters/channel", "length");
  const double rho_g = f.attribute_double("/parameters/channel", "density") * f.attribute_double("/parameters/channel", "body_force");
  const double a = f.attribute_double("/parameters/pd", "distance");
  // Mean of the fitted parabola over the channel, and its zeros.
  const double mean_u = c[0] + c[1] * length / 2 + c[2] * length * length / 3;
  const double predicted = rho_g * length * length / (12 * mean_u);
  const double width = std::sqrt(c[1] * c[1] - 4 * c[0] * c[2]) / std::abs(c[2]);
  const double delta = 0.5 * (length - width);
  const double factor = 1 / (1 - 6 * delta / length + 6 * delta * delta / (length * length));
  std::printf("mu_eq5 = %.4f +- %.4f, mu_profile = %.4f +- %.4f, parabola mean -> %.4f, delta = %.3f a, factor %.4f\n",
              mu5, se5, mup, sep, predicted, delta / a, factor);
  EXPECT_TRUE(f.attribute_int("/result", "steady_state_reliable"));
  EXPECT_NEAR(mu5, predicted, 3 * se5);
  EXPECT_LT(std::abs(delta), 0.5 * a);
  EXPECT_NEAR(mu5 / mup, factor, 3 * std::hypot(se5 / mu5, sep / mup));
  // The driver's own slip length (Navier b = v/|v'| at the walls, mean of the two) is the
  // same wall position: b = -delta + delta^2/L for a symmetric parabola, and eq. (5) is the
  // curvature's viscosity over (1 + 6 b / L).
  const double b = f.read_scalar("/result/slip_length"), se_b = f.read_scalar("/result/slip_length_stderr");
  std::printf("slip length b = %.4f +- %.4f (%.3f a)\n", b, se_b, b / a);
  EXPECT_TRUE(std::isfinite(se_b) && se_b > 0);
  EXPECT_NEAR(b, -delta + delta * delta / length, 0.02 * a);  // asymmetry of the two walls' b only
  EXPECT_NEAR(mu5 / mup, 1 / (1 + 6 * b / length), 3 * std::hypot(se5 / mu5, sep / mup));
}

// The resolution scaling (8): mu_1 = sqrt(N0/N1) mu_0 for the same fluid at two N.
// (8) keeps L, rho, the sound speed and, with g_1 = (N0/N1) g_0, Re; but then the shear
// rate in the particles' own time t* = sqrt(m a / f) (~ N^-1/2) scales as 1/N, and the PD
// fluid is not Newtonian at the paper's rates: measured (tables/README.md, "Session 8"),
// with g scaled by (8) the fluid heats to T/T0 = 1.77, 1.19, 1.035 at N = 900, 2500, 1e4
// and mu_profile sqrt(N/2500) = 1.231, 1.299, 1.358; eq. (5) adds the wall-position factor
// above (b from -0.7 a to +2.7 a as the rate grows). At the same physical g (the same
// particle-level shear rate: gamma t* ~ g at fixed L, rho, v_s) the bulk viscosity follows
// (8): mu_profile sqrt(N/2500) = 1.338, 1.340, 1.348 at N = 900, 2500, 1e4 at the 1e4 run's
// g. So the test compares mu_profile (the curvature: free of the wall position) at one
// physical g, the 2500 run's: N = 900 with body_force x 900/2500 (the key is g at N0,
// scaled by N0/N) against the N = 2500 run above (~25 s of CPU each; at equal physical g
// the CPU for a given error does not depend on N).
// Tolerance: the runs' own errors of mu_profile (block means of 50 samples, shorter than
// tau_int of the flux modes) understate the scatter between realizations. Measured with
// five seeds of each scene (7, 21-24 and 14, 21-24): relative std 1.7 % (N = 2500; quoted
// 0.4-1 %) and 0.8 % (N = 900); the seed means agree, 1.2845 +- 0.0098 against 1.2886 +-
// 0.0044 (0.3 %). So the test allows 3 x the combined measured scatter, 5.6 %: a wrong
// scaling of m, a or f in (8) moves the ratio by tens of percent and fails it; the smaller
// deviation of the paper's g scaling (5 % at N = 900, from heating) is documented by the
// measurements, not by this test.
TEST(PdPhysics, BulkViscosityFollowsTheResolutionScalingAtTheSameShearRate) {
  auto reference = h5::File::open_read(pure_fluid_2500());
  const std::string scene = "method: pd\nfluid_particles: 900\nconcentration: 0\nsteps: 250000\nseed: 14\n"
                            "threads: 1\nplots: false\ncheckpoint_interval: 1e9\nbody_force: 9.288e-06\n";
  const auto path = run(scene, "mu0-N900");
  auto f = h5::File::open_read(path);
  // The same physical body force and channel.
  EXPECT_NEAR(f.attribute_double("/parameters/channel", "body_force"),
              reference.attribute_double("/parameters/channel", "body_force"), 1e-9);
  EXPECT_NEAR(f.attribute_double("/parameters/channel", "length"),
              reference.attribute_double("/parameters/channel", "length"), 1e-9);
  const double mu0 = reference.read_scalar("/result/viscosity_profile");
  const double se0 = reference.read_scalar("/result/viscosity_profile_stderr");
  const double mu1 = f.read_scalar("/result/viscosity_profile");
  const double se1 = f.read_scalar("/result/viscosity_profile_stderr");
  const double scale = std::sqrt(900.0 / 2500.0);  // (8): mu_1 sqrt(N1/N0) = mu_0
  const double t0 = reference.read_scalar("/result/temperature") / reference.attribute_double("/parameters/pd", "temperature");
  const double t1 = f.read_scalar("/result/temperature") / f.attribute_double("/parameters/pd", "temperature");
  std::printf("mu_profile: N = 2500 %.4f +- %.4f (T/T0 %.3f); N = 900 %.4f +- %.4f -> x sqrt(900/2500) = %.4f +- %.4f "
              "(T/T0 %.3f)\n", mu0, se0, t0, mu1, se1, mu1 * scale, se1 * scale, t1);
  EXPECT_TRUE(f.attribute_int("/result", "steady_state_reliable"));
  ASSERT_TRUE(std::isfinite(mu0) && std::isfinite(mu1));
  EXPECT_LT(se1 / mu1, 0.012);  // the window resolves a few-percent deviation
  const double scatter_2500 = 0.017, scatter_900 = 0.008;  // relative std over five seeds (above)
  EXPECT_NEAR(mu1 * scale, mu0, 3 * std::hypot(scatter_2500 * mu0, scatter_900 * mu1 * scale));
  std::filesystem::remove(path);
}
