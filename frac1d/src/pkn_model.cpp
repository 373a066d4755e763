// The semi-discrete PKN model (see pkn_model.hpp and frac1d/README.md).
#include "pkn_model.hpp"

#include <suspension/common/error.hpp>
#include <suspension/frac1d/nordgren.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace suspension::frac1d {
namespace {

constexpr double pi = std::numbers::pi;
// Tip cell of length S carrying w = W s^(1/3) (s: distance to the tip): mean width
// (3/4) W S^(1/3); so W = (4/3) w_mean S^(-1/3).
constexpr double tip_face_factor = 4.0 / 3.0;

// Centre width / mean width of a cell [s_a, s_b] (distances to the tip) on which
// w ~ s^(1/3): the tip asymptote's shape. 1.058 in the tip cell, 1.004 in the next, and
// 1 + O((ds/s)^2) further in (where the profile is smooth and any O(ds^2) choice is as good).
double tip_shape_factor(double s_a, double s_b) {
  const double mean = 0.75 * (std::pow(s_b, 4.0 / 3.0) - std::pow(s_a, 4.0 / 3.0)) / (s_b - s_a);
  return std::cbrt(0.5 * (s_a + s_b)) / mean;
}

double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

PknModel::PknModel(const Params& params)
    : p_(params),
      cells_(params.cells),
      proppant_(params.has_proppant()),
      leakoff_(params.has_leakoff()),
      stride_(1 + (proppant_ ? 1 : 0) + (leakoff_ ? 1 : 0)),
      cell_offset_(proppant_ ? 1 : 0),
      area_factor_(pi * params.height / 4.0),
      front_concentration_(params.front_concentration()) {
  p_.validate();
  length_index_ = cell_offset_ + stride_ * static_cast<std::size_t>(cells_);
  size_ = length_index_ + 1 + (leakoff_ ? 1 : 0);
  // Cell block i couples to blocks i - behind .. i + ahead: widths and viscosities of the
  // neighbours (1), the limiter's second neighbour (2), theta's one-sided stencil (2 ahead).
  const long behind = proppant_ ? 2 : 1;
  const long ahead = (proppant_ || leakoff_) ? 2 : 1;
  const long block = static_cast<long>(stride_);
  lower_ = (behind + 1) * block - 1;
  upper_ = (ahead + 1) * block - 1;
  // Uniform cells on xi in [0, 1].
  const auto n = static_cast<std::size_t>(cells_);
  xi_face_.resize(n + 1);
  xi_centre_.resize(n);
  dxi_.resize(n);
  for (std::size_t f = 0; f <= n; ++f) xi_face_[f] = static_cast<double>(f) / cells_;
  for (std::size_t i = 0; i < n; ++i) {
    xi_centre_[i] = 0.5 * (xi_face_[i] + xi_face_[i + 1]);
    dxi_[i] = xi_face_[i + 1] - xi_face_[i];
  }
  shape_factor_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    shape_factor_[i] = tip_shape_factor(1.0 - xi_face_[i + 1], 1.0 - xi_face_[i]);
  packed_.assign(n, 0);
  for (auto* v : {&mean_width_, &centre_width_, &conc_, &mu_, &leak_}) v->assign(n, 0.0);
  for (auto* v : {&face_flux_, &face_width_, &prop_flux_}) v->assign(n + 1, 0.0);
  stage_ = p_.schedule.front();
}

void PknModel::initial_state(double t0, std::vector<double>& y) {
  y.assign(size_, 0.0);
  const Stage& first = p_.schedule.front();
  const double c0 = proppant_ ? first.concentration : 0.0;
  const double mu = p_.viscosity * p_.closure->relative_viscosity(c0);
  const double q0 = first.rate, modulus = p_.plane_strain_modulus, h = p_.height;
  const NordgrenSimilarity similarity;
  const auto scale = similarity.scales(modulus, q0, mu, h, t0);
  const double injected = q0 * t0;
  // Nordgren's storage vertex (l ~ t^4/5) holds until the front would outrun Carter's
  // leak-off vertex (l ~ t^1/2); a fracture cannot recede, so the valid start is the shorter.
  const double carter_length =
      leakoff_ ? q0 * std::sqrt(t0) / (pi * p_.leakoff_coefficient * h) : 0.0;
  carter_start_ = leakoff_ && carter_length < scale.length;
  double l0 = 0.0;
  std::vector<double> volume(static_cast<std::size_t>(cells_));
  if (!carter_start_) {
    l0 = scale.length;
    for (int i = 0; i < cells_; ++i)
      volume[i] = area_factor_ * scale.width_scale * l0 *
                  (similarity.tail_integral(xi_face_[i]) - similarity.tail_integral(xi_face_[i + 1]));
  } else {
    // Large leak-off: q = q0 (1 - (2/pi) asin xi), so
    //   w^4 = (512 mu q0 l/(pi E')) g(xi),  g = (2/pi)(xi asin xi + sqrt(1 - xi^2)) - xi,
    // w(0) = 4 (4 mu q0^2/(pi^3 E' C_L h))^(1/4) t^(1/8) (REFERENCES.md section 2).
    l0 = carter_length;
    const double amplitude = 512.0 * mu * q0 * l0 / (pi * modulus);
    const auto width = [&](double xi) {
      const double g = (2.0 / pi) * (xi * std::asin(xi) + std::sqrt(std::max(1.0 - xi * xi, 0.0))) - xi;
      return std::pow(std::max(amplitude * g, 0.0), 0.25);
    };
    // 8-point Gauss-Legendre on 16 sub-intervals per cell (w ~ (1 - xi)^(3/8) at the tip:
    // ~1e-6 relative there, far below what the first steps change).
    static const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
    static const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                 0.1012285362903763};
    for (int i = 0; i < cells_; ++i) {
      double sum = 0.0;
      const int pieces = 16;
      for (int k = 0; k < pieces; ++k) {
        const double a = xi_face_[i] + dxi_[i] * k / pieces, b = a + dxi_[i] / pieces;
        const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
        for (int g = 0; g < 4; ++g)
          sum += gw[g] * half * (width(mid - gx[g] * half) + width(mid + gx[g] * half));
      }
      volume[i] = area_factor_ * l0 * sum;
    }
  }
  double stored = 0.0;
  for (double v : volume) stored += v;
  // Nordgren stores everything injected (the similarity integral is good to ~1e-10: make it
  // exact); Carter's vertex has leaked the rest.
  const double fracture = carter_start_ ? stored : injected;
  for (int i = 0; i < cells_; ++i) {
    y[volume_index(i)] = volume[i] * fracture / stored;
    if (proppant_) y[proppant_index(i)] = c0 * y[volume_index(i)];
  }
  y[length_index_] = l0;
  if (proppant_) y[entered_index()] = c0 * fracture;
  if (leakoff_) {
    y[leaked_index()] = injected - fracture;
    // Exposure time: tau(x) = t0 (x/l0)^(5/4) on Nordgren's path, t0 (x/l0)^2 on Carter's.
    const double power = carter_start_ ? 2.0 : 1.25;
    for (int f = 0; f < cells_; ++f)
      y[exposure_index(f)] = t0 * (1.0 - std::pow(xi_face_[f], power));
  }
}

