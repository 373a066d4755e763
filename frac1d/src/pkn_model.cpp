// The semi-discrete PKN model (see pkn_model.hpp and frac1d/README.md): on the grid that
// pkn_layout.cpp lays out, the geometry of the faces, the cell fields, the face fluxes, the
// moving boundaries' speeds, the right-hand side, the root functions (screen-out) and the
// integrals and extremes the run reports.
#include "pkn_model.hpp"

#include <suspension/core/error.hpp>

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
// A tracked interface stops being tracked when the zone ahead of it is shorter than this
// fraction of l (the zone would otherwise collapse onto the tip).
constexpr double closing_zone_fraction = 1e-3;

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

std::vector<std::size_t> PknModel::speed_dependencies(int b) const {
  std::vector<std::size_t> cells;
  const auto add = [&](int i) {
    cells.push_back(volume_index(i));
    if (proppant_) cells.push_back(proppant_index(i));
  };
  if (b == zones() || !tracked(b)) {
    add(cells_ - 1);  // the front speed: the tip cell
  } else {
    // q/A at the interface face: the two cells on its sides (widths, viscosities), and
    // the inlet cell (w(0) sets the first face width when the face is face 1)
    const int f = interface_face(b);
    add(f - 1);
    add(f);
    if (f == 1 && cells_ > 2) add(0);
  }
  return cells;
}

void PknModel::geometry(const double* y) const {
  const int zones = this->zones();
  boundary_[0] = 0.0;
  for (int b = 1; b <= zones; ++b) boundary_[static_cast<std::size_t>(b)] = y[position_index(b)];
  for (int f = 0; f <= cells_; ++f) {
    const auto z = static_cast<std::size_t>(face_zone_[static_cast<std::size_t>(f)]);
    const double zeta = face_zeta_[static_cast<std::size_t>(f)];
    x_face_[static_cast<std::size_t>(f)] = boundary_[z] + zeta * (boundary_[z + 1] - boundary_[z]);
  }
  const double l = boundary_.back();
  for (int i = 0; i < cells_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    dx_[k] = x_face_[k + 1] - x_face_[k];
    x_centre_[k] = 0.5 * (x_face_[k] + x_face_[k + 1]);
    // Centre/mean on the tip asymptote; a function of the ratio of the distances to the tip
    // only (so fixed in time on the scaled grid).
    const double s_a = l - x_face_[k + 1], s_b = l - x_face_[k];
    shape_factor_[k] = s_b > s_a && s_b > 0.0 ? tip_shape_factor(std::max(s_a, 0.0), s_b) : 1.0;
  }
}

double PknModel::face_position(const double* y, int face) const {
  geometry(y);
  return x_face_[static_cast<std::size_t>(face)];
}

double PknModel::cell_position(const double* y, int i) const {
  geometry(y);
  return x_centre_[static_cast<std::size_t>(i)];
}

double PknModel::cell_concentration(const double* y, int i) const {
  geometry(y);
  return concentration(y, i);
}

double PknModel::concentration(const double* y, int i) const {
  if (!proppant_) return 0.0;
  // c = M/V, with V floored at the closed width's volume: a drained (closed) cell keeps a
  // defined concentration instead of 0/0 round-off. (geometry() set dx.)
  const double closed = area_factor_ * p_.closed_width * dx_[static_cast<std::size_t>(i)];
  return std::max(y[proppant_index(i)], 0.0) / std::max(y[volume_index(i)], closed);
}

void PknModel::cell_fields(const double* y) const {
  geometry(y);
  for (int i = 0; i < cells_; ++i) {
    const double v = std::max(y[volume_index(i)], 0.0);
    mean_width_[i] = v / (area_factor_ * dx_[i]);
    conc_[i] = concentration(y, i);
    mu_[i] = proppant_ ? p_.viscosity * p_.closure->relative_viscosity(conc_[i]) : p_.viscosity;
    // Point values at the centres: with the tip asymptote's shape while the front moves.
    centre_width_[i] = arrested_ ? mean_width_[i] : shape_factor_[i] * mean_width_[i];
  }
  // Face widths: w^3 (linear in the distance to a moving tip) interpolated between centres.
  face_width_[0] = inlet_width_from_fields(y);
  for (int f = 1; f < cells_; ++f) {
    const int i = f - 1, j = f;
    const double u = (x_face_[f] - x_centre_[i]) / (x_centre_[j] - x_centre_[i]);
    const double ci = std::pow(centre_width_[i], 3), cj = std::pow(centre_width_[j], 3);
    face_width_[f] = std::cbrt(ci + u * (cj - ci));
  }
  face_width_[cells_] = 0.0;
}

