// The semi-discrete PKN model of frac1d: finite volumes on the scaled coordinate
// xi = x/l(t) in [0, 1], plus the front position l(t) (issue 4; frac1d/README.md).
//
// Equations (SI; one wing, fixed height h, elliptic cross-section of maximum width w):
//   p = E' w/(2h),  A = pi h w/4,  q = -(pi h w^3/(64 mu_s(c))) dp/dx = -(pi E'/(512 mu_s)) d(w^4)/dx
//   dA/dt + dq/dx + q_L = 0,         q_L = 2 h C_L / sqrt(t - tau(x))   (Carter)
//   d(cA)/dt + d(cq)/dx = 0,         mu_s(c) = mu0 mu_r(c)              (closure)
// On a cell [xi_a, xi_b], V = l int A dxi (slurry volume) and M = l int c A dxi (proppant
// volume) obey, since the cell faces move with dx/dt = xi l':
//   dV/dt = -[q - xi l' A]_a^b - int q_L dx,     dM/dt = -[c (q - xi l' A)]_a^b.
// Tip condition: the tip cell carries the PKN tip asymptote w = W (l - x)^(1/3); its volume
// gives W, and the front speed is the fluid speed at the tip, l' = q/A|_tip = E' W^3/(96 mu h).
// Leak-off: tau(x) is tracked as the exposure time theta(xi, t) = t - tau(xi l(t)) on the
// faces; at fixed x it grows at rate 1, so on the moving grid
//   d theta/dt = 1 + (xi l'/l) d theta/d xi,   theta = 0 at the tip (xi = 1),
// an advection towards xi = 0 (upwinded, second order); the leak-off of a cell is the exact
// integral of 2 h C_L / sqrt(theta) for theta linear across it.
//
// State layout (bandwidth kept small; l last so that the tip couples in-band):
//   [M_in] [V_0 (M_0) (theta_0)] ... [V_{N-1} (M_{N-1}) (theta_{N-1})] l [V_leak]
// M_in (proppant that entered) and M_i exist only when the schedule carries proppant;
// theta_f (on the inner face of cell f) and V_leak only when C_L > 0.
#pragma once

#include <suspension/frac1d/params.hpp>
#include <suspension/frac1d/solver.hpp>

#include <utility>
#include <vector>

namespace suspension::frac1d {

class PknModel {
 public:
  explicit PknModel(const Params& params);

  // ---- layout
  std::size_t size() const { return size_; }
  int cells() const { return cells_; }
  bool proppant() const { return proppant_; }
  bool leakoff() const { return leakoff_; }
  std::size_t volume_index(int i) const { return cell_offset_ + stride_ * static_cast<std::size_t>(i); }
  std::size_t proppant_index(int i) const { return volume_index(i) + 1; }
  std::size_t exposure_index(int f) const { return volume_index(f) + (proppant_ ? 2 : 1); }
  std::size_t length_index() const { return length_index_; }
  std::size_t leaked_index() const { return length_index_ + 1; }
  std::size_t entered_index() const { return 0; }
  // Half-bandwidths of the local (frozen l and l') Jacobian.
  long upper_bandwidth() const { return upper_; }
  long lower_bandwidth() const { return lower_; }
  // Unknowns perturbed by the coloured finite-difference Jacobian (cell unknowns).
  std::size_t first_cell_unknown() const { return cell_offset_; }
  std::size_t end_cell_unknown() const { return length_index_; }

  // ---- mode (changed only between CVODE integrations)
  void set_stage(const Stage& stage) { stage_ = stage; }
  const Stage& stage() const { return stage_; }
  void arrest() { arrested_ = true; }
  bool arrested() const { return arrested_; }
  void pack(int cell) { packed_[cell] = 1; }
  bool packed(int cell) const { return packed_[cell] != 0; }

  // ---- the initial state at t0 for the first stage's slurry (rate, concentration, viscosity
  // mu0 mu_r(c)): Nordgren's similarity solution, or -- with leak-off, once t0 is past the
  // time where Nordgren's front would overtake Carter's -- the large-leak-off (Carter)
  // solution; theta from the same front path. With Carter's start the leaked volume at t0
  // is what the fracture does not store, and proppant entered with the stored slurry only.
  void initial_state(double t0, std::vector<double>& y);
  bool carter_start() const { return carter_start_; }

  // ---- evaluation
  // Front speed l' = S(y) from the tip cell [m/s]; 0 once arrested.
  double front_speed(const double* y) const;
  // dy/dt at (t, y) with the front speed `lambda` given (the Jacobian freezes it); throws
  // suspension::Error if mu_r cannot be evaluated.
  void rhs(double t, const double* y, double* ydot, double lambda) const;
  void rhs(double t, const double* y, double* ydot) const { rhs(t, y, ydot, front_speed(y)); }

  // Screen-out root functions: faces 0..N-1 (bridging), then cells 0..N-1 (packing).
  int root_count(bool with_bridging) const;
  void roots(const double* y, double* g, bool with_bridging) const;

  // ---- diagnostics at a state
  double length(const double* y) const { return y[length_index_]; }
  double inlet_width(const double* y) const;
  double proppant_front(const double* y) const;
  double fracture_volume(const double* y) const;
  double fracture_proppant(const double* y) const;
  double max_concentration(const double* y) const;
  // The raw (unclamped) extremes, to show positivity honestly: min over cells of V/(A l dxi)
  // [m], and of M/V [-].
  double min_signed_width(const double* y) const;
  std::pair<double, double> signed_concentration_range(const double* y) const;
  // Closed form of the leaked volume from the exposure field: int_0^l 4 h C_L sqrt(theta) dx
  // (equals the integrated leak-off rate for the exact tau; a check on both).
  double leaked_volume_from_exposure(const double* y) const;
  Profile profile(double t, const double* y) const;
  double cell_concentration(const double* y, int i) const;
  double face_position(const double* y, int face) const { return xi_face_[face] * length(y); }
  double cell_position(const double* y, int i) const { return xi_centre_[i] * length(y); }

 private:
  // Cell-mean widths and concentrations, viscosities, centre widths (work arrays).
  void cell_fields(const double* y) const;
  double blocking(double width) const;  // proppant passing factor B(w/(k d_p)) in [0, 1]
  double leakoff_factor(double mean_width) const;
  double exposure(const double* y, int face) const;  // theta_f >= 0; 0 at the tip face

  Params p_;
  int cells_;
  bool proppant_, leakoff_;
  std::size_t stride_, cell_offset_, length_index_, size_;
  long upper_ = 0, lower_ = 0;
  std::vector<double> xi_face_, xi_centre_, dxi_;
  std::vector<double> shape_factor_;  // centre/mean width of each cell on the tip asymptote
  double area_factor_;  // A = area_factor * w = pi h / 4 * w
  Stage stage_;
  bool arrested_ = false;
  bool carter_start_ = false;
  std::vector<char> packed_;
  double front_concentration_;

  // work arrays (the model is used by one thread)
  mutable std::vector<double> mean_width_, centre_width_, conc_, mu_, face_flux_, face_width_,
      prop_flux_, leak_;
};

}  // namespace suspension::frac1d