double PknModel::cell_concentration(const double* y, int i) const {
  if (!proppant_) return 0.0;
  // c = M/V, with V floored at the closed width's volume: a drained (closed) cell keeps a
  // defined concentration instead of 0/0 round-off.
  const double closed = area_factor_ * p_.closed_width * y[length_index_] * dxi_[i];
  return std::max(y[proppant_index(i)], 0.0) / std::max(y[volume_index(i)], closed);
}

void PknModel::cell_fields(const double* y) const {
  const double l = y[length_index_];
  for (int i = 0; i < cells_; ++i) {
    const double v = std::max(y[volume_index(i)], 0.0);
    mean_width_[i] = v / (area_factor_ * l * dxi_[i]);
    conc_[i] = cell_concentration(y, i);
    mu_[i] = proppant_ ? p_.viscosity * p_.closure->relative_viscosity(conc_[i]) : p_.viscosity;
    // Point values at the centres: with the tip asymptote's shape while the front moves.
    centre_width_[i] = arrested_ ? mean_width_[i] : shape_factor_[i] * mean_width_[i];
  }
  // Face widths: w^3 (linear in the distance to a moving tip) interpolated between centres.
  face_width_[0] = inlet_width(y);
  for (int f = 1; f < cells_; ++f) {
    const int i = f - 1, j = f;
    const double u = (xi_face_[f] - xi_centre_[i]) / (xi_centre_[j] - xi_centre_[i]);
    const double ci = std::pow(centre_width_[i], 3), cj = std::pow(centre_width_[j], 3);
    face_width_[f] = std::cbrt(ci + u * (cj - ci));
  }
  face_width_[cells_] = 0.0;
}