double PknModel::face_flux(int f) const {
  const int i = f - 1, j = f;
  const double dxc = x_centre_[j] - x_centre_[i];
  const double u = (x_face_[f] - x_centre_[i]) / dxc;
  // Half cells in series: the resistance int mu dx adds, so mu_face is length-weighted.
  // At an interface the viscosity jumps exactly at the face, and this is the exact series
  // resistance of the two half cells (the ghost-fluid flux of a jump on a face).
  const double mu_face = u * mu_[i] + (1.0 - u) * mu_[j];
  // q = -(pi E'/(128 mu)) w^3 w_x = -(pi E'/(384 mu)) w (w^3)_x: w^3 is linear at the
  // tip, so this two-point flux is exact on the tip asymptote and O(dx^2) inside.
  const double ci = std::pow(centre_width_[i], 3), cj = std::pow(centre_width_[j], 3);
  return -(pi * p_.plane_strain_modulus / (384.0 * mu_face)) * face_width_[f] * (cj - ci) / dxc;
}

double PknModel::tip_speed_from_fields() const {
  if (arrested_) return 0.0;
  const int tip = cells_ - 1;
  const double tip_length = dx_[tip];
  const double modulus = p_.plane_strain_modulus, h = p_.height, mu = mu_[tip];
  double w_scale = tip_face_factor * mean_width_[tip] / std::cbrt(tip_length);  // W
  if (leakoff_ && w_scale > 0.0) {
    // Two-term tip asymptote with Carter leak-off (README "Tip condition"): behind a tip
    // moving at V = E' W^3/(96 mu h), q = (pi h/4) V w + 4 h C_L sqrt(V s), and lubrication
    // gives w = W s^(1/3) (1 + a s^(1/6) - (15/8) a^2 s^(1/3) + ...), a = 3 beta/(14 W^4),
    // beta = 2048 mu h C_L sqrt(V)/(pi E'), i.e. a = k W^(-5/2). The cell mean
    // (3/4 + (2/3) a S^(1/6) - (9/8) a^2 S^(1/3)) W S^(1/3) fixes W (Newton).
    const double k = (3.0 / 14.0) * 2048.0 * mu * h * p_.leakoff_coefficient / (pi * modulus) *
                     std::sqrt(modulus / (96.0 * mu * h));
    const double s3 = std::cbrt(tip_length), s2 = std::sqrt(tip_length);
    const double w_mean = mean_width_[tip];
    double w = w_scale;
    for (int it = 0; it < 8; ++it) {
      const double f = 0.75 * w * s3 + (2.0 / 3.0) * k * std::pow(w, -1.5) * s2 -
                       (9.0 / 8.0) * k * k * std::pow(w, -4.0) * s3 * s3 - w_mean;
      const double df = 0.75 * s3 - k * std::pow(w, -2.5) * s2 + 4.5 * k * k * std::pow(w, -5.0) * s3 * s3;
      if (!(df > 0.25 * s3)) break;  // leak-off dominated: the expansion does not hold
      w -= f / df;
      if (!(w > 0.0)) { w = w_scale; break; }
    }
    w_scale = w;
  }
  return modulus * w_scale * w_scale * w_scale / (96.0 * mu * h);
}

void PknModel::speeds_from_fields(double* out) const {
  const int zones = this->zones();
  const double front = tip_speed_from_fields();
  const double l = boundary_.back();
  for (int b = 1; b < zones; ++b) {
    double speed = 0.0;
    if (arrested_) {
      speed = 0.0;
    } else if (tracked(b)) {
      // the slurry velocity at the interface face: a material point
      const int f = interface_face(b);
      speed = face_width_[f] > 0.0 ? face_flux(f) / (area_factor_ * face_width_[f]) : 0.0;
    } else {
      speed = boundary_[static_cast<std::size_t>(b)] / l * front;  // fixed x/l
    }
    out[b - 1] = speed;
  }
  out[zones - 1] = front;
}

