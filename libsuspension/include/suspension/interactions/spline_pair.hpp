// The PD pair force, eq. (6) of the seed paper (the "spline potential" of Krivtsov):
//
//   F_ij = (f k(r) / a) ((a/r)^8 - (a/r)^14) r_ij,   r_ij = r_j - r_i,   (force on i)
//   k(r) = 1                                          r < b
//        = (1 - ((r^2 - b^2)/(a_cut^2 - b^2))^2)^2    b <= r < a_cut
//        = 0                                          r >= a_cut
//   b = (13/7)^(1/6) a (the inflection point of the 8-14 force), a_cut = 2.1 a.
//
// Sign: for r < a the bracket is negative, so F_ij points along -r_ij, away from j:
// repulsive, as it must be. In the convention of the pair loop (particles/pair_forces.hpp:
// force on i = force_over_r * (r_i - r_j), positive = repulsive):
//   force_over_r(r^2) = (f/a) k (s^7 - s^4),   s = a^2/r^2.
// The force uses only r^2: no square root, and the clamp of u to [0, 1] makes k = 1
// below b and k = 0 at and beyond a_cut without a branch.
//
// Potential: U(r) = int_r^a_cut F(s) ds in closed form. With tau = r^2/a^2,
//   U = (f a / 2) int_tau^tau_c k(t) (t^-7 - t^-4) dt,
// and k is a polynomial of degree 4 in t, so the integrand is a sum of powers of t (one
// of them t^-1, giving a logarithm). For r < b, k = 1 and U is the 8-14 (12-6 in energy)
// form plus the constant U(b): the well depth at r = a is U(a) ~ -fa/12 (exactly
// -fa/12 + (spline correction, ~1e-3 fa)).
#pragma once

#include <suspension/particles/simd.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>

namespace suspension::interactions {

namespace detail {
// Branch-free helpers for the formulas below, written once as templates over the real
// type (double, or particles::Double4 for four pairs at once: the same operations lane by
// lane, so the same bits per pair either way; no FMA in either build).
inline double pick(bool m, double a, double b) noexcept { return m ? a : b; }
template <class V>
  requires std::same_as<V, particles::Double4>
[[gnu::always_inline]] inline V pick(particles::Mask4 m, V a, V b) noexcept {
  return particles::select(m, a) + particles::select(~m, b);
}
inline std::int64_t bits_of(double x) noexcept { return std::bit_cast<std::int64_t>(x); }
inline double from_bits(std::int64_t b) noexcept { return std::bit_cast<double>(b); }
template <class V>
  requires std::same_as<V, particles::Double4>
[[gnu::always_inline]] inline particles::Mask4 bits_of(V x) noexcept {
  return reinterpret_cast<particles::Mask4>(x);
}
template <class B>
  requires std::same_as<B, particles::Mask4>
[[gnu::always_inline]] inline particles::Double4 from_bits(B b) noexcept {
  return reinterpret_cast<particles::Double4>(b);
}

// ln x for a normal positive x (here tau = r^2/a^2 of a listed pair), within ~2 ulp:
// x = 2^e m with m in [1/sqrt 2, sqrt 2), ln m = 2 atanh f = 2 (f + f^3/3 + f^5/5 + ...),
// f = (m - 1)/(m + 1), |f| <= 0.172, the series to f^23 (the next term < 1e-18 of ln m);
// e ln 2 in two parts (ln2_hi has 32 significant bits: e ln2_hi is exact). Written here
// (not std::log) so that four lanes cost one evaluation: the logarithm was half of a
// sample's potential-energy sum (issue 14).
template <class Real>
[[gnu::always_inline]] inline Real log_positive(Real x) noexcept {
  const auto bits = bits_of(x);
  // The biased exponent as a double: 2^52 + k read from bits, minus 2^52 + 1023 (exact).
  Real e = from_bits((bits >> 52) | std::int64_t{0x4330000000000000}) - 4503599627371519.0;
  Real m = from_bits((bits & std::int64_t{0x000fffffffffffff}) | std::int64_t{0x3ff0000000000000});  // [1, 2)
  const auto big = m > 1.4142135623730951;
  m = pick(big, 0.5 * m, m);
  e = e + pick(big, Real{} + 1.0, Real{});
  const Real f = (m - 1.0) / (m + 1.0);
  const Real f2 = f * f;
  // 2 / (2k + 1), k = 11 .. 0 (Horner in f^2)
  Real series = Real{} + 2.0 / 23.0;
  series = series * f2 + 2.0 / 21.0;
  series = series * f2 + 2.0 / 19.0;
  series = series * f2 + 2.0 / 17.0;
  series = series * f2 + 2.0 / 15.0;
  series = series * f2 + 2.0 / 13.0;
  series = series * f2 + 2.0 / 11.0;
  series = series * f2 + 2.0 / 9.0;
  series = series * f2 + 2.0 / 7.0;
  series = series * f2 + 2.0 / 5.0;
  series = series * f2 + 2.0 / 3.0;
  series = series * f2 + 2.0;
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  return e * ln2_hi + (e * ln2_lo + f * series);
}
}  // namespace detail

class SplinePair {
 public:
  struct Params {
    double distance = 1;       // a, equilibrium distance
    double force = 1;          // f, force constant
    double cutoff_ratio = 2.1; // a_cut / a
    // Precomputed from the above by make().
    double a2 = 1, b2 = 1, cutoff2 = 1, inv_spline_width = 1, f_over_a = 1;
    double tau_b = 1, tau_c = 1;   // b^2/a^2, a_cut^2/a^2
    double kappa[5] = {1, 0, 0, 0, 0};  // k(tau) = sum kappa_n tau^n on [tau_b, tau_c]
    // The primitive P (see energy) as c_1 s + ... + c_6 s^6 + c_tau tau + c_ln ln tau, s = 1/tau:
    double power[7] = {0, 0, 0, 0, 0, 0, 0};  // c_k of s^k, k = 1..6 (c_0 unused)
    double tau_coefficient = 0, log_coefficient = 0;
    double energy_at_b = 0;        // U(b) / (f a)
    double primitive_at_cutoff = 0;  // P(tau_c), a constant of every U(r) on the spline branch
    double half_fa = 0.5, fa = 1;  // f a / 2, f a
    double b3 = 1, b6 = 1;         // tau_b^-3, tau_b^-6
    double spline_branch2 = 1;     // the least r^2 with r^2 / a^2 >= tau_b: energy's spline branch is r^2 >= this
  };
  // a > 0, f > 0, cutoff_ratio > (13/7)^(1/6).
  static Params make(double distance, double force, double cutoff_ratio = 2.1);