double PknModel::front_speed(const double* y) const {
  if (arrested_) return 0.0;
  const int tip = cells_ - 1;
  const double l = y[length_index_];
  const double tip_length = l * dxi_[tip];
  const double w_mean = std::max(y[volume_index(tip)], 0.0) / (area_factor_ * tip_length);
  const double mu =
      proppant_ ? p_.viscosity * p_.closure->relative_viscosity(cell_concentration(y, tip))
                : p_.viscosity;
  const double w_scale = tip_face_factor * w_mean / std::cbrt(tip_length);  // W
  return p_.plane_strain_modulus * w_scale * w_scale * w_scale / (96.0 * mu * p_.height);
}

double PknModel::inlet_width(const double* y) const {
  // The inlet flux condition q(0) = q0 across the half cell in front of the first centre:
  //   w(0)^4 = w_0^4 + (512 mu q0 / (pi E')) x_0.
  const double l = y[length_index_];
  const double w = std::max(y[volume_index(0)], 0.0) / (area_factor_ * l * dxi_[0]) *
                   (arrested_ ? 1.0 : shape_factor_[0]);
  const double c = cell_concentration(y, 0);
  const double mu = proppant_ ? p_.viscosity * p_.closure->relative_viscosity(c) : p_.viscosity;
  const double w4 = std::pow(w, 4) +
                    512.0 * mu * stage_.rate * xi_centre_[0] * l / (pi * p_.plane_strain_modulus);
  return std::pow(std::max(w4, 0.0), 0.25);
}

double PknModel::blocking(double width) const {
  if (p_.bridging_factor <= 0.0) return 1.0;  // bridging switched off
  const double r = width / (p_.bridging_factor * p_.proppant_diameter);
  return smoothstep((r - 1.0) / p_.bridging_ramp);
}

double PknModel::leakoff_factor(double mean_width) const {
  // 1 - exp(-w/w_closed): 1 to within e^-10 once w > 10 w_closed, linear at w -> 0 so a
  // draining cell empties exponentially, and continued linearly below zero (a restoring
  // term) so that a Newton iterate or BDF predictor that overshoots below an empty cell is
  // pushed back, instead of meeting a flat right-hand side.
  const double x = mean_width / p_.closed_width;
  return x >= 0.0 ? -std::expm1(-x) : x;
}

