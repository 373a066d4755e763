// The SPH fluid in a doubly periodic box (PeriodicFluid): lattice density against the
// Poisson-summation error, antisymmetric pair forces and momentum conservation, energy
// conservation without viscosity and dissipation with it (the sign convention of e_ij),
// the decaying shear wave against the derived viscosity, no pairing clumps, blow-ups.
#include <suspension/core/error.hpp>
#include <suspension/particles/random.hpp>
#include "support/periodic_fluid.hpp"
#include <suspension/methods/sph/viscosity_factor.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

using namespace suspension;
using namespace suspension::sph;

namespace {

constexpr double pi = std::numbers::pi;

// Fourier transform of the 2D kernel, w^(k) = 2 pi int_0^h w(r) J0(kr) r dr (Simpson).
double kernel_transform(const SmoothingKernel& w, double k) {
  const int n = 2000;
  const double h = w.support(), dr = h / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    s += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * 2 * pi * w.value(r) * std::cyl_bessel_j(0.0, k * r) * r;
  }
  return s * dr / 3.0;
}

void randomise(PeriodicFluid& fluid, double displacement, double speed, std::uint64_t seed) {
  particles::Random random(seed);
  const double a = fluid.params().distance;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    fluid.x[i] += random.uniform(-displacement, displacement) * a;
    fluid.y[i] += random.uniform(-displacement, displacement) * a;
    const double theta = random.uniform(0.0, 2 * pi);
    fluid.vx[i] = speed * std::cos(theta);
    fluid.vy[i] = speed * std::sin(theta);
  }
  fluid.refresh();
}

// Amplitude of the sin(k y) component of v_x.
double shear_amplitude(const PeriodicFluid& fluid, double k) {
  double s = 0.0;
  for (std::size_t i = 0; i < fluid.size(); ++i) s += fluid.vx[i] * std::sin(k * fluid.y[i]);
  return 2.0 * s / static_cast<double>(fluid.size());
}

// Decay rate of a shear wave U sin(2 pi y / L) started on the lattice: least-squares slope
// of ln A(t) over t in [0, 1.5 tau], tau = 1/(nu k^2).
double shear_wave_rate(PeriodicFluid& fluid, double amplitude) {
  const double k = 2 * pi / fluid.box().ly;
  for (std::size_t i = 0; i < fluid.size(); ++i) fluid.vx[i] = amplitude * std::sin(k * fluid.y[i]);
  fluid.refresh();
  const double tau = 1.0 / (fluid.kinematic_viscosity() * k * k);
  const auto chunk = static_cast<std::int64_t>(0.05 * tau / fluid.time_step());
  const double a0 = shear_amplitude(fluid, k);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (int b = 1; b <= 30; ++b) {
    fluid.advance(chunk);
    fluid.check_health();
    const double t = fluid.time(), l = std::log(shear_amplitude(fluid, k) / a0);
    sx += t, sy += l, sxx += t * t, sxy += t * l, n += 1;
  }
  return -(sxy - sx * sy / n) / (sxx - sx * sx / n);
}

}  // namespace

TEST(PeriodicFluid, LatticeDensityHasTheKnownSummationError) {
  // On a square lattice of spacing a0, sum_j m w(r_j) = (m / a0^2) sum_G w^(G) (Poisson
  // summation over the reciprocal lattice G = 2 pi (n1, n2) / a0): the relative error is
  // sum_{G != 0} w^(G), 2.8e-4 at a_cut = 2.5 a0, 2.0e-2 at 2 a0. Tolerance 3e-6 absolute:
  // the truncation of the G sum at |n| <= 20 (the tail is ~1e-6).
  for (double ratio : {2.5, 2.0}) {
    PeriodicFluid::Params p;
    p.columns = p.rows = 12;
    p.cutoff_ratio = ratio;
    const PeriodicFluid fluid(p);
    const SmoothingKernel w(ratio * p.spacing);
    std::map<int, double> shell;
    double predicted = 0.0;
    for (int i = -20; i <= 20; ++i) {
      for (int j = -20; j <= 20; ++j) {
        if (i == 0 && j == 0) continue;
        const int q = i * i + j * j;
        if (!shell.count(q)) shell[q] = kernel_transform(w, 2 * pi * std::sqrt(q) / p.spacing);
        predicted += shell[q];
      }
    }
    const double error = fluid.lattice_density() / fluid.nominal_density() - 1.0;
    EXPECT_NEAR(error, predicted, 3e-6) << "a_cut/a0 = " << ratio;
    for (double rho : fluid.density) EXPECT_NEAR(rho, fluid.density[0], 1e-13 * rho);  // uniform
  }
}

