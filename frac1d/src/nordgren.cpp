// Nordgren's similarity solution by RK4 from the tip (see nordgren.hpp).
//
// With s = 1 - xi and T(s) = int_0^s f ds' (= int_xi^1 f), the similarity ODE
// (f^4)'' = f/5 - (4/5) xi f' integrates once (both sides vanish at the tip) to
//   4 f^3 df/ds = (4/5)(1 - s) f + T.
// In sigma = s^(1/3) the tip singularity disappears (f ~ 0.6^(1/3) sigma):
//   df/dsigma = (3 sigma^2 / f^2) ((1 - s)/5 + T/(4 f)),   dT/dsigma = 3 sigma^2 f,
// with the limit df/dsigma = 0.6^(1/3) at sigma = 0 (from f^3 ~ 0.6 s).
#include <suspension/frac1d/nordgren.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace suspension::frac1d {
namespace {

const double tip_slope = std::cbrt(0.6);  // f ~ tip_slope * sigma near the tip

struct Slope {
  double df, dtail;
};

Slope similarity_rhs(double sigma, double f, double tail) {
  if (sigma <= 0.0 || f <= 0.0) return {tip_slope, 0.0};
  const double s = sigma * sigma * sigma;
  const double ratio = sigma / f;  // finite: f ~ tip_slope * sigma
  return {3.0 * ratio * ratio * ((1.0 - s) / 5.0 + tail / (4.0 * f)), 3.0 * sigma * sigma * f};
}

}  // namespace

NordgrenSimilarity::NordgrenSimilarity(int steps) {
  assert(steps >= 10);
  const double h = 1.0 / steps;
  sigma_.resize(steps + 1);
  f_.resize(steps + 1);
  df_.resize(steps + 1);
  tail_.resize(steps + 1);
  dtail_.resize(steps + 1);
  double f = 0.0, tail = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double sigma = k * h;
    const Slope k1 = similarity_rhs(sigma, f, tail);
    sigma_[k] = sigma;
    f_[k] = f;
    tail_[k] = tail;
    df_[k] = k1.df;
    dtail_[k] = k1.dtail;
    if (k == steps) break;
    const Slope k2 = similarity_rhs(sigma + 0.5 * h, f + 0.5 * h * k1.df, tail + 0.5 * h * k1.dtail);
    const Slope k3 = similarity_rhs(sigma + 0.5 * h, f + 0.5 * h * k2.df, tail + 0.5 * h * k2.dtail);
    const Slope k4 = similarity_rhs(sigma + h, f + h * k3.df, tail + h * k3.dtail);
    f += h / 6.0 * (k1.df + 2.0 * k2.df + 2.0 * k3.df + k4.df);
    tail += h / 6.0 * (k1.dtail + 2.0 * k2.dtail + 2.0 * k3.dtail + k4.dtail);
  }
  f0_ = f_.back();
  integral_ = tail_.back();
}

double NordgrenSimilarity::length_constant() const {
  return std::pow(std::numbers::pi * integral_, -0.6);
}

double NordgrenSimilarity::width_constant() const {
  const double pj = std::numbers::pi * integral_;
  return f0_ * std::pow(1024.0 / (pj * pj), 0.2);
}

void NordgrenSimilarity::hermite(double sigma, double& f, double& tail) const {
  sigma = std::clamp(sigma, 0.0, 1.0);
  const std::size_t n = sigma_.size() - 1;
  const double h = 1.0 / static_cast<double>(n);
  std::size_t k = std::min(n - 1, static_cast<std::size_t>(sigma / h));
  const double u = (sigma - sigma_[k]) / h;
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  f = h00 * f_[k] + h10 * h * df_[k] + h01 * f_[k + 1] + h11 * h * df_[k + 1];
  tail = h00 * tail_[k] + h10 * h * dtail_[k] + h01 * tail_[k + 1] + h11 * h * dtail_[k + 1];
}

double NordgrenSimilarity::profile(double xi) const {
  double f, tail;
  hermite(std::cbrt(std::clamp(1.0 - xi, 0.0, 1.0)), f, tail);
  return f;
}

double NordgrenSimilarity::tail_integral(double xi) const {
  double f, tail;
  hermite(std::cbrt(std::clamp(1.0 - xi, 0.0, 1.0)), f, tail);
  return tail;
}

double NordgrenSimilarity::max_first_integral_residual() const {
  // r(s) = -(f^4)_s + (4/5)(1 - s) f + T relative to the size of its terms, with
  // (f^4)_s = (f^4)_sigma / (3 sigma^2) from a 5-point central difference of the table,
  // on sigma >= 0.1 (closer to the tip the difference quotient of f^4 ~ sigma^4 itself is
  // the larger error); plus the tip asymptote f/(0.6^(1/3) sigma) -> 1 at the first node.
  double worst = std::abs(f_[1] / (tip_slope * sigma_[1]) - 1.0);
  const double h = sigma_[1] - sigma_[0];
  for (std::size_t k = 2; k + 2 < sigma_.size(); ++k) {
    const double sigma = sigma_[k];
    if (sigma < 0.1) continue;
    const double s = sigma * sigma * sigma;
    const auto p4 = [&](std::size_t j) { return std::pow(f_[j], 4); };
    const double d4 = (p4(k - 2) - 8.0 * p4(k - 1) + 8.0 * p4(k + 1) - p4(k + 2)) /
                      (12.0 * h) / (3.0 * sigma * sigma);
    const double storage = 0.8 * (1.0 - s) * f_[k];
    const double r = -d4 + storage + tail_[k];
    worst = std::max(worst, std::abs(r) / (std::abs(d4) + storage + tail_[k]));
  }
  return worst;
}

NordgrenSimilarity::Scales NordgrenSimilarity::scales(double modulus, double rate,
                                                      double viscosity, double height,
                                                      double t) const {
  const double pj = std::numbers::pi * integral_;
  const double b = std::pow(modulus * rate * rate * rate /
                                (2.0 * viscosity * std::pow(height, 4)), 0.2) *
                   std::pow(pj, -0.6);
  const double a = std::pow(2.0 * viscosity * rate * rate / (modulus * height), 0.2) *
                   std::pow(1024.0 / (pj * pj), 0.2);
  return {b * std::pow(t, 0.8), a * std::pow(t, 0.2)};
}

double NordgrenSimilarity::length(double modulus, double rate, double viscosity, double height,
                                  double t) const {
  return scales(modulus, rate, viscosity, height, t).length;
}

double NordgrenSimilarity::inlet_width(double modulus, double rate, double viscosity,
                                       double height, double t) const {
  return scales(modulus, rate, viscosity, height, t).width_scale * f0_;
}

}  // namespace suspension::frac1d