void PknModel::rhs(double /*t*/, const double* y, double* ydot, double lambda) const {
  const double l = y[length_index_];
  const double modulus = p_.plane_strain_modulus;
  cell_fields(y);
  // Fluid: relative flux F = q - xi l' A through the moving faces.
  face_flux_[0] = stage_.rate;
  face_flux_[cells_] = 0.0;
  for (int f = 1; f < cells_; ++f) {
    const int i = f - 1, j = f;
    if (packed(i) || packed(j)) {
      face_flux_[f] = 0.0;
      continue;
    }
    const double dxc = xi_centre_[j] - xi_centre_[i];
    const double u = (xi_face_[f] - xi_centre_[i]) / dxc;
    // Half cells in series: the resistance int mu dx adds, so mu_face is length-weighted.
    const double mu_face = u * mu_[i] + (1.0 - u) * mu_[j];
    // q = -(pi E'/(128 mu)) w^3 w_x = -(pi E'/(384 mu)) w (w^3)_x: w^3 is linear at the
    // tip, so this two-point flux is exact on the tip asymptote and O(dx^2) inside.
    const double ci = std::pow(centre_width_[i], 3), cj = std::pow(centre_width_[j], 3);
    const double q = -(pi * modulus / (384.0 * mu_face)) * face_width_[f] * (cj - ci) / (l * dxc);
    face_flux_[f] = q - xi_face_[f] * lambda * area_factor_ * face_width_[f];
  }
  // Leak-off (Carter): int 2 h C_L / sqrt(theta) dx over the cell, exact for theta linear
  // between its faces (theta = 0 at the tip face):  2 h C_L dx 2 / (sqrt(th_a) + sqrt(th_b)).
  double leaked = 0.0;
  if (leakoff_) {
    const double scale = 2.0 * p_.height * p_.leakoff_coefficient;
    for (int i = 0; i < cells_; ++i) {
      const double ra = std::sqrt(exposure(y, i)), rb = std::sqrt(exposure(y, i + 1));
      const double integral = ra + rb > 0.0 ? 2.0 * l * dxi_[i] / (ra + rb) : 0.0;
      const double signed_width = y[volume_index(i)] / (area_factor_ * l * dxi_[i]);
      leak_[i] = packed(i) ? 0.0 : scale * integral * leakoff_factor(signed_width);
      leaked += leak_[i];
    }
    // Exposure: d theta/dt = 1 + (xi l'/l) d theta/dxi, one-sided (towards the tip, where
    // the information comes from) second-order differences; first order next to the tip
    // (theta is linear there).
    for (int f = 0; f < cells_; ++f) {
      double slope;
      if (f + 2 <= cells_) {
        const double h0 = xi_face_[f + 1] - xi_face_[f], h1 = xi_face_[f + 2] - xi_face_[f + 1];
        const double a = exposure(y, f), b = exposure(y, f + 1), c = exposure(y, f + 2);
        // derivative at xi_f of the parabola through the three faces
        slope = -(2.0 * h0 + h1) / (h0 * (h0 + h1)) * a + (h0 + h1) / (h0 * h1) * b -
                h0 / (h1 * (h0 + h1)) * c;
      } else {
        slope = (exposure(y, f + 1) - exposure(y, f)) / (xi_face_[f + 1] - xi_face_[f]);
      }
      ydot[exposure_index(f)] = 1.0 + xi_face_[f] * lambda / l * slope;
    }
  }
  for (int i = 0; i < cells_; ++i) {
    ydot[volume_index(i)] =
        packed(i) ? 0.0 : face_flux_[i] - face_flux_[i + 1] - (leakoff_ ? leak_[i] : 0.0);
  }
  // Proppant: upwind in the relative flux with a van Leer limited face value (bounded by
  // its neighbours, so advection makes no new extrema); blocked where the face is narrow.
  if (proppant_) {
    const double c_in = stage_.concentration;
    prop_flux_[0] = packed(0) ? 0.0 : stage_.rate * c_in * blocking(face_width_[0]);
    prop_flux_[cells_] = 0.0;
    for (int f = 1; f < cells_; ++f) {
      const int i = f - 1, j = f;
      const double flux = face_flux_[f];
      if (flux == 0.0 || packed(i) || packed(j)) {
        prop_flux_[f] = 0.0;
        continue;
      }
      double upwind, centre, downwind;
      if (flux > 0.0) {
        centre = conc_[i];
        upwind = i > 0 ? conc_[i - 1] : c_in;
        downwind = conc_[j];
      } else {
        centre = conc_[j];
        upwind = j + 1 < cells_ ? conc_[j + 1] : conc_[j];
        downwind = conc_[i];
      }
      const double a = centre - upwind, b = downwind - centre;
      const double c_face = centre + (a * b > 0.0 ? a * b / (a + b) : 0.0);
      prop_flux_[f] = flux * c_face * blocking(face_width_[f]);
    }
    for (int i = 0; i < cells_; ++i)
      ydot[proppant_index(i)] = packed(i) ? 0.0 : prop_flux_[i] - prop_flux_[i + 1];
    ydot[entered_index()] = prop_flux_[0];
  }
  ydot[length_index_] = arrested_ ? 0.0 : lambda;
  if (leakoff_) ydot[leaked_index()] = leaked;
}

int PknModel::root_count(bool with_bridging) const {
  if (!proppant_) return 0;
  assert(!with_bridging || p_.bridging_factor > 0.0);
  return cells_ * (with_bridging ? 2 : 1);
}

void PknModel::roots(const double* y, double* g, bool with_bridging) const {
  cell_fields(y);
  assert(!with_bridging || p_.bridging_factor > 0.0);
  int k = 0;
  if (with_bridging) {
    // Bridging: proppant present (c >= c_front on either side) at a face where the passing
    // factor B has fallen to 1/2, i.e. w <= (1 + ramp/2) k d_p.
    const double narrow = 1.0 + 0.5 * p_.bridging_ramp;
    const double dk = p_.bridging_factor * p_.proppant_diameter;
    for (int f = 0; f < cells_; ++f) {
      const double present = f == 0 ? std::max(stage_.concentration, conc_[0])
                                    : std::max(conc_[f - 1], conc_[f]);
      g[k++] = std::max(face_width_[f] / dk - narrow,
                        (front_concentration_ - present) / front_concentration_);
    }
  }
  for (int i = 0; i < cells_; ++i)
    g[k++] = packed(i) ? 1.0 : (p_.max_concentration - conc_[i]) / p_.max_concentration;
}