TEST(PeriodicFluid, PairForcesAreAntisymmetricAndConserveMomentum) {
  // Disordered positions (+-0.2 a), random velocities 0.05 v_s: the pair forces sum to
  // zero to rounding (1e-13 of the summed magnitudes) and the momentum of 300 steps stays
  // at its initial value to 1e-11 of m N v (rounding accumulated over the steps).
  PeriodicFluid::Params p;
  p.columns = p.rows = 20;
  PeriodicFluid fluid(p);
  const double speed = 0.05 * fluid.sound_speed();
  randomise(fluid, 0.2, speed, 7);
  double magnitude = 0.0;
  for (std::size_t i = 0; i < fluid.size(); ++i) magnitude += std::abs(fluid.fx[i]) + std::abs(fluid.fy[i]);
  EXPECT_LT(std::abs(fluid.force_sum_x()), 1e-13 * magnitude);
  EXPECT_LT(std::abs(fluid.force_sum_y()), 1e-13 * magnitude);
  const double px = fluid.momentum_x(), py = fluid.momentum_y();
  fluid.advance(300);
  const double scale = p.mass * static_cast<double>(fluid.size()) * speed;
  EXPECT_NEAR(fluid.momentum_x(), px, 1e-11 * scale);
  EXPECT_NEAR(fluid.momentum_y(), py, 1e-11 * scale);
}

TEST(PeriodicFluid, PressurePushesApartAndEnergyIsConservedWithoutViscosity) {
  // e_ij = (r_i - r_j)/r: a positive pressure pushes i away from j, and the pressure and
  // core forces are then exactly -grad of the internal + core energy, so that with
  // alpha -> 0 the total energy is conserved up to the integrator's O(dt^2) error: over
  // the same time, the largest |E - E0| must fall by 3 to 5.5 when dt is halved (4 for a
  // second-order scheme) and stay below 1e-3 of the kinetic energy at dt = 0.01 t*. With
  // the opposite sign the forces would be +grad E and the fluid would fly apart.
  PeriodicFluid::Params p;
  p.columns = p.rows = 16;
  p.alpha = 1e-12;
  p.beta = 0.0;
  {
    PeriodicFluid two(p);  // one particle moved towards its +x neighbour is pushed back
    two.x[0] += 0.2 * p.spacing;
    two.refresh();
    EXPECT_LT(two.fx[0], 0.0);
    EXPECT_GT(two.fx[1], 0.0);
  }
  double worst[2] = {0, 0}, kinetic = 0;
  for (int run = 0; run < 2; ++run) {
    p.time_step = run == 0 ? 0.01 : 0.005;
    PeriodicFluid fluid(p);
    randomise(fluid, 0.1, 0.0, 3);
    const double e0 = fluid.kinetic_energy() + fluid.potential_energy();
    const auto steps = static_cast<std::int64_t>(std::lround(10.0 / p.time_step));
    for (int b = 0; b < 20; ++b) {
      fluid.advance(steps / 20);
      worst[run] = std::max(worst[run], std::abs(fluid.kinetic_energy() + fluid.potential_energy() - e0));
      if (run == 0) kinetic = std::max(kinetic, fluid.kinetic_energy());
    }
  }
  ASSERT_GT(kinetic, 0.0);
  EXPECT_LT(worst[0], 1e-3 * kinetic);
  EXPECT_GT(worst[0] / worst[1], 3.0);
  EXPECT_LT(worst[0] / worst[1], 5.5);
  std::printf("energy error %.3e (dt = 0.01 t*), %.3e (0.005 t*), kinetic %.3e\n", worst[0], worst[1], kinetic);
}

TEST(PeriodicFluid, DeterministicForAGivenThreadCount) {
  // Two runs with 2 threads are bit-identical (fixed chunks, fixed reduction order).
  PeriodicFluid::Params p;
  p.columns = p.rows = 16;
  p.threads = 2;
  PeriodicFluid one(p), two(p);
  randomise(one, 0.1, 0.05 * one.sound_speed(), 9);
  randomise(two, 0.1, 0.05 * two.sound_speed(), 9);
  one.advance(50);
  two.advance(50);
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one.x[i], two.x[i]);
    ASSERT_EQ(one.vy[i], two.vy[i]);
  }
}

