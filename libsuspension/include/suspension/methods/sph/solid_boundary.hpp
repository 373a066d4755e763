// `solid_boundary: no-slip` (README "Solid boundary: no-slip"): the wall rows and the
// member particles of the discs are SPH boundary particles in the sense of Adami, Hu &
// Adams (2012). For every boundary particle b with fluid neighbours f (kernel W_bf):
//   p_b  = [ sum_f p_f W_bf + (g - a_b) . sum_f rho_f (r_b - r_f) W_bf ] / sum_f W_bf,
//   rho_b = rho(p_b) by the inverse EOS,
//   u^_b = 2 u_b - u~_b,   u~_b = sum_f u_f W_bf / sum_f W_bf   (the no-slip ghost velocity),
// with u_b the solid's own velocity (walls 0, members V + omega x r) and a_b its
// acceleration. The fluid-boundary pair is then the SPH pair of pair_loops.hpp with the
// boundary particle's rho_b, p_b and u^_b, plus the core potential, and it acts on both
// ends (the boundary end receives exactly minus the fluid end: a disc moves under the
// force and torque it exerts on the fluid; the frozen walls' share is dropped by the
// step). No eq. (6) between fluid and solid. Wall-member pairs (a disc touching a wall
// row) get eq. (6) truncated at r = a, the law of disc-disc contact.
//
// The passes follow pair_loops.hpp: name_team() is called by every thread of a region,
// chunk t of the list by thread t mod team size into buffer t, no barrier inside.
#pragma once

#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/pair_forces.hpp>
#include <suspension/interactions/spline_pair.hpp>
#include <suspension/methods/sph/accumulator.hpp>
#include <suspension/methods/sph/pair_loops.hpp>

#include <omp.h>

#include <cmath>
#include <cstddef>

namespace suspension::sph {

// The fields of the boundary sums (ScalarAccumulator with boundary_fields fields).
enum BoundaryField : int {
  bnd_weight = 0,     // sum_f W_bf
  bnd_pressure = 1,   // sum_f p_f W_bf
  bnd_rho_rx = 2,     // sum_f rho_f (x_b - x_f) W_bf
  bnd_rho_ry = 3,     // sum_f rho_f (y_b - y_f) W_bf
  bnd_ux = 4,         // sum_f u_f,x W_bf
  bnd_uy = 5,         // sum_f u_f,y W_bf
  boundary_fields = 6
};

// The boundary sums over the pairs of `list` that have exactly one fluid end (fluid-wall,
// fluid-member; wall-member pairs are skipped). `ux`, `uy`: the velocities of S_ij.
template <class Image>
void add_boundary_sums_team(const particles::PairList& list, const Image& image, const double* x, const double* y,
                            const particles::Kind* kind, const double* pressure, const double* density,
                            const double* ux, const double* uy, const SmoothingKernel& kernel,
                            ScalarAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const double h2 = kernel.support2();
  for_own_chunk_pairs(list, acc.chunks(), [&](int t) {
    double* sw = acc.data(t, bnd_weight);
    double* sp = acc.data(t, bnd_pressure);
    double* srx = acc.data(t, bnd_rho_rx);
    double* sry = acc.data(t, bnd_rho_ry);
    double* sux = acc.data(t, bnd_ux);
    double* suy = acc.data(t, bnd_uy);
    return [=, &image, &kernel](std::size_t i, std::size_t j) {
      const bool i_fluid = kind[i] == particles::Kind::fluid, j_fluid = kind[j] == particles::Kind::fluid;
      if (i_fluid == j_fluid) return;  // wall-member (fluid-fluid pairs are not in these lists)
      const std::size_t f = i_fluid ? i : j, b = i_fluid ? j : i;
      const double dx = image.dx(x[b] - x[f]), dy = image.dy(y[b] - y[f]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= h2) return;
      const double w = kernel.value(std::sqrt(r2));
      const double rw = density[f] * w;
      sw[b] += w;
      sp[b] += pressure[f] * w;
      srx[b] += rw * dx;
      sry[b] += rw * dy;
      sux[b] += ux[f] * w;
      suy[b] += uy[f] * w;
    };
  });
}

// What the boundary force pass reads: the fluid view (positions, the velocities of S_ij,
// rho, P = p/rho^2, with the boundary particles' extrapolated rho_b, P_b) and the ghost
// velocities u^_b of the boundary particles.
struct BoundaryView {
  FluidView fluid;
  const double* ghost_x = nullptr;
  const double* ghost_y = nullptr;
};

// Fluid-boundary forces (one fluid end): the SPH pair law with the ghost velocity, both
// ends receive (F_b = -F_f to the last bit). Pairs without a fluid end (wall-member):
// `contact` (eq. 6 truncated at r = a), both ends.
template <class Image>
void add_boundary_forces_team(const particles::PairList& list, const Image& image, const BoundaryView& v,
                              const particles::Kind* kind, const SphPairLaw& law, const interactions::RepulsivePair& contact,
                              particles::ForceAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const double h2 = law.kernel.support2();
  const FluidView& u = v.fluid;
  for_own_chunk_pairs(list, acc.chunks(), [&](int t) {
    double* fx = acc.fx(t);
    double* fy = acc.fy(t);
    return [=, &image, &v, &u, &law, &contact](std::size_t i, std::size_t j) {
      const bool i_fluid = kind[i] == particles::Kind::fluid, j_fluid = kind[j] == particles::Kind::fluid;
      if (i_fluid == j_fluid) {
        const double dx = image.dx(u.x[i] - u.x[j]), dy = image.dy(u.y[i] - u.y[j]);
        const double s = contact.force_over_r(dx * dx + dy * dy);
        fx[i] += s * dx;
        fy[i] += s * dy;
        fx[j] -= s * dx;
        fy[j] -= s * dy;
        return;
      }
      const std::size_t f = i_fluid ? i : j, b = i_fluid ? j : i;
      const double dx = image.dx(u.x[f] - u.x[b]), dy = image.dy(u.y[f] - u.y[b]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= h2) return;
      const double v_dot_r = (u.vx[f] - v.ghost_x[b]) * dx + (u.vy[f] - v.ghost_y[b]) * dy;
      const double s = law.force_over_r(r2, u.density[f], u.density[b], u.pressure_term[f], u.pressure_term[b], v_dot_r);
      fx[f] += s * dx;
      fy[f] += s * dy;
      fx[b] -= s * dx;
      fy[b] -= s * dy;
    };
  });
}

}  // namespace suspension::sph
