// The Lucy kernel (lucy_kernel.hpp), the Tait EOS, the Monaghan viscous term and the core
// potential as formulas: normalisation, signs, derivatives, limits.
#include <suspension/methods/sph/core_potential.hpp>
#include <suspension/methods/sph/lucy_kernel.hpp>
#include <suspension/methods/sph/monaghan_viscosity.hpp>
#include <suspension/methods/sph/tait_equation_of_state.hpp>
#include <suspension/methods/sph/viscosity_factor.hpp>

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <numbers>

using namespace suspension::sph;

namespace {
// Composite Simpson on [a, b].
template <class F>
double simpson(F&& f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}
}  // namespace

TEST(LucyKernel, IntegratesToOneIn2D) {
  // 2 pi int_0^h w(r) r dr = 1. Tolerance 1e-12: Simpson is exact for the quintic
  // polynomial integrand up to rounding.
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  for (double h : {0.75, 1.0, 2.5, 7.0}) {
    const SmoothingKernel k(h);
    const double integral = simpson([&](double r) { return 2 * std::numbers::pi * r * k.value(r); }, 0.0, h);
    EXPECT_NEAR(integral, 1.0, 1e-12) << "h = " << h;
  }
  fedisableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
}

TEST(LucyKernel, NonNegativeAndNonIncreasing) {
  // w >= 0 and w' <= 0 on a fine grid of [0, 1.2 h]; w = w' = 0 at and beyond h.
  const SmoothingKernel k(2.5);
  for (int i = 0; i <= 1200; ++i) {
    const double r = 2.5 * 1.2 * i / 1200.0;
    EXPECT_GE(k.value(r), 0.0) << r;
    EXPECT_LE(k.derivative(r), 0.0) << r;
    EXPECT_GE(k.gradient_over_r(r), 0.0) << r;
  }
  EXPECT_EQ(k.value(2.5), 0.0);
  EXPECT_EQ(k.derivative(2.5), 0.0);
  EXPECT_EQ(k.derivative(0.0), 0.0);  // flat centre (the reason for the core potential)
  EXPECT_DOUBLE_EQ(k.value(0.0), 5.0 / (std::numbers::pi * 2.5 * 2.5));
}

TEST(LucyKernel, DerivativeMatchesFiniteDifferences) {
  // Central differences, step 1e-6 h: error O(1e-12 h^-3); tolerance 1e-7 relative to the
  // largest |w'|.
  const double h = 2.5;
  const SmoothingKernel k(h);
  const double scale = 60.0 / (std::numbers::pi * h * h * h) * (1.0 / 3.0) * (4.0 / 9.0);  // max |w'| at q = 1/3
  for (int i = 1; i < 100; ++i) {
    const double r = h * i / 100.0, e = 1e-6 * h;
    const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
    EXPECT_NEAR(k.derivative(r), fd, 1e-7 * scale) << r;
    EXPECT_NEAR(k.gradient_over_r(r), -k.derivative(r) / r, 1e-12 * scale) << r;
  }
}

TEST(TaitEquationOfState, ZeroAtReferenceAndBulkModulus) {
  // p(rho_ref) = 0, K = rho dp/drho = gamma B = rho0 v_s^2 (B = rho0 v_s^2 / 7), and the
  // inverse. Tolerances: rounding (1e-12) and central differences (1e-6 relative).
  const double rho0 = 1.0, vs = 2.449, b = rho0 * vs * vs / 7.0;
  const TaitEquationOfState eos(b, rho0, 7);
  EXPECT_NEAR(eos.pressure(rho0), 0.0, 1e-14);
  EXPECT_NEAR(eos.bulk_modulus(), rho0 * vs * vs, 1e-12);
  const double e = 1e-6;
  const double slope = (eos.pressure(rho0 + e) - eos.pressure(rho0 - e)) / (2 * e);
  EXPECT_NEAR(rho0 * slope, eos.bulk_modulus(), 1e-6 * eos.bulk_modulus());
  for (double p : {-0.5 * b, 0.0, 0.01 * eos.bulk_modulus(), 3.0 * b}) {
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-12 * b) << p;
  }
  // The equilibration's numbers: at rho_ref = 0.8 rho the pressure is 0.54 K; 0.01 K needs
  // rho / rho_ref = 1.07^(1/7) = 1.00971.
  TaitEquationOfState compressed(b, 0.8 * rho0, 7);
  EXPECT_NEAR(compressed.pressure(rho0) / eos.bulk_modulus(), (std::pow(1.25, 7) - 1) / 7, 1e-12);
}

