// A two-lane double vector (GCC/Clang vector extension; SSE2 on every x86-64, NEON on
// AArch64) for pair laws written once as templates over the real type:
//   template <class Real> Real force_over_r(Real r2) const;
// works for double and for Double2 (two pairs per evaluation: one divpd for two
// divisions). Only element-wise arithmetic, |x| and lane access are needed.
#pragma once

#include <cmath>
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

inline double maximum(double x, double y) noexcept { return x > y ? x : y; }
inline Double2 maximum(Double2 x, double y) noexcept {
  const Double2 yy = {y, y};
  const Mask2 greater = x > yy;
  return select(greater, x) + select(~greater, yy);
}

}  // namespace suspension::particles