void PknModel::speeds(const double* y, double* out) const {
  cell_fields(y);
  speeds_from_fields(out);
}

double PknModel::front_speed(const double* y) const {
  cell_fields(y);
  return tip_speed_from_fields();
}

double PknModel::inlet_width_from_fields(const double* y) const {
  // The inlet flux condition q(0) = q0 across the half cell in front of the first centre:
  //   w(0)^4 = w_0^4 + (512 mu q0 / (pi E')) x_0.
  const double w = std::max(y[volume_index(0)], 0.0) / (area_factor_ * dx_[0]) *
                   (arrested_ ? 1.0 : shape_factor_[0]);
  const double c = concentration(y, 0);
  const double mu = proppant_ ? p_.viscosity * p_.closure->relative_viscosity(c) : p_.viscosity;
  const double w4 = std::pow(w, 4) +
                    512.0 * mu * stage_.rate * x_centre_[0] / (pi * p_.plane_strain_modulus);
  return std::pow(std::max(w4, 0.0), 0.25);
}

double PknModel::inlet_width(const double* y) const {
  geometry(y);
  return inlet_width_from_fields(y);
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

void PknModel::rhs(double t, const double* y, double* ydot) const {
  cell_fields(y);
  std::vector<double>& s = speed_work_;
  s.resize(static_cast<std::size_t>(zones()));
  speeds_from_fields(s.data());
  rhs_from_fields(t, y, ydot, s.data());
}

void PknModel::rhs(double t, const double* y, double* ydot, const double* speeds) const {
  cell_fields(y);
  rhs_from_fields(t, y, ydot, speeds);
}

void PknModel::rhs_from_fields(double /*t*/, const double* y, double* ydot,
                               const double* speeds) const {
  const int zones = this->zones();
  // Face speeds: linear in the local coordinate between the zone's boundary speeds.
  for (int f = 0; f <= cells_; ++f) {
    const int z = face_zone_[f];
    const double zeta = face_zeta_[f];
    const double lo = z == 0 ? 0.0 : speeds[z - 1], hi = speeds[z];
    face_speed_[f] = (1.0 - zeta) * lo + zeta * hi;
  }
  // Fluid: relative flux F = q - v A through the moving faces.
  face_flux_[0] = stage_.rate;
  face_flux_[cells_] = 0.0;
  for (int f = 1; f < cells_; ++f) {
    if (packed(f - 1) || packed(f)) {
      face_flux_[f] = 0.0;
      continue;
    }
    face_flux_[f] = face_flux(f) - face_speed_[f] * area_factor_ * face_width_[f];
  }
  // Leak-off (Carter): int 2 h C_L / sqrt(theta) dx over the cell, exact for theta linear
  // between its faces (theta = 0 at the tip face):  2 h C_L dx 2 / (sqrt(th_a) + sqrt(th_b)).
  double leaked = 0.0;
  if (leakoff_) {
    const double scale = 2.0 * p_.height * p_.leakoff_coefficient;
    for (int i = 0; i < cells_; ++i) {
      const double ra = std::sqrt(exposure(y, i)), rb = std::sqrt(exposure(y, i + 1));
      const double integral = ra + rb > 0.0 ? 2.0 * dx_[i] / (ra + rb) : 0.0;
      const double signed_width = y[volume_index(i)] / (area_factor_ * dx_[i]);
      leak_[i] = packed(i) ? 0.0 : scale * integral * leakoff_factor(signed_width);
      leaked += leak_[i];
    }
    // Exposure: d theta/dt = 1 + v_f d theta/dx on the moving face, one-sided (towards the
    // tip, where the information comes from) second-order differences; first order next to
    // the tip (theta is linear there).
    for (int f = 0; f < cells_; ++f) {
      double slope;
      if (f + 2 <= cells_) {
        const double h0 = x_face_[f + 1] - x_face_[f], h1 = x_face_[f + 2] - x_face_[f + 1];
        const double a = exposure(y, f), b = exposure(y, f + 1), c = exposure(y, f + 2);
        // derivative at x_f of the parabola through the three faces
        slope = -(2.0 * h0 + h1) / (h0 * (h0 + h1)) * a + (h0 + h1) / (h0 * h1) * b -
                h0 / (h1 * (h0 + h1)) * c;
      } else if (f >= 1) {
        // next to the tip: the parabola through the faces either side (theta_tip = 0)
        const double h0 = x_face_[f] - x_face_[f - 1], h1 = x_face_[f + 1] - x_face_[f];
        const double a = exposure(y, f - 1), b = exposure(y, f), c = exposure(y, f + 1);
        slope = -h1 / (h0 * (h0 + h1)) * a + (h1 - h0) / (h0 * h1) * b + h0 / (h1 * (h0 + h1)) * c;
      } else {
        slope = (exposure(y, f + 1) - exposure(y, f)) / (x_face_[f + 1] - x_face_[f]);
      }
      ydot[exposure_index(f)] = 1.0 + face_speed_[f] * slope;
    }
  }
  for (int i = 0; i < cells_; ++i) {
    ydot[volume_index(i)] =
        packed(i) ? 0.0 : face_flux_[i] - face_flux_[i + 1] - (leakoff_ ? leak_[i] : 0.0);
  }
  // Proppant: upwind in the relative flux with a van Leer limited face value (bounded by
  // its neighbours, so advection makes no new extrema); blocked where the face is narrow.
  // Inside a zone of the front-tracking scheme c is smooth; at its tracked interfaces F = 0
  // up to round-off and the Newton iterates, so the jump is not smeared.
  if (proppant_) {
    const double c_in = stage_.concentration;
    prop_flux_[0] = packed(0) ? 0.0 : stage_.rate * c_in * blocking(face_width_[0]);
    prop_flux_[cells_] = 0.0;
    for (int f = 1; f < cells_; ++f) {
      const int i = f - 1, j = f;
      const double flux = face_flux_[f];
      // A tracked interface is a material surface: no proppant crosses it. (F is 0 there at
      // the solution; upwinding it would put a kink, d(cF)/dF = c_i or c_j, right where the
      // Newton iterates sit.)
      if (flux == 0.0 || packed(i) || packed(j) || tracked_face(f)) {
        prop_flux_[f] = 0.0;
        continue;
      }
      double upwind, centre, downwind;
      bool upwind_across = false;  // the upwind cell lies beyond an interface (another zone)
      if (flux > 0.0) {
        centre = conc_[i];
        upwind = i > 0 ? conc_[i - 1] : c_in;
        upwind_across = i > 0 && tracked_face(i);
        downwind = conc_[j];
      } else {
        centre = conc_[j];
        upwind = j + 1 < cells_ ? conc_[j + 1] : conc_[j];
        upwind_across = j + 1 < cells_ && tracked_face(j + 1);
        downwind = conc_[i];
      }
      const double a = centre - upwind, b = downwind - centre;
      double c_face;
      if (smooth_zones() && !leakoff_) {
        // Front tracking without leak-off: c is uniform inside a zone, so no limiter (van
        // Leer's has a kink at a = b = 0, i.e. in every uniform zone, which stalls Newton).
        // With leak-off c varies along the zone and the limiter stays (unlimited values went
        // negative on the graded tip cells at 800 cells; unlimited in the other zones only
        // moved the Carter case's order in l from 1.79/1.73 to 1.82/1.79, issue 17). The kappa = 1/3
        // upwind-biased reconstruction, third order on the uniform cells of a zone; next to
        // an interface the slope comes from the zone's own side (linear, second order).
        c_face = upwind_across ? centre + 0.5 * b : centre + a / 6.0 + b / 3.0;
      } else {
        c_face = centre + (a * b > 0.0 ? a * b / (a + b) : 0.0);  // MUSCL, van Leer limiter
      }
      prop_flux_[f] = flux * c_face * blocking(face_width_[f]);
    }
    for (int i = 0; i < cells_; ++i)
      ydot[proppant_index(i)] = packed(i) ? 0.0 : prop_flux_[i] - prop_flux_[i + 1];
    ydot[entered_index()] = prop_flux_[0];
  }
  for (int b = 1; b <= zones; ++b) ydot[position_index(b)] = arrested_ ? 0.0 : speeds[b - 1];
  if (leakoff_) ydot[leaked_index()] = leaked;
}

int PknModel::root_count(bool with_bridging) const {
  if (!proppant_) return 0;
  assert(!with_bridging || p_.bridging_factor > 0.0);
  return cells_ * (with_bridging ? 2 : 1) + (zones() - 1);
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
  // A tracked interface whose zone ahead closes up (e.g. the pad leaks off and the slurry
  // reaches the tip): below 1/1000 of l it is no longer tracked.
  const double l = boundary_.back();
  for (int b = 1; b < zones(); ++b)
    g[k++] = !tracked(b) || arrested_
                 ? 1.0
                 : (boundary_[static_cast<std::size_t>(b + 1)] - boundary_[static_cast<std::size_t>(b)]) / l -
                       closing_zone_fraction;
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
  geometry(y);
  // int sqrt(theta) dx for theta linear on a cell: (2/3) dx (a + sqrt(ab) + b)/(sqrt a + sqrt b)
  double total = 0.0;
  for (int i = 0; i < cells_; ++i) {
    const double a = exposure(y, i), b = exposure(y, i + 1);
    const double ra = std::sqrt(a), rb = std::sqrt(b);
    if (ra + rb > 0.0) total += (2.0 / 3.0) * dx_[i] * (a + ra * rb + b) / (ra + rb);
  }
  return 4.0 * p_.height * p_.leakoff_coefficient * total;
}

double PknModel::min_signed_width(const double* y) const {
  geometry(y);
  double w = std::numeric_limits<double>::infinity();
  for (int i = 0; i < cells_; ++i) w = std::min(w, y[volume_index(i)] / (area_factor_ * dx_[i]));
  return w;
}

std::pair<double, double> PknModel::signed_concentration_range(const double* y) const {
  if (!proppant_) return {0.0, 0.0};
  geometry(y);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i = 0; i < cells_; ++i) {
    const double closed = area_factor_ * p_.closed_width * dx_[i];
    const double c = y[proppant_index(i)] / std::max(y[volume_index(i)], closed);
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  return {lo, hi};
}

double PknModel::max_concentration(const double* y) const {
  geometry(y);
  double c = 0.0;
  for (int i = 0; i < cells_; ++i) c = std::max(c, concentration(y, i));
  return c;
}

double PknModel::proppant_above(const double* y, double c_hi) const {
  if (!proppant_) return 0.0;
  geometry(y);
  double m = 0.0;
  for (int i = 0; i < cells_; ++i)
    if (concentration(y, i) > c_hi) m += std::max(y[proppant_index(i)], 0.0);
  return m;
}

double PknModel::proppant_front(const double* y) const {
  if (!proppant_) return 0.0;
  geometry(y);
  const double l = boundary_.back();
  for (int i = cells_ - 1; i >= 0; --i) {
    const double c = concentration(y, i);
    if (c < front_concentration_) continue;
    if (i == cells_ - 1) return l;
    // A tracked interface on the face ahead: the front is sharp and sits on it.
    if (tracked_face(i + 1)) return x_face_[i + 1];
    const double cn = concentration(y, i + 1);
    const double u = (c - front_concentration_) / (c - cn);
    return x_centre_[i] + u * (x_centre_[i + 1] - x_centre_[i]);
  }
  return 0.0;
}

Profile PknModel::profile(double t, const double* y) const {
  std::vector<double> ydot(size_);
  rhs(t, y, ydot.data());  // fills the face fluxes, widths and speeds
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
    q[f] = face_flux_[f] + face_speed_[f] * area_factor_ * face_width_[f];
  q[0] = stage_.rate;
  for (std::size_t i = 0; i < n; ++i) {
    out.x[i] = x_centre_[i];
    out.width[i] = mean_width_[i];
    out.concentration[i] = conc_[i];
    out.net_pressure[i] = p_.plane_strain_modulus * mean_width_[i] / (2.0 * p_.height);
    out.flux[i] = 0.5 * (q[i] + q[i + 1]);
  }
  return out;
}

}  // namespace suspension::frac1d