double PknModel::fracture_volume(const double* y) const {
  double v = 0.0;
  for (int i = 0; i < cells_; ++i) v += y[volume_index(i)];
  return v;
}

double PknModel::fracture_proppant(const double* y) const {
  if (!proppant_) return 0.0;
  double m = 0.0;
  for (int i = 0; i < cells_; ++i) m += y[proppant_index(i)];
  return m;
}

double PknModel::exposure(const double* y, int face) const {
  return face >= cells_ ? 0.0 : std::max(y[exposure_index(face)], 0.0);
}

double PknModel::leaked_volume_from_exposure(const double* y) const {
  if (!leakoff_) return 0.0;
  // int sqrt(theta) dx for theta linear on a cell: (2/3) dx (a + sqrt(ab) + b)/(sqrt a + sqrt b)
  const double l = y[length_index_];
  double total = 0.0;
  for (int i = 0; i < cells_; ++i) {
    const double a = exposure(y, i), b = exposure(y, i + 1);
    const double ra = std::sqrt(a), rb = std::sqrt(b);
    if (ra + rb > 0.0) total += (2.0 / 3.0) * l * dxi_[i] * (a + ra * rb + b) / (ra + rb);
  }
  return 4.0 * p_.height * p_.leakoff_coefficient * total;
}

double PknModel::min_signed_width(const double* y) const {
  const double l = y[length_index_];
  double w = std::numeric_limits<double>::infinity();
  for (int i = 0; i < cells_; ++i)
    w = std::min(w, y[volume_index(i)] / (area_factor_ * l * dxi_[i]));
  return w;
}

std::pair<double, double> PknModel::signed_concentration_range(const double* y) const {
  if (!proppant_) return {0.0, 0.0};
  const double l = y[length_index_];
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i = 0; i < cells_; ++i) {
    const double closed = area_factor_ * p_.closed_width * l * dxi_[i];
    const double c = y[proppant_index(i)] / std::max(y[volume_index(i)], closed);
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  return {lo, hi};
}

double PknModel::max_concentration(const double* y) const {
  double c = 0.0;
  for (int i = 0; i < cells_; ++i) c = std::max(c, cell_concentration(y, i));
  return c;
}

double PknModel::proppant_front(const double* y) const {
  if (!proppant_) return 0.0;
  const double l = y[length_index_];
  for (int i = cells_ - 1; i >= 0; --i) {
    const double c = cell_concentration(y, i);
    if (c < front_concentration_) continue;
    if (i == cells_ - 1) return l;
    const double cn = cell_concentration(y, i + 1);
    const double u = (c - front_concentration_) / (c - cn);
    return l * (xi_centre_[i] + u * (xi_centre_[i + 1] - xi_centre_[i]));
  }
  return 0.0;
}

Profile PknModel::profile(double t, const double* y) const {
  std::vector<double> ydot(size_);
  const double lambda = front_speed(y);
  rhs(t, y, ydot.data(), lambda);  // fills the face fluxes and widths
  Profile out;
  out.time = t;
  out.length = y[length_index_];
  const auto n = static_cast<std::size_t>(cells_);
  out.x.resize(n);
  out.width.resize(n);
  out.concentration.resize(n);
  out.net_pressure.resize(n);
  out.flux.resize(n);
  std::vector<double> q(n + 1);
  for (std::size_t f = 0; f <= n; ++f)
    q[f] = face_flux_[f] + xi_face_[f] * lambda * area_factor_ * face_width_[f];
  q[0] = stage_.rate;
  for (std::size_t i = 0; i < n; ++i) {
    out.x[i] = xi_centre_[i] * out.length;
    out.width[i] = mean_width_[i];
    out.concentration[i] = conc_[i];
    out.net_pressure[i] = p_.plane_strain_modulus * mean_width_[i] / (2.0 * p_.height);
    out.flux[i] = 0.5 * (q[i] + q[i + 1]);
  }
  return out;
}

}  // namespace suspension::frac1d