  explicit SplinePair(const Params& p) : p_(p) {}
  const Params& params() const { return p_; }
  double cutoff2() const { return p_.cutoff2; }

  // |F|/r (> 0 repulsive) from r^2; exactly 0 for r >= a_cut. Real = double, or
  // particles::Double2 for two pairs at once (the same formula).
  template <class Real>
  [[gnu::always_inline]] Real force_over_r(Real r2) const noexcept {
    const Real s = p_.a2 / r2;
    const Real s2 = s * s;
    const Real s4 = s2 * s2;
    const Real s7 = s4 * s2 * s;
    const Real w = 1.0 - square(clamp_unit((r2 - p_.b2) * p_.inv_spline_width));
    return p_.f_over_a * (w * w) * (s7 - s4);
  }
  // The same force for the cluster kernel (particles/cluster_pairs.hpp; a GCC vector of
  // doubles, 4 or 8 lanes): the clamp of u to [0, 1] by comparisons and blends (exact)
  // instead of clamp_unit's |x| arithmetic (within 2e-16 of u inside (0, 1)), so it differs
  // from force_over_r by rounding in the spline range b < r < a_cut only; exactly 0 for
  // r >= a_cut. (Tried: 1/r^2 from a float division and two Newton steps in place of the
  // double division: 30% slower, the kernel is not bound by the divider.)
  template <class Vector>
  [[gnu::always_inline]] Vector force_over_r_tile(Vector r2) const noexcept {
    const Vector zero = {}, one = zero + 1.0;
    const Vector s = p_.a2 / r2;
    const Vector s2 = s * s;
    const Vector s4 = s2 * s2;
    const Vector s7 = s4 * s2 * s;
    Vector u = (r2 - p_.b2) * p_.inv_spline_width;
    u = u > zero ? u : zero;
    u = u < one ? u : one;
    const Vector w = one - u * u;
    return p_.f_over_a * (w * w) * (s7 - s4);
  }
  // The spline factor k(r) from r^2.
  double spline(double r2) const noexcept {
    const double w = 1.0 - square(clamp_unit((r2 - p_.b2) * p_.inv_spline_width));
    return w * w;
  }
  // U(r) from r^2, closed form (see above); 0 for r >= a_cut. Real = double, or
  // particles::Double4 for four pairs (the same operations per lane: the same bits). No
  // branch: both branches of U are evaluated and the lane's one picked.
  template <class Real>
  [[gnu::always_inline]] Real energy(Real r2) const noexcept;
  // The primitive P(tau) of the spline branch from s = a^2/r^2 and tau = r^2/a^2.
  template <class Real>
  [[gnu::always_inline]] static Real primitive(const Params& p, Real s, Real tau) noexcept {
    Real poly = p.power[6] * s + p.power[5];
    poly = poly * s + p.power[4];
    poly = poly * s + p.power[3];
    poly = poly * s + p.power[2];
    poly = poly * s + p.power[1];
    return poly * s + (p.tau_coefficient * tau + p.log_coefficient * detail::log_positive(tau));
  }
  // energy() of four distances.
  template <class V>
    requires std::same_as<V, particles::Double4>
  [[gnu::always_inline]] V energy4(V r2) const noexcept {
    return energy(r2);
  }
  // The two branches of energy() alone, for a sum that sorts its pairs by branch
  // (particles::pair_energy_sum looks for these names): energy4_inner is the k = 1 branch
  // for r^2 < energy_branch2() and +0 beyond; energy4_outer the spline branch for r^2 <
  // a_cut^2 and +0 beyond. On its side of energy_branch2() each is energy() bit for bit
  // (the same operations).
  double energy_branch2() const noexcept { return p_.spline_branch2; }
  template <class V>
    requires std::same_as<V, particles::Double4>
  [[gnu::always_inline]] V energy4_inner(V r2) const noexcept {
    const V s = p_.a2 / r2;
    return detail::pick(r2 < p_.spline_branch2, inner_energy(s), V{});
  }
  template <class V>
    requires std::same_as<V, particles::Double4>
  [[gnu::always_inline]] V energy4_outer(V r2) const noexcept {
    const V s = p_.a2 / r2, tau = r2 / p_.a2;
    return detail::pick(r2 < p_.cutoff2, outer_energy(s, tau), V{});
  }

