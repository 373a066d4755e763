// The Lucy weighting function of the seed paper (§2.2, ref. [26]), in 2D:
//
//   w(r) = 5 / (pi a_cut^2) (1 + 3 r/a_cut) (1 - r/a_cut)^3,   0 <= r <= a_cut,
//
// written as w(r) = (sigma / h^2) W(q) with q = r/h, h = a_cut (the support radius, the
// paper's "smoothing length", a_cut = 2.5 a in §3) and the 2D normalisation sigma = 5/pi:
//
//   W(q)     = (1 + 3q)(1 - q)^3,        dW/dq = -12 q (1 - q)^2,       0 <= q < 1.
//
// The dimensionless form is LucyKernel; SmoothingKernel applies the h scaling once
// (SWIFT kernel_hydro.h style). Properties (tests/sph/test_kernel.cpp): the 2D integral
// 2 pi int_0^h w(r) r dr = 1, w >= 0, w' <= 0, w(h) = w'(h) = 0, w'(0) = 0.
//
// The pair loops need the gradient divided by r, which for Lucy is free of a division:
//   (1/r) dw/dr = -(12 sigma / h^4) (1 - q)^2.
#pragma once

#include <algorithm>
#include <numbers>

namespace suspension::sph {

struct LucyKernel {
  static constexpr double normalisation_2d = 5.0 / std::numbers::pi;  // sigma

  // W(q) for q >= 0 (0 for q >= 1).
  static constexpr double value(double q) noexcept {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    return (1.0 + 3.0 * q) * t * t * t;
  }
  // dW/dq (<= 0; 0 for q >= 1).
  static constexpr double derivative(double q) noexcept {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    return -12.0 * q * t * t;
  }
};

// The kernel at support radius h (= a_cut): w(r) and (1/r) dw/dr.
class SmoothingKernel {
 public:
  SmoothingKernel() = default;
  explicit SmoothingKernel(double support)
      : h_(support),
        inv_h_(1.0 / support),
        value_scale_(LucyKernel::normalisation_2d / (support * support)),
        gradient_scale_(12.0 * LucyKernel::normalisation_2d / (support * support * support * support)) {}

  double support() const noexcept { return h_; }
  double support2() const noexcept { return h_ * h_; }
  double inv_support() const noexcept { return inv_h_; }

  // w(r) (1/length^2).
  double value(double r) const noexcept { return value_scale_ * LucyKernel::value(r * inv_h_); }
  // w(0): the self term of the density sum.
  double self_value() const noexcept { return value_scale_; }
  // dw/dr (<= 0).
  double derivative(double r) const noexcept {
    return value_scale_ * inv_h_ * LucyKernel::derivative(r * inv_h_);
  }
  // -(1/r) dw/dr >= 0 (the positive gradient magnitude per unit separation), from r.
  // Branch-free (0 beyond h), so that the pair loops need no cut-off test.
  double gradient_over_r(double r) const noexcept {
    const double t = std::max(1.0 - r * inv_h_, 0.0);
    return gradient_scale_ * t * t;
  }
  // w(r), branch-free (0 beyond h): the density pass.
  double value_clamped(double r) const noexcept {
    const double q = std::min(r * inv_h_, 1.0), t = 1.0 - q;
    return value_scale_ * (1.0 + 3.0 * q) * t * t * t;
  }
  // w(r) from r (no range check beyond W's).
  double value_scale() const noexcept { return value_scale_; }
  double gradient_scale() const noexcept { return gradient_scale_; }

 private:
  double h_ = 1, inv_h_ = 1, value_scale_ = 0, gradient_scale_ = 0;
};

}  // namespace suspension::sph
