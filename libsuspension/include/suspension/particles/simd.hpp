// A two-lane double vector (GCC/Clang vector extension; SSE2 on every x86-64, NEON on
// AArch64) for pair laws written once as templates over the real type:
//   template <class Real> Real force_over_r(Real r2) const;
// works for double and for Double2 (two pairs per evaluation: one divpd for two
// divisions). Only element-wise arithmetic, |x| and lane access are needed.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>

namespace suspension::particles {

using Double2 = double __attribute__((vector_size(16)));
using Mask2 = std::int64_t __attribute__((vector_size(16)));

inline double absolute(double x) noexcept { return std::fabs(x); }
inline Double2 absolute(Double2 x) noexcept {
  return reinterpret_cast<Double2>(reinterpret_cast<Mask2>(x) & Mask2{0x7fffffffffffffffLL, 0x7fffffffffffffffLL});
}
// `value` where `mask` is set (all ones), 0 elsewhere.
inline Double2 select(Mask2 mask, Double2 value) noexcept {
  return reinterpret_cast<Double2>(reinterpret_cast<Mask2>(value) & mask);
}

// Unaligned 16-byte load and store (movupd) of two consecutive doubles.
inline Double2 load2(const double* p) noexcept {
  Double2 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, Double2 v) noexcept { __builtin_memcpy(p, &v, sizeof v); }

inline double maximum(double x, double y) noexcept { return x > y ? x : y; }
inline Double2 maximum(Double2 x, double y) noexcept {
  const Double2 yy = {y, y};
  const Mask2 greater = x > yy;
  return select(greater, x) + select(~greater, yy);
}

// Four lanes, for the pair loop compiled twice (pair_forces.hpp): with AVX2 one ymm
// register, in the baseline x86-64 build two SSE2 registers (GCC lowers the vector
// extension element-wise: the same IEEE operations, so the same bits either way; no
// FMA is enabled in either, so no contraction can change them). The helpers are
// templates, instantiated only where the 4-lane loop is (src/methods/pd, compiled with
// -Wno-psabi: everything is inlined, no 32-byte vector crosses a call).
using Double4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));

template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V absolute(V x) noexcept {
  const std::int64_t m = 0x7fffffffffffffffLL;
  return reinterpret_cast<V>(reinterpret_cast<Mask4>(x) & Mask4{m, m, m, m});
}
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V select(Mask4 mask, V value) noexcept {
  return reinterpret_cast<V>(reinterpret_cast<Mask4>(value) & mask);
}
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V maximum(V x, double y) noexcept {
  const V yy = {y, y, y, y};
  const Mask4 greater = x > yy;
  return select(greater, x) + select(~greater, yy);
}

}  // namespace suspension::particles