TEST(MonaghanViscosity, SimplifiedFormEqualsEquation9) {
  // mu_i = alpha a_cut v_s rho_i / 8 makes 16 mu_i mu_j / (rho_i rho_j (mu_i + mu_j)) =
  // 16 nu / (rho_i + rho_j): equal to rounding (1e-13 relative).
  const MonaghanViscosity visc(0.5, 0.23, 0.75, 2.449, 0.001, 0.3);
  EXPECT_NEAR(visc.kinematic_viscosity(), (0.5 / 8.0 + 0.23) * 0.75 * 2.449, 1e-15);
  EXPECT_NEAR(MonaghanViscosity(0.5, 0.0, 0.75, 2.449, 0.001, 0.3).kinematic_viscosity(), 0.5 * 0.75 * 2.449 / 8.0,
              1e-15);
  for (double rho_i : {0.9, 1.0, 1.1}) {
    for (double rho_j : {0.95, 1.05}) {
      for (double vr : {-0.3, 0.2}) {
        const double a = visc.term(rho_i, rho_j, vr, 0.1), b = visc.term_as_written(rho_i, rho_j, vr, 0.1);
        EXPECT_NEAR(a, b, 1e-13 * std::abs(b));
      }
    }
  }
  // Approaching particles ((v_i - v_j).(r_i - r_j) < 0) get S > 0: added repulsion.
  EXPECT_GT(visc.term(1.0, 1.0, -0.1, 0.09), 0.0);
  EXPECT_LT(visc.term(1.0, 1.0, 0.1, 0.09), 0.0);
}

TEST(CorePotential, ForceIsMinusGradientAndShortRanged) {
  // F = -dPhi/dr by central differences (1e-7 relative to f); zero at and beyond a_core;
  // repulsive inside; continuous at a_core.
  const double f = 0.3, a = 0.3;
  const CorePotential core(f, a);
  for (int i = 1; i < 100; ++i) {
    const double r = 1.1 * a * i / 100.0, e = 1e-7 * a;
    const double fd = -(core.energy((r + e) * (r + e)) - core.energy((r - e) * (r - e))) / (2 * e);
    EXPECT_NEAR(core.force_over_r(r * r) * r, fd, 1e-7 * f) << r;
    if (r < a) {
      EXPECT_GT(core.force_over_r(r * r), 0.0);
    }
  }
  EXPECT_EQ(core.force_over_r(a * a), 0.0);
  EXPECT_EQ(core.force_over_r(4 * a * a), 0.0);
  EXPECT_LT(core.force_over_r(0.999 * 0.999 * a * a) * a, 1e-7 * f);
}

TEST(ViscosityFactor, ContinuumLimitIsOne) {
  // The derivation of nu = alpha a_cut v_s / 8 (README): the continuum factor -> 1 as
  // kh -> 0 (1e-9: quadrature), with the known O((kh)^2) correction
  // 1 - (8 <r^2>/48) k^2 ... = 1 - 0.01488 (kh)^2 for Lucy (3e-4 at kh = 0.39).
  const SmoothingKernel k(2.5);
  EXPECT_NEAR(continuum_shear_factor(k, 0.0, 0.0), 1.0, 1e-9);
  const double kk = 2 * std::numbers::pi / 40.0;
  EXPECT_NEAR(continuum_shear_factor(k, kk, 0.0), 1.0 - 0.01488 * std::pow(kk * 2.5, 2), 3e-4);
  // The layered (sliding rows) factor: below 1 at a_cut = 2.5 a, -> 1 as a_cut/a grows.
  const double l25 = layered_shear_factor(SmoothingKernel(2.5), 1.0, 0.0, 0.001);
  const double l40 = layered_shear_factor(SmoothingKernel(4.0), 1.0, 0.0, 0.001);
  const double l80 = layered_shear_factor(SmoothingKernel(8.0), 1.0, 0.0, 0.001);
  EXPECT_NEAR(l25, 0.9159, 5e-4);
  EXPECT_LT(l25, l40);
  EXPECT_LT(std::abs(l80 - 1.0), std::abs(l40 - 1.0));
  EXPECT_NEAR(l80, 1.0, 0.01);
}
