// The analytic laws of laws.hpp with their analytic derivatives.
// Paper: Kuzkin, Krivtsov & Linkov, arXiv:1310.2720, eqs. (1)-(4); Eilers as in GEOS.
// With x = c/c*, s = 1 - x = (c* - c)/c* (computed as a difference of c* and c, which
// keeps full relative precision of s close to c*):
//   d s/dc = -1/c*,  d s/dc* = c/c*^2.
#include "laws.hpp"

#include <cmath>
#include <limits>

namespace suspension::closure::detail {
namespace {

// eq. (1): mu = 1 + A c.
LawDerivatives einstein(double c, double, double A) {
  return {1.0 + A * c, A, 0.0, c};
}

// eq. (2): mu = exp(e), e = A c / s;  de/dc = A/s^2,  de/dc* = -A c^2/(c*^2 s^2),  de/dA = c/s.
LawDerivatives mooney(double c, double c_star, double A) {
  const double s = (c_star - c) / c_star;
  const double mu = std::exp(A * c / s);
  const double q = c / (c_star * s);  // x/s
  return {mu, mu * A / (s * s), -mu * A * q * q, mu * c / s};
}

// eq. (3): mu = s^-2;  dmu/dc = 2/(c* s^3),  dmu/dc* = -2 c/(c*^2 s^3).
LawDerivatives maron_pierce(double c, double c_star, double) {
  const double s = (c_star - c) / c_star;
  const double inv_s = 1.0 / s;
  const double mu = inv_s * inv_s;
  return {mu, 2.0 * mu * inv_s / c_star, -2.0 * c * mu * inv_s / (c_star * c_star), 0.0};
}

// eq. (4): mu = s^-n, n = A c*;  dmu/dc = A mu/s,  dmu/dc* = -A mu (ln s + x/s),
// dmu/dA = -c* mu ln s.  ln s = log1p(-x) is accurate at small x.
LawDerivatives krieger_dougherty(double c, double c_star, double A) {
  const double x = c / c_star;
  const double s = (c_star - c) / c_star;
  const double log_s = std::log1p(-x);
  const double mu = std::exp(-A * c_star * log_s);
  return {mu, A * mu / s, -A * mu * (log_s + x / s), -c_star * mu * log_s};
}

// GEOS: mu = g^2, g = 1 + (A/2) c/s;  dg/dc = (A/2)/s^2,  dg/dc* = -(A/2) c^2/(c*^2 s^2),
// dg/dA = c/(2 s).
LawDerivatives eilers(double c, double c_star, double A) {
  const double s = (c_star - c) / c_star;
  const double g = 1.0 + 0.5 * A * c / s;
  const double q = c / (c_star * s);
  return {g * g, A * g / (s * s), -A * g * q * q, g * c / s};
}

}  // namespace

const std::vector<Law>& laws() {
  static const std::vector<Law> table{
      {"einstein", false, true, einstein},
      {"mooney", true, true, mooney},
      {"maron-pierce", true, false, maron_pierce},
      {"krieger-dougherty", true, true, krieger_dougherty},
      {"eilers", true, true, eilers},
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