TEST(PeriodicFluid, ViscosityOnlyDissipates) {
  // With alpha = 0.5 the total energy never rises: checked after every one of 600 steps
  // (allowing the integrator's 1e-6 relative wobble), and it falls by a clear amount.
  PeriodicFluid::Params p;
  p.columns = p.rows = 16;
  PeriodicFluid fluid(p);
  randomise(fluid, 0.1, 0.02 * fluid.sound_speed(), 5);
  double previous = fluid.kinetic_energy() + fluid.potential_energy();
  const double start = previous;
  for (int s = 0; s < 600; ++s) {
    fluid.step();
    const double e = fluid.kinetic_energy() + fluid.potential_energy();
    ASSERT_LE(e, previous + 1e-6 * std::abs(previous)) << "step " << s;
    previous = e;
  }
  EXPECT_LT(previous, start - 0.1 * (start - fluid.potential_energy()));
}

TEST(PeriodicFluid, ShearWaveDecaysAtTheDerivedViscosity) {
  // v_x = U sin(2 pi y / L), U = 0.08 v_s, on the lattice (rows slide past each other:
  // layered flow). Expected rate nu k^2 F with F = layered_shear_factor (the derived
  // viscosity of (9) with the registry averaged along the rows): 0.916 at a_cut = 2.5 a,
  // 0.987 at 4 a, approaching the continuum value nu = alpha a_cut v_s / 8 (F -> 1).
  // Tolerance 2%: the fit of ln A over 1.5 tau and the registry that is averaged over
  // only ~10 row passes. (U is large enough for the flow to be fluid: at U = 0.001 v_s
  // the lattice under the background pressure 0.01 K rings elastically, README.)
  for (double ratio : {2.5, 4.0}) {
    PeriodicFluid::Params p;
    p.columns = p.rows = 32;
    p.cutoff_ratio = ratio;
    PeriodicFluid fluid(p);
    const double k = 2 * pi / fluid.box().ly;
    const auto& law = fluid.law();
    const double factor = layered_shear_factor(law.kernel, p.spacing, k, law.viscosity.regulariser()) *
                          fluid.nominal_density() / fluid.lattice_density();
    const double rate = shear_wave_rate(fluid, 0.08 * fluid.sound_speed());
    const double nu = fluid.kinematic_viscosity();
    const double measured = rate / (nu * k * k);
    EXPECT_NEAR(measured / factor, 1.0, 0.02) << "a_cut/a = " << ratio << ": measured nu/nu0 = " << measured
                                              << ", predicted " << factor;
    RecordProperty("nu_ratio_cutoff_" + std::to_string(static_cast<int>(ratio * 10)), std::to_string(measured));
    std::printf("shear wave a_cut = %.1f a: measured nu/nu0 = %.4f, layered prediction %.4f, continuum %.4f\n", ratio,
                measured, factor, continuum_shear_factor(law.kernel, k, law.viscosity.regulariser()));
  }
}

TEST(PeriodicFluid, NoPairingClumps) {
  // A disordered fluid (lattice shaken with random velocities 0.3 v_s, which melts it):
  // over 2000 steps no two particles come closer than 0.6 a (the flat centre of the Lucy
  // kernel would let pairs merge; the core potential stops them), and the radial
  // distribution is empty below 0.6 a at the end.
  PeriodicFluid::Params p;
  p.columns = p.rows = 20;
  PeriodicFluid fluid(p);
  randomise(fluid, 0.0, 0.3 * fluid.sound_speed(), 11);
  double closest = 1e300;
  for (int b = 0; b < 20; ++b) {
    fluid.advance(100);
    fluid.check_health();
    closest = std::min(closest, fluid.minimum_pair_distance());
  }
  EXPECT_GT(closest / p.distance, 0.6);
  std::printf("closest pair over 2000 steps: %.3f a\n", closest / p.distance);
}

TEST(PeriodicFluid, BlowUpStopsWithAClearMessage) {
  // dt = 1.5 t* violates the acoustic limit (README: stable up to ~0.3 t*): the health
  // check must name the step and what broke.
  PeriodicFluid::Params p;
  p.columns = p.rows = 12;
  p.time_step = 1.5;
  PeriodicFluid fluid(p);
  randomise(fluid, 0.05, 0.01 * fluid.sound_speed(), 2);
  std::string message;
  try {
    for (int s = 0; s < 2000; ++s) {
      fluid.step();
      fluid.check_health();
    }
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("SPH blow-up at step"), std::string::npos) << message;
}