  // clamp(x, 0, 1) = (|x| - |x - 1| + 1)/2 without a branch (fabs is a bit mask): about
  // 40% of the Verlet candidates lie beyond the cut-off (x > 1) and 10% inside b (x < 0),
  // so a branch here is unpredictable (measured: ~30% of the pair-loop time). Exact at
  // both ends for x in [-inf, 2] (Sterbenz), within 2e-16 of x inside.
  template <class Real>
  [[gnu::always_inline]] static Real clamp_unit(Real x) noexcept {
    using particles::absolute;
    return 0.5 * (absolute(x) - absolute(x - 1.0) + 1.0);
  }
  template <class Real>
  [[gnu::always_inline]] static Real square(Real x) noexcept { return x * x; }

 private:
  // U on the spline branch from s = a^2/r^2 and tau = r^2/a^2.
  template <class Real>
  [[gnu::always_inline]] Real outer_energy(Real s, Real tau) const noexcept {
    return p_.half_fa * (p_.primitive_at_cutoff - primitive(p_, s, tau));
  }
  // U on the k = 1 branch from s: (1/2) int_tau^tau_b (t^-7 - t^-4) dt + U(b)
  // = (t^-6 - tb^-6)/12 - (t^-3 - tb^-3)/6 + U(b).
  template <class Real>
  [[gnu::always_inline]] Real inner_energy(Real s) const noexcept {
    const Real s3 = s * s * s;
    return p_.fa * (p_.energy_at_b + (s3 * s3 - p_.b6) * (1.0 / 12.0) - (s3 - p_.b3) * (1.0 / 6.0));
  }
  Params p_;
};

template <class Real>
[[gnu::always_inline]] inline Real SplinePair::energy(Real r2) const noexcept {
  const Real s = p_.a2 / r2, tau = r2 / p_.a2;
  const Real outer = outer_energy(s, tau);
  const Real inner = inner_energy(s);
  const Real zero{};
  return detail::pick(r2 < p_.cutoff2, detail::pick(tau >= p_.tau_b, outer, inner), zero);
}

// Proppant-proppant law (members of different discs): eq. (6) truncated at r = a, i.e.
// only its repulsive branch (the choice the paper makes for SPH, §2.2; see README):
//   force_over_r = (f/a)(s^7 - s^4) for r < a, 0 beyond;   U = fa/12 (s^6 - 2 s^3 + 1).
// The force is continuous (zero at r = a) and U(a) = 0.
class RepulsivePair {
 public:
  struct Params {
    double distance = 1, force = 1;
    double a2 = 1, f_over_a = 1, fa = 1;
  };
  static Params make(double distance, double force);
  explicit RepulsivePair(const Params& p) : p_(p) {}
  const Params& params() const { return p_; }
  double cutoff2() const { return p_.a2; }

  template <class Real>
  [[gnu::always_inline]] Real force_over_r(Real r2) const noexcept {
    const Real s = particles::maximum(Real(p_.a2 / r2), 1.0);  // s = 1 (r >= a) gives exactly 0
    const Real s2 = s * s;
    const Real s4 = s2 * s2;
    return p_.f_over_a * (s4 * s2 * s - s4);
  }
  double energy(double r2) const noexcept {
    if (r2 >= p_.a2) return 0.0;
    const double s = p_.a2 / r2;
    const double s3 = s * s * s;
    return p_.fa / 12.0 * (s3 * s3 - 2.0 * s3 + 1.0);
  }

 private:
  Params p_;
};

}  // namespace suspension::interactions
