// Eq. (6), the spline pair force, and the repulsive disc-disc law: force = -dU/dr,
// continuity, sign, and the closed-form potential against an independent quadrature.
#include <suspension/core/error.hpp>
#include <suspension/interactions/spline_pair.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using suspension::interactions::RepulsivePair;
using suspension::interactions::SplinePair;

namespace {
// Reference system of §3.
constexpr double a = 0.3, f = 0.3;
const double b = std::pow(13.0 / 7.0, 1.0 / 6.0) * a;
const double a_cut = 2.1 * a;

// Radial force (> 0 repulsive) of an evaluator at distance r.
template <class E>
double radial_force(const E& e, double r) { return e.force_over_r(r * r) * r; }

// The paper's formula written directly in r (not r^2), an independent implementation.
double paper_force_on_i_along_rij(double r) {
  double k = 1.0;
  if (r >= a_cut) k = 0.0;
  else if (r >= b) {
    const double u = (r * r - b * b) / (a_cut * a_cut - b * b);
    k = (1 - u * u) * (1 - u * u);
  }
  // F_ij = (f k / a)((a/r)^8 - (a/r)^14) r_ij: the component along r_ij = r_j - r_i.
  return f * k / a * (std::pow(a / r, 8) - std::pow(a / r, 14)) * r;
}

// Adaptive Simpson quadrature (independent of the closed form).
double simpson(const std::function<double(double)>& g, double lo, double hi, double tol, int depth = 0) {
  const double mid = 0.5 * (lo + hi);
  const double whole = (hi - lo) / 6 * (g(lo) + 4 * g(mid) + g(hi));
  const double m1 = 0.5 * (lo + mid), m2 = 0.5 * (mid + hi);
  const double left = (mid - lo) / 6 * (g(lo) + 4 * g(m1) + g(mid));
  const double right = (hi - mid) / 6 * (g(mid) + 4 * g(m2) + g(hi));
  if (depth > 40 || std::abs(left + right - whole) < 15 * tol) return left + right + (left + right - whole) / 15;
  return simpson(g, lo, mid, tol / 2, depth + 1) + simpson(g, mid, hi, tol / 2, depth + 1);
}
}  // namespace

TEST(SplinePair, MatchesThePaperFormulaAndIsRepulsiveBelowA) {
  const SplinePair pair(SplinePair::make(a, f, 2.1));
  for (double r = 0.7 * a; r < 2.3 * a; r += 0.001 * a) {
    // Our convention: force on i = force_over_r (r_i - r_j) = -force_over_r r_ij.
    const double ours_along_rij = -radial_force(pair, r);
    EXPECT_NEAR(ours_along_rij, paper_force_on_i_along_rij(r), 1e-12 * f) << "r/a = " << r / a;
  }
  EXPECT_GT(radial_force(pair, 0.95 * a), 0.0);   // repulsive inside a
  EXPECT_NEAR(radial_force(pair, a), 0.0, 1e-15); // equilibrium at a
  EXPECT_LT(radial_force(pair, 1.05 * a), 0.0);   // attractive beyond
  EXPECT_LT(radial_force(pair, 2.0 * a), 0.0);
  EXPECT_EQ(radial_force(pair, a_cut), 0.0);      // exactly zero at and beyond the cut-off
  EXPECT_EQ(radial_force(pair, 3.0 * a), 0.0);
  EXPECT_EQ(pair.energy(a_cut * a_cut), 0.0);
}

// Force = -dU/dr by central differences over (0.8a, a_cut]. Step h = 1e-5 a: the
// truncation error h^2 U'''/6 is < 1e-8 f (U''' ~ 1e3 f/a^2 at 0.8a) and the rounding
// error eps U / h ~ 1e-11 f; tolerance 1e-7 f (the force is ~10 f at 0.8a).
TEST(SplinePair, ForceIsMinusEnergyDerivative) {
  const SplinePair pair(SplinePair::make(a, f, 2.1));
  const double h = 1e-5 * a;
  double worst = 0.0;
  for (double r = 0.8 * a + h; r <= a_cut; r += 0.0007 * a) {
    const double lo = r - h, hi = std::min(r + h, 1.5 * a_cut);
    const double derivative = (pair.energy(hi * hi) - pair.energy(lo * lo)) / (hi - lo);
    worst = std::max(worst, std::abs(radial_force(pair, r) + derivative));
  }
  EXPECT_LT(worst, 1e-7 * f);
}

