// An independent reference for the no-leak-off pad-then-slurry case (issue 17), computed
// another way than frac1d's solver: in the fluid-volume (Lagrangian) coordinate.
//
// Without leak-off, m(x, t) = int_x^l A dx' (the slurry volume between x and the tip) is a
// material coordinate: no fluid crosses the tip or leaves through the walls, so a fluid
// particle keeps its m. The pad occupies m in [0, Q_p] (Q_p = q0 t_pad) for ever, the slurry
// m in [Q_p, q0 t]: the pad-slurry interface is the fixed point m = Q_p, and the viscosity is
// mu0 on one side, mu0 mu_r(c) on the other, with no front to track. With dx/dm = -1/A and
// q = -(pi E'/(512 mu)) d(w^4)/dx, the fluid velocity is
//     u = q/A = (pi E'/(512 mu)) d(w^4)/dm,
// and a point of fixed m moves with dx/dt = u. The unknowns are the x-lengths of the cells
// of an m-grid (their A = dm/dx), evolved by d(dx_k)/dt = v_k - v_{k+1} (v: node speeds).
//   - pad zone: N_p cells, m_j = Q_p (j/N_p)^(4/3) (graded so that the node spacing is
//     uniform in x at the tip, where w^3 ~ s and m ~ s^(4/3)); material nodes (v = u).
//   - slurry zone: N_s cells uniform in m on [Q_p, q0 t]; its nodes move in m at
//     (m - Q_p)/(t - t_p), so v = u - (dm/dt)/A (an ALE grid), and the inlet node stays at x = 0.
//   - u at an inner node: (pi E'/512) (w^4_R - w^4_L)/(mu_L d_L + mu_R d_R) between the two
//     cell centres (d: m-distances centre to node), exact for w^4 piecewise linear in m with
//     u continuous, i.e. at the interface.
//   - the tip node: u = (pi E'/(512 mu)) R(0), R = w^4/m extrapolated (smooth in the graded
//     index) from the two tip cells.
//   - cell centres carry the tip asymptote's centre/mean ratio (A ~ m^(1/4)).
// It starts at the end of the pad, t_p, from Nordgren's similarity solution (the pad's exact
// solution), and the slurry zone is born in one step dt = birth_fraction t_p holding q0 dt at
// the steady inner profile w^5 = w_e^5 + (5/4) K (m - Q_p). CVODE BDF with a tridiagonal
// band Jacobian (difference quotients), no bordering: the m-grid has no global unknown.
// Own code: shares with frac1d only the closure and Nordgren's similarity profile.
#pragma once

#include <suspension/closure.hpp>
#include <suspension/frac1d/params.hpp>

#include <memory>

namespace frac1d_test {

struct VolumeReferenceCase {
  double height = 20.0;          // h [m]
  double modulus = 2.5e10;       // E' [Pa]
  double viscosity = 0.1;        // mu0 [Pa s]
  double rate = 0.02;            // q0 [m^3/s]
  double pad_end = 50.0;         // t_p [s]
  double end = 500.0;            // T [s]
  double concentration = 0.4;    // c of the slurry [-]
  std::shared_ptr<const suspension::closure::Closure> closure;  // mu_r(c)
};

struct VolumeReferenceResult {
  double length = 0, inlet_width = 0, inlet_pressure = 0, front = 0;  // at T: m, m, Pa, m
  long steps = 0;
  double wall_seconds = 0;
};

// The case of a two-stage schedule {pad until t_p, slurry c until T} without leak-off.
inline VolumeReferenceCase volume_reference_case(const suspension::frac1d::Params& p) {
  VolumeReferenceCase c;
  c.height = p.height;
  c.modulus = p.plane_strain_modulus;
  c.viscosity = p.viscosity;
  c.rate = p.schedule.at(0).rate;
  c.pad_end = p.schedule.at(0).until;
  c.end = p.schedule.at(1).until;
  c.concentration = p.schedule.at(1).concentration;
  c.closure = p.closure;
  return c;
}

// The stored reference of the pad-slurry case (frac1d/results/pad_slurry_volume_reference.txt,
// made by `frac1d_volume_reference`): Richardson (order 2) of 1600 and 3200 cells at rtol 1e-11.
struct StoredVolumeReference {
  double length, inlet_width, inlet_pressure, front;  // m, m, Pa, m
  double uncertainty;                                 // relative, largest of the four
};

// pad_cells + slurry_cells cells; rtol of CVODE (atol: rtol x 1e-3 x the initial cell lengths).
VolumeReferenceResult volume_reference(const VolumeReferenceCase& c, int pad_cells,
                                       int slurry_cells, double rtol,
                                       double birth_fraction = 1e-3);

}  // namespace frac1d_test
