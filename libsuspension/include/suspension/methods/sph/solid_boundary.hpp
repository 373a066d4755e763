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
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace suspension::sph {

// The fields of the boundary sums (BoundarySums).
enum BoundaryField : int {
  bnd_weight = 0,     // sum_f W_bf
  bnd_pressure = 1,   // sum_f p_f W_bf
  bnd_rho_rx = 2,     // sum_f rho_f (x_b - x_f) W_bf
  bnd_rho_ry = 3,     // sum_f rho_f (y_b - y_f) W_bf
  bnd_ux = 4,         // sum_f u_f,x W_bf
  bnd_uy = 5,         // sum_f u_f,y W_bf
  boundary_fields = 6
};

// The boundary sums, one buffer per chunk as ScalarAccumulator, but interleaved: the six
// fields of particle i are row(t, i)[field], rows of 8 doubles aligned to 64 bytes (the
// last two unused), so that a pair adds to one cache line, and fields 0-3 and 4-5 can be
// added as one 4-lane and one 2-lane vector (lane by lane the same IEEE adds in the same
// order as six scalar ones).
class BoundarySums {
 public:
  static constexpr std::size_t stride = 8;
  // n rows per chunk, `chunks` chunks; all zero.
  void reset(std::size_t n, int chunks) {
    n_ = n;
    buffers_.assign(static_cast<std::size_t>(chunks), std::vector<double>(n * stride + stride, 0.0));
  }
  int chunks() const { return static_cast<int>(buffers_.size()); }
  std::size_t size() const { return n_; }
  double* rows(int chunk) { return aligned(buffers_[static_cast<std::size_t>(chunk)].data()); }
  double* row(int chunk, std::size_t i) { return rows(chunk) + i * stride; }
  void zero(int chunk) { std::fill_n(rows(chunk), n_ * stride, 0.0); }

 private:
  // The first 64-byte boundary in a buffer (its stride spare doubles make room).
  static double* aligned(double* p) {
    const std::size_t line = stride * sizeof(double);
    const auto misaligned = reinterpret_cast<std::uintptr_t>(p) % line;
    return misaligned == 0 ? p : p + (line - misaligned) / sizeof(double);
  }
  std::size_t n_ = 0;
  std::vector<std::vector<double>> buffers_;
};

// What the boundary force pass reads: the fluid view (positions, the velocities of S_ij,
// rho, P = p/rho^2, with the boundary particles' extrapolated rho_b, P_b) and the ghost
// velocities u^_b of the boundary particles.
struct BoundaryView {
  FluidView fluid;
  const double* ghost_x = nullptr;
  const double* ghost_y = nullptr;
};

// ------------------------------------------------------------- four pairs per evaluation
// The boundary sums and forces in the channel, four pairs of a row per AVX2 evaluation, as
// pair_loops.hpp's lanes (the same rules: every lane does the scalar pair function's IEEE
// operations in its order, no FMA; chosen at run time; the periodic test box and machines
// without AVX2 run the scalar pair functions). What a row is decides the pairs' roles: a
// fluid row i (f = i, every neighbour a solid b) or a solid row (b = i, the neighbours
// fluid f, or solid: a wall-member pair). Each lane computes its pair's values with the
// scalar function's sign convention (x_b - x_f in the sums, x_f - x_b in the forces) for
// that role; then the results are added one pair after another in list order. Where the
// scalar function returns early (r^2 >= h^2, or no fluid end in the sums) the lane's
// addends are +0 (bitwise selections), and x + (+0) = x, x - (+0) = x for every x but
// x = -0 in the first, which no buffer ever holds (they start at +0; a rounded sum is -0
// only if both addends are -0): the buffers get the scalar function's bits. The row's own
// buffer entries are held in registers over the row (its neighbours are other particles)
// and stored once. A wall-member lane of the force pass (rare) is evaluated by the scalar
// contact law in its place in the order.
namespace lanes {

template <class Unused = void>
[[gnu::always_inline]] inline Mask4 fluid_mask(const particles::Kind* kind, const Quad& q) noexcept {
  return Mask4{kind[q.j[0]] == particles::Kind::fluid ? -1 : 0, kind[q.j[1]] == particles::Kind::fluid ? -1 : 0,
               kind[q.j[2]] == particles::Kind::fluid ? -1 : 0, kind[q.j[3]] == particles::Kind::fluid ? -1 : 0};
}

// SmoothingKernel::value(sqrt(r2)) lane by lane: scale * W(q), W = 0 for q >= 1.
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V kernel_value(V r2, V inv_h, V scale) noexcept {
  const V one = splat(1.0), three = splat(3.0);
  const V q = sqrt4(r2) * inv_h;
  const V t = one - q;
  const V w = (one + three * q) * t * t * t;
  return blend(q >= one, splat(0.0), scale * w);
}

// add_boundary_sums_team's pair function over rows [first, last) (the channel image), into
// the interleaved rows of BoundarySums (`sums` = rows(t)).
template <class Unused = void>
[[gnu::always_inline]] inline void boundary_sum_rows4(const particles::PairList& list, std::size_t first,
                                                      std::size_t last, double length, const double* __restrict x,
                                                      const double* __restrict y,
                                                      const particles::Kind* __restrict kind,
                                                      const double* __restrict pressure,
                                                      const double* __restrict density, const double* __restrict ux,
                                                      const double* __restrict uy, const SmoothingKernel& kernel,
                                                      double* __restrict sums) {
  using particles::Double2;
  constexpr std::size_t stride = BoundarySums::stride;
  const std::size_t* offsets = list.offsets.data();
  const std::int32_t* neighbours = list.neighbours.data();
  const Double4 h2 = splat(kernel.support2()), inv_h = splat(kernel.inv_support()), scale = splat(kernel.value_scale());
  const Double4 zero = splat(0.0);
  // The addends of the four pairs, per field (aw .. auy, lane m = pair m), regrouped per
  // pair: field4[m] = fields 0-3 of pair m, field2[m] = fields 4-5 (a 4 x 4 transpose;
  // the values are only moved).
  Double4 field4[4];
  Double2 field2[4];
  auto regroup = [&](Double4 aw, Double4 ap, Double4 arx, Double4 ary, Double4 aux,
                     Double4 auy) __attribute__((always_inline)) {
    const Double4 t0 = __builtin_shufflevector(aw, ap, 0, 4, 2, 6), t1 = __builtin_shufflevector(aw, ap, 1, 5, 3, 7);
    const Double4 t2 = __builtin_shufflevector(arx, ary, 0, 4, 2, 6);
    const Double4 t3 = __builtin_shufflevector(arx, ary, 1, 5, 3, 7);
    field4[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    field4[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    field4[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    field4[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
    const Double4 u0 = __builtin_shufflevector(aux, auy, 0, 4, 2, 6), u1 = __builtin_shufflevector(aux, auy, 1, 5, 3, 7);
    field2[0] = Double2{u0[0], u0[1]};
    field2[1] = Double2{u1[0], u1[1]};
    field2[2] = Double2{u0[2], u0[3]};
    field2[3] = Double2{u1[2], u1[3]};
  };
  for (std::size_t i = first; i < last; ++i) {
    std::size_t k = offsets[i];
    const std::size_t end = offsets[i + 1];
    if (k == end) continue;
    const Double4 xi = splat(x[i]), yi = splat(y[i]);
    if (kind[i] == particles::Kind::fluid) {
      // f = i, b = j: x_b - x_f = x_j - x_i.
      const Double4 rho_f = splat(density[i]), p_f = splat(pressure[i]), ux_f = splat(ux[i]), uy_f = splat(uy[i]);
      auto add = [&](const Quad& q, std::size_t used) __attribute__((always_inline)) {
        const Double4 dx = minimum_image(gather(x, q) - xi, length), dy = gather(y, q) - yi;
        const Double4 r2 = dx * dx + dy * dy;
        const Mask4 take = (r2 < h2) & ~fluid_mask(kind, q);
        const Double4 w = kernel_value(r2, inv_h, scale);
        const Double4 rw = rho_f * w;
        regroup(blend(take, w, zero), blend(take, p_f * w, zero), blend(take, rw * dx, zero),
                blend(take, rw * dy, zero), blend(take, ux_f * w, zero), blend(take, uy_f * w, zero));
        for (std::size_t m = 0; m < used; ++m) {
          double* s = sums + q.j[m] * stride;
          particles::store2(s + 4, particles::load2(s + 4) + field2[m]);
          Double4 a;
          __builtin_memcpy(&a, s, sizeof a);
          a += field4[m];
          __builtin_memcpy(s, &a, sizeof a);
        }
      };
      for (; k + 4 <= end; k += 4) add(full_quad(neighbours, k), 4);
      if (k < end) add(tail_quad(neighbours, k, end - k, i), end - k);
    } else {
      // b = i, f = j: x_b - x_f = x_i - x_j.
      double* s = sums + i * stride;
      Double4 acc4;
      __builtin_memcpy(&acc4, s, sizeof acc4);
      Double2 acc2 = particles::load2(s + 4);
      auto add = [&](const Quad& q, std::size_t used) __attribute__((always_inline)) {
        const Double4 dx = minimum_image(xi - gather(x, q), length), dy = yi - gather(y, q);
        const Double4 r2 = dx * dx + dy * dy;
        const Mask4 take = (r2 < h2) & fluid_mask(kind, q);
        const Double4 w = kernel_value(r2, inv_h, scale);
        const Double4 rw = gather(density, q) * w;
        regroup(blend(take, w, zero), blend(take, gather(pressure, q) * w, zero), blend(take, rw * dx, zero),
                blend(take, rw * dy, zero), blend(take, gather(ux, q) * w, zero),
                blend(take, gather(uy, q) * w, zero));
        for (std::size_t m = 0; m < used; ++m) {
          acc4 += field4[m];
          acc2 += field2[m];
        }
      };
      for (; k + 4 <= end; k += 4) add(full_quad(neighbours, k), 4);
      if (k < end) add(tail_quad(neighbours, k, end - k, i), end - k);
      __builtin_memcpy(s, &acc4, sizeof acc4);
      particles::store2(s + 4, acc2);
    }
  }
}

// add_boundary_forces_team's pair function over rows [first, last) (the channel image).
template <class Unused = void>
[[gnu::always_inline]] inline void boundary_force_rows4(const particles::PairList& list, std::size_t first,
                                                        std::size_t last, const particles::ChannelBox& box,
                                                        const BoundaryView& v, const particles::Kind* __restrict kind,
                                                        const SphPairLaw& law,
                                                        const interactions::RepulsivePair& contact,
                                                        double* __restrict fx, double* __restrict fy) {
  const std::size_t* offsets = list.offsets.data();
  const std::int32_t* neighbours = list.neighbours.data();
  const double* __restrict px = v.fluid.x;
  const double* __restrict py = v.fluid.y;
  const double* __restrict pvx = v.fluid.vx;
  const double* __restrict pvy = v.fluid.vy;
  const double* __restrict gvx = v.ghost_x;
  const double* __restrict gvy = v.ghost_y;
  const double* __restrict prho = v.fluid.density;
  const double* __restrict pp = v.fluid.pressure_term;
  const double length = box.length;
  const ForceLanes<> lane(law);
  const Double4 h2 = splat(law.kernel.support2()), zero = splat(0.0);
  for (std::size_t i = first; i < last; ++i) {
    std::size_t k = offsets[i];
    const std::size_t end = offsets[i + 1];
    if (k == end) continue;
    const Double4 xi = splat(px[i]), yi = splat(py[i]), rho_i = splat(prho[i]), p_i = splat(pp[i]);
    const bool i_fluid = kind[i] == particles::Kind::fluid;
    double fxi = fx[i], fyi = fy[i];
    // The contact law of a pair without a fluid end (dx = x_i - x_j), in its place.
    auto contact_pair = [&](std::size_t j) __attribute__((always_inline)) {
      const double cdx = box.minimum_image(px[i] - px[j]), cdy = py[i] - py[j];
      const double s = contact.force_over_r(cdx * cdx + cdy * cdy);
      fxi += s * cdx;
      fyi += s * cdy;
      fx[j] -= s * cdx;
      fy[j] -= s * cdy;
    };
    if (i_fluid) {
      // f = i, b = j: x_f - x_b = x_i - x_j, v_f - u^_b = u_i - u^_j.
      const Double4 vxi = splat(pvx[i]), vyi = splat(pvy[i]);
      auto add = [&](const Quad& q, std::size_t used) __attribute__((always_inline)) {
        const Mask4 solid = ~fluid_mask(kind, q);
        const Double4 dx = minimum_image(xi - gather(px, q), length), dy = yi - gather(py, q);
        const Double4 r2 = dx * dx + dy * dy;
        const Double4 v_dot_r = (vxi - gather(gvx, q)) * dx + (vyi - gather(gvy, q)) * dy;
        const Double4 s = lane.force_over_r(r2, rho_i + gather(prho, q), p_i + gather(pp, q), v_dot_r);
        const Mask4 take = r2 < h2;
        const Double4 gx = blend(take, s * dx, zero), gy = blend(take, s * dy, zero);
        for (std::size_t m = 0; m < used; ++m) {
          const std::size_t j = q.j[m];
          if (!solid[m]) [[unlikely]] {
            contact_pair(j);
            continue;
          }
          fxi += gx[m];
          fyi += gy[m];
          fx[j] -= gx[m];
          fy[j] -= gy[m];
        }
      };
      for (; k + 4 <= end; k += 4) add(full_quad(neighbours, k), 4);
      if (k < end) add(tail_quad(neighbours, k, end - k, i), end - k);
    } else {
      // b = i, f = j: x_f - x_b = x_j - x_i, v_f - u^_b = u_j - u^_i.
      const Double4 gxi = splat(gvx[i]), gyi = splat(gvy[i]);
      auto add = [&](const Quad& q, std::size_t used) __attribute__((always_inline)) {
        const Mask4 fluid = fluid_mask(kind, q);
        const Double4 dx = minimum_image(gather(px, q) - xi, length), dy = gather(py, q) - yi;
        const Double4 r2 = dx * dx + dy * dy;
        const Double4 v_dot_r = (gather(pvx, q) - gxi) * dx + (gather(pvy, q) - gyi) * dy;
        const Double4 s = lane.force_over_r(r2, gather(prho, q) + rho_i, gather(pp, q) + p_i, v_dot_r);
        const Mask4 take = r2 < h2;
        const Double4 gx = blend(take, s * dx, zero), gy = blend(take, s * dy, zero);
        for (std::size_t m = 0; m < used; ++m) {
          const std::size_t j = q.j[m];
          if (!fluid[m]) [[unlikely]] {
            contact_pair(j);
            continue;
          }
          fx[j] += gx[m];
          fy[j] += gy[m];
          fxi -= gx[m];
          fyi -= gy[m];
        }
      };
      for (; k + 4 <= end; k += 4) add(full_quad(neighbours, k), 4);
      if (k < end) add(tail_quad(neighbours, k, end - k, i), end - k);
    }
    fx[i] = fxi;
    fy[i] = fyi;
  }
}

#ifdef SUSPENSION_SPH_LANES
template <class Unused = void>
__attribute__((target("avx2"))) void boundary_sum_rows4_avx2(const particles::PairList& list, std::size_t first,
                                                             std::size_t last, double length, const double* x,
                                                             const double* y, const particles::Kind* kind,
                                                             const double* pressure, const double* density,
                                                             const double* ux, const double* uy,
                                                             const SmoothingKernel& kernel, double* sums) {
  boundary_sum_rows4(list, first, last, length, x, y, kind, pressure, density, ux, uy, kernel, sums);
}
template <class Unused = void>
__attribute__((target("avx2"))) void boundary_force_rows4_avx2(const particles::PairList& list, std::size_t first,
                                                               std::size_t last, const particles::ChannelBox& box,
                                                               const BoundaryView& v, const particles::Kind* kind,
                                                               const SphPairLaw& law,
                                                               const interactions::RepulsivePair& contact, double* fx,
                                                               double* fy) {
  boundary_force_rows4(list, first, last, box, v, kind, law, contact, fx, fy);
}
#endif
}  // namespace lanes

// The boundary sums over the pairs of `list` that have exactly one fluid end (fluid-wall,
// fluid-member; wall-member pairs are skipped). `ux`, `uy`: the velocities of S_ij.
template <class Image>
void add_boundary_sums_team(const particles::PairList& list, const Image& image, const double* x, const double* y,
                            const particles::Kind* kind, const double* pressure, const double* density,
                            const double* ux, const double* uy, const SmoothingKernel& kernel,
                            BoundarySums& acc) {
  if (list.pair_count() == 0) return;
#ifdef SUSPENSION_SPH_LANES
  if constexpr (std::is_same_v<Image, ChannelImage>) {
    if (lanes::has_avx2()) {
      const int chunks = acc.chunks();
      for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
        const auto [first, last] = list.chunk(t, chunks);
        lanes::boundary_sum_rows4_avx2(list, first, last, image.box.length, x, y, kind, pressure, density, ux, uy,
                                       kernel, acc.rows(t));
      }
      return;
    }
  }
#endif
  const double h2 = kernel.support2();
  for_own_chunk_pairs(list, acc.chunks(), [&](int t) {
    double* sums = acc.rows(t);
    return [=, &image, &kernel](std::size_t i, std::size_t j) {
      const bool i_fluid = kind[i] == particles::Kind::fluid, j_fluid = kind[j] == particles::Kind::fluid;
      if (i_fluid == j_fluid) return;  // wall-member (fluid-fluid pairs are not in these lists)
      const std::size_t f = i_fluid ? i : j, b = i_fluid ? j : i;
      const double dx = image.dx(x[b] - x[f]), dy = image.dy(y[b] - y[f]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= h2) return;
      const double w = kernel.value(std::sqrt(r2));
      const double rw = density[f] * w;
      double* sb = sums + b * BoundarySums::stride;
      sb[bnd_weight] += w;
      sb[bnd_pressure] += pressure[f] * w;
      sb[bnd_rho_rx] += rw * dx;
      sb[bnd_rho_ry] += rw * dy;
      sb[bnd_ux] += ux[f] * w;
      sb[bnd_uy] += uy[f] * w;
    };
  });
}

// Fluid-boundary forces (one fluid end): the SPH pair law with the ghost velocity, both
// ends receive (F_b = -F_f to the last bit). Pairs without a fluid end (wall-member):
// `contact` (eq. 6 truncated at r = a), both ends.
template <class Image>
void add_boundary_forces_team(const particles::PairList& list, const Image& image, const BoundaryView& v,
                              const particles::Kind* kind, const SphPairLaw& law, const interactions::RepulsivePair& contact,
                              particles::ForceAccumulator& acc) {
  if (list.pair_count() == 0) return;
#ifdef SUSPENSION_SPH_LANES
  if constexpr (std::is_same_v<Image, ChannelImage>) {
    if (lanes::has_avx2()) {
      const int chunks = acc.chunks();
      for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
        const auto [first, last] = list.chunk(t, chunks);
        lanes::boundary_force_rows4_avx2(list, first, last, image.box, v, kind, law, contact, acc.fx(t), acc.fy(t));
      }
      return;
    }
  }
#endif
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