// The closed-form potential equals an independent quadrature of the force:
// U(r) = int_r^a_cut F(s) ds, to 1e-11 fa (quadrature tolerance 1e-13).
TEST(SplinePair, EnergyIsTheIntegralOfTheForce) {
  const SplinePair pair(SplinePair::make(a, f, 2.1));
  for (double r : {0.8 * a, 0.9 * a, a, 1.05 * a, b, 1.3 * a, 1.7 * a, 2.0 * a, 2.09 * a}) {
    const double quad = simpson([&](double s) { return radial_force(pair, s); }, r, a_cut, 1e-13);
    EXPECT_NEAR(pair.energy(r * r), quad, 1e-11 * f * a) << "r/a = " << r / a;
  }
  // The well depth is the 12-6 value fa/12 up to the small spline correction beyond b.
  EXPECT_NEAR(pair.energy(a * a) / (f * a), -1.0 / 12.0, 0.01);
  EXPECT_LT(pair.energy(a * a), pair.energy(0.99 * 0.99 * a * a));
  EXPECT_LT(pair.energy(a * a), pair.energy(1.01 * 1.01 * a * a));
}

// Continuity at b (k = 1 joins the spline; k and k' continuous) and at a_cut (k = 0
// and k' = 0: force and its slope vanish). Jumps over +-1e-9 a must be O(1e-9 f).
TEST(SplinePair, ContinuousAtBAndCutoff) {
  const SplinePair pair(SplinePair::make(a, f, 2.1));
  const double e = 1e-9 * a;
  EXPECT_NEAR(radial_force(pair, b - e), radial_force(pair, b + e), 1e-8 * f);
  EXPECT_NEAR(pair.energy((b - e) * (b - e)), pair.energy((b + e) * (b + e)), 1e-8 * f * a);
  EXPECT_NEAR(radial_force(pair, a_cut - e), 0.0, 1e-12 * f);
  EXPECT_NEAR(pair.energy((a_cut - e) * (a_cut - e)), 0.0, 1e-12 * f * a);
  // The slope of the force at a_cut vanishes too (k' = 0): F(a_cut - d) = O(d^2).
  const double d = 1e-3 * a;
  EXPECT_LT(std::abs(radial_force(pair, a_cut - d)), 1e-4 * f);
  // k is in [0, 1] and decreasing on [b, a_cut].
  double previous = 1.0;
  for (double r = b; r < a_cut; r += 0.01 * a) {
    const double k = pair.spline(r * r);
    EXPECT_LE(k, previous + 1e-15);
    EXPECT_GE(k, 0.0);
    previous = k;
  }
}

TEST(SplinePair, ScalesWithTheResolution) {
  // Eq. (8): a1 = sqrt(N0/N1) a0, f1 = sqrt(N0/N1) f0. The dimensionless force F/f at
  // r/a is the same function at every resolution.
  const double s = 2.0;
  const SplinePair ref(SplinePair::make(a, f, 2.1)), scaled(SplinePair::make(s * a, s * f, 2.1));
  for (double x : {0.9, 1.0, 1.2, 1.8}) {
    EXPECT_NEAR(radial_force(ref, x * a) / f, radial_force(scaled, x * s * a) / (s * f), 1e-13);
    EXPECT_NEAR(ref.energy(x * x * a * a) / (f * a), scaled.energy(x * x * s * s * a * a) / (s * s * f * a), 1e-13);
  }
}

TEST(SplinePair, RejectsBadParameters) {
  EXPECT_THROW(SplinePair::make(0.0, f, 2.1), suspension::Error);
  EXPECT_THROW(SplinePair::make(a, -1.0, 2.1), suspension::Error);
  EXPECT_THROW(SplinePair::make(a, f, 1.05), suspension::Error);  // cut-off inside b
}

// Disc-disc law: (6) truncated at r = a (purely repulsive), force continuous (zero) at a.
TEST(RepulsivePair, TruncatedAtEquilibriumDistance) {
  const RepulsivePair pair(RepulsivePair::make(a, f));
  const SplinePair full(SplinePair::make(a, f, 2.1));
  for (double r = 0.7 * a; r < a; r += 0.01 * a) {
    EXPECT_NEAR(radial_force(pair, r), radial_force(full, r), 1e-12 * f);
    EXPECT_GT(radial_force(pair, r), 0.0);
  }
  EXPECT_EQ(radial_force(pair, a), 0.0);
  EXPECT_EQ(radial_force(pair, 1.5 * a), 0.0);
  EXPECT_EQ(pair.energy(a * a), 0.0);
  const double h = 1e-6 * a;
  for (double r = 0.8 * a; r < a - h; r += 0.003 * a) {
    const double derivative = (pair.energy((r + h) * (r + h)) - pair.energy((r - h) * (r - h))) / (2 * h);
    EXPECT_NEAR(radial_force(pair, r), -derivative, 1e-6 * f);
  }
}
