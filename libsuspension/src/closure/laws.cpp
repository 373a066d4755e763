// The analytic laws of laws.hpp with their analytic derivatives.
// Paper: Kuzkin, Krivtsov & Linkov, arXiv:1310.2720, eqs. (1)-(4); Eilers as in GEOS;
// Thomas (1965) as in OpenFOAM's slurry model; Zarraga, Hill & Leighton (2000);
// Boyer, Guazzelli & Pouliquen (2011) (sources and constants: README "The laws").
// With x = c/c*, s = 1 - x = (c* - c)/c* (computed as a difference of c* and c, which
// keeps full relative precision of s close to c*):
//   d s/dc = -1/c*,  d s/dc* = c/c*^2.
#include "laws.hpp"

#include <cmath>
#include <limits>

namespace suspension::closure::detail {
namespace {

// eq. (1): mu = 1 + A c.
LawDerivatives einstein(double c, double, double A, const ShapeValues&) {
  return {1.0 + A * c, A, 0.0, c};
}

// eq. (2): mu = exp(e), e = A c / s;  de/dc = A/s^2,  de/dc* = -A c^2/(c*^2 s^2),  de/dA = c/s.
LawDerivatives mooney(double c, double c_star, double A, const ShapeValues&) {
  const double s = (c_star - c) / c_star;
  const double mu = std::exp(A * c / s);
  const double q = c / (c_star * s);  // x/s
  return {mu, mu * A / (s * s), -mu * A * q * q, mu * c / s};
}

// eq. (3): mu = s^-2;  dmu/dc = 2/(c* s^3),  dmu/dc* = -2 c/(c*^2 s^3).
LawDerivatives maron_pierce(double c, double c_star, double, const ShapeValues&) {
  const double s = (c_star - c) / c_star;
  const double inv_s = 1.0 / s;
  const double mu = inv_s * inv_s;
  return {mu, 2.0 * mu * inv_s / c_star, -2.0 * c * mu * inv_s / (c_star * c_star), 0.0};
}

// eq. (4): mu = s^-n, n = A c*;  dmu/dc = A mu/s,  dmu/dc* = -A mu (ln s + x/s),
// dmu/dA = -c* mu ln s.  ln s = log1p(-x) is accurate at small x.
LawDerivatives krieger_dougherty(double c, double c_star, double A, const ShapeValues&) {
  const double x = c / c_star;
  const double s = (c_star - c) / c_star;
  const double log_s = std::log1p(-x);
  const double mu = std::exp(-A * c_star * log_s);
  return {mu, A * mu / s, -A * mu * (log_s + x / s), -c_star * mu * log_s};
}

// GEOS: mu = g^2, g = 1 + (A/2) c/s;  dg/dc = (A/2)/s^2,  dg/dc* = -(A/2) c^2/(c*^2 s^2),
// dg/dA = c/(2 s).
LawDerivatives eilers(double c, double c_star, double A, const ShapeValues&) {
  const double s = (c_star - c) / c_star;
  const double g = 1.0 + 0.5 * A * c / s;
  const double q = c / (c_star * s);
  return {g * g, A * g / (s * s), -A * g * q * q, g * c / s};
}

// Thomas (1965): mu = 1 + 2.5 c + 10.05 c^2 + 0.00273 e^(16.6 c), no parameter, no c*.
// Note mu(0) = 1.00273 and dmu/dc(0) = 2.545: the correlation as published (and as OpenFOAM
// codes it) does not pass through the pure fluid exactly.
LawDerivatives thomas(double c, double, double, const ShapeValues&) {
  const double e = 0.00273 * std::exp(16.6 * c);
  return {1.0 + 2.5 * c + 10.05 * c * c + e, 2.5 + 20.1 * c + 16.6 * e, 0.0, 0.0};
}

// Zarraga, Hill & Leighton (2000): mu = e^(-2.34 c) s^-3;
// dmu/dc = mu (3/(c* s) - 2.34),  dmu/dc* = -3 mu c/(c*^2 s).
LawDerivatives zarraga(double c, double c_star, double, const ShapeValues&) {
  const double s = (c_star - c) / c_star;
  const double inv_s = 1.0 / s;
  const double mu = std::exp(-2.34 * c) * inv_s * inv_s * inv_s;
  return {mu, mu * (3.0 * inv_s / c_star - 2.34), -3.0 * mu * c * inv_s / (c_star * c_star), 0.0};
}

// Boyer, Guazzelli & Pouliquen (2011), mu(J) read as a shear viscosity. With
// r = c/(c* - c) (so J = (c*/c - 1)^2 = 1/r^2 and c/s = c* r):
//   mu = 1 + (5/2) c* r + mu_c(r) r^2,  mu_c = mu1 + (mu2 - mu1)/(1 + I0 r^2).
// G = dmu/dr at fixed c* = (5/2) c* + 2 r mu_c + r^2 dmu_c/dr,
//   dmu_c/dr = -2 (mu2 - mu1) I0 r/(1 + I0 r^2)^2;
// dr/dc = c*/(c* - c)^2, dr/dc* = -c/(c* - c)^2, and c* appears once more explicitly:
//   dmu/dc = G c*/(c* - c)^2,  dmu/dc* = (5/2) r - G c/(c* - c)^2.
// Written in r, the law is regular at c = 0 (J = inf there): mu = 1, dmu/dc = 5/2.
LawDerivatives boyer(double c, double c_star, double, const ShapeValues& shape) {
  const double mu1 = shape[0], mu2 = shape[1], I0 = shape[2];
  const double gap = c_star - c;
  const double r = c / gap;
  const double q = 1.0 + I0 * r * r;
  const double mu_c = mu1 + (mu2 - mu1) / q;
  const double dmu_c_dr = -2.0 * (mu2 - mu1) * I0 * r / (q * q);
  const double mu = 1.0 + 2.5 * c_star * r + mu_c * r * r;
  const double G = 2.5 * c_star + 2.0 * r * mu_c + r * r * dmu_c_dr;
  return {mu, G * c_star / (gap * gap), 2.5 * r - G * c / (gap * gap), 0.0};
}

}  // namespace

const std::vector<Law>& laws() {
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  constexpr Dimension two = Dimension::two, three = Dimension::three;
  static const std::vector<Law> table{
      {"einstein", false, true, none, two, {}, einstein},
      {"mooney", true, true, none, two, {}, mooney},
      {"maron-pierce", true, false, none, two, {}, maron_pierce},
      {"krieger-dougherty", true, true, none, two, {}, krieger_dougherty},
      {"eilers", true, true, none, two, {}, eilers},
      {"thomas", false, false, none, three, {}, thomas},
      {"zarraga", true, false, 0.62, three, {}, zarraga},
      {"boyer", true, false, 0.585, three,
       {{"mu1", 0.32, "static friction coefficient mu_1 of mu(J), dimensionless"},
        {"mu2", 0.7, "limiting friction coefficient mu_2 of mu(J), dimensionless"},
        {"I0", 0.005, "viscous number scale I_0 of mu(J), dimensionless"}},
       boyer},
  };
  return table;
}

const Law* find_law(const std::string& name) {
  for (const Law& law : laws()) {
    if (name == law.name) return &law;
  }
  return nullptr;
}

const Law& law_of(const std::string& name, const std::string& file) {
  if (const Law* law = find_law(name)) return *law;
  std::string allowed;
  for (const Law& law : laws()) allowed += (allowed.empty() ? "" : " | ") + std::string(law.name);
  throw InputError(file, "model", name, allowed + " (or tabulated, from a closure file)",
                   "is not a known model");
}

}  // namespace suspension::closure::detail
