// The SPH pair passes of §2.2, written once for any box (channel: periodic in x only;
// test box: periodic in x and y) over the CSR pair lists of particles::PairList.
//
// The momentum equation of the seed paper,
//   dv_i/dt = - sum_j m (p_i/rho_i^2 + p_j/rho_j^2 + S_ij) w'(r_ij) e_ij + g,
//   rho_i = sum_j m w(r_ij)   (self term included),
// is used with e_ij = (r_i - r_j)/|r_i - r_j| (README.md: with this sign a positive
// pressure pushes i away from j and S_ij only dissipates; the opposite sign makes both
// wrong). With the Lucy kernel -(1/r) w'(r) = G(r) >= 0 (lucy_kernel.hpp), so the force on
// i from j is
//   F_i = m^2 (P_i + P_j + S_ij) G(r) (r_i - r_j) + F_core(r)/r (r_i - r_j) = -F_j,
// with P = p/rho^2: antisymmetric in i, j to the last bit (the scalar is symmetric in
// i, j and r_i - r_j changes sign exactly), so momentum is conserved to rounding.
//
// Phases, in this order every step (SphSimulation runs them): density, equation of state,
// wall extrapolation, forces. Each pass splits the rows of a list into fixed chunks, one
// buffer per chunk, reduced in chunk order (deterministic for a given thread count).
// Every pass comes twice: name_team(), called by every thread of an enclosing parallel
// region (chunk t by thread t mod team size, no barrier: the caller places them), and
// name(), which opens a region of its own around it.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/pair_forces.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/verlet_list.hpp>
#include <suspension/methods/sph/accumulator.hpp>
#include <suspension/methods/sph/core_potential.hpp>
#include <suspension/methods/sph/lucy_kernel.hpp>
#include <suspension/methods/sph/monaghan_viscosity.hpp>
#include <suspension/particles/simd.hpp>

#include <omp.h>

#include <cmath>
#include <cstddef>
#include <concepts>
#include <cstdint>
#include <type_traits>

namespace suspension::sph {

// Minimum images of the channel (x periodic, y closed by walls).
struct ChannelImage {
  particles::ChannelBox box;
  double dx(double d) const noexcept { return box.minimum_image(d); }
  double dy(double d) const noexcept { return d; }
};

// The chunk walk of the passes that treat each pair on its own (walls, boundary particles):
// for every chunk t of `list` that this thread owns (t = thread, thread + team size, ...),
// make(t) gives the pair function of that chunk (its buffers looked up once), which is
// called as pair(i, j) for the rows i of the chunk in order and their neighbours j in list
// order: the summation order of the passes. (The fluid-fluid and density passes, the hot
// loops, keep their own walk: they sum a row into registers before storing it.)
template <class MakePair>
void for_own_chunk_pairs(const particles::PairList& list, int chunks, MakePair&& make) {
  for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
    auto pair = make(t);
    const auto [first, last] = list.chunk(t, chunks);
    for (std::size_t i = first; i < last; ++i) {
      for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        pair(i, static_cast<std::size_t>(list.neighbours[k]));
      }
    }
  }
}

// The SPH pair law between two fluid particles (or a fluid particle and a wall
// particle): the scalar s of F_i = s (r_i - r_j).
struct SphPairLaw {
  SmoothingKernel kernel;
  MonaghanViscosity viscosity;
  CorePotential core;
  double mass = 1;  // m of a fluid (and wall) particle

  // r2 < h^2 is not required (G = 0 beyond the support; the core is shorter still).
  double force_over_r(double r2, double rho_i, double rho_j, double pressure_i, double pressure_j,
                      double v_dot_r) const noexcept {
    const double g = kernel.gradient_over_r(std::sqrt(r2));
    const double s = viscosity.term(rho_i, rho_j, v_dot_r, r2);
    return mass * mass * (pressure_i + pressure_j + s) * g + core.force_over_r(r2);
  }
};

// What the force pass reads per particle: positions, the velocities used in S_ij (the
// integrator's estimate of v at the force time), densities and P = p/rho^2.
struct FluidView {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* vx = nullptr;
  const double* vy = nullptr;
  const double* density = nullptr;
  const double* pressure_term = nullptr;  // p / rho^2
};

// ------------------------------------------------------------- four pairs per evaluation
// The hot passes in the channel (fluid-fluid density and forces, the fluid-only density
// over the lists with solid particles; solid_boundary.hpp: the no-slip boundary sums and
// forces) evaluate four pairs of a row at once (particles::Double4 lanes) and then add
// the four results one by one in list order, exactly as the scalar loops do: every lane
// does the scalar loop's IEEE
// operations in the scalar loop's order (correctly rounded +, -, *, /, sqrt; minimum
// image by the same comparisons; selections are bitwise), neither build enables FMA, so
// the sums are the scalar loops' bits (channel_engine_identity_tests). Compiled with AVX2
// and chosen at run time; without AVX2 the scalar loops run (the four-lane form compiled
// for baseline x86-64, two SSE2 registers per Double4, was slower than them). A row's
// last 1-3 pairs go through one more evaluation whose unused lanes are the particle itself
// (never added). The periodic test box keeps the scalar loops. Everything here is a
// template, instantiated only where a channel pass is (src/methods/sph/sph_simulation.cpp, compiled
// with -Wno-psabi as PD's loop: everything is inlined, no 32-byte vector crosses a call).
namespace lanes {
using particles::Double4;
using particles::Mask4;

template <class V = Double4>
[[gnu::always_inline]] inline V splat(double v) noexcept {
  return V{v, v, v, v};
}
// mask ? a : b, bitwise (no arithmetic on the values).
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V blend(Mask4 mask, V a, V b) noexcept {
  return reinterpret_cast<Double4>((reinterpret_cast<Mask4>(a) & mask) | (reinterpret_cast<Mask4>(b) & ~mask));
}
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V sqrt4(V v) noexcept {
  return V{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
}
// ChannelBox::minimum_image lane by lane: d - L if d > L/2, d + L if d < -L/2.
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V minimum_image(V d, double length) noexcept {
  const double half = 0.5 * length;
  const V l = splat(length);
  return blend(d > splat(half), d - l, blend(d < splat(-half), d + l, d));
}
// Neighbours k .. k+3 of row i; in a row's last, partial quad the lanes past its end are
// i itself (distance 0; computed, never added).
struct Quad {
  std::size_t j[4];
};
[[gnu::always_inline]] inline Quad full_quad(const std::int32_t* neighbours, std::size_t k) noexcept {
  return Quad{{static_cast<std::size_t>(neighbours[k]), static_cast<std::size_t>(neighbours[k + 1]),
               static_cast<std::size_t>(neighbours[k + 2]), static_cast<std::size_t>(neighbours[k + 3])}};
}
[[gnu::always_inline]] inline Quad tail_quad(const std::int32_t* neighbours, std::size_t k, std::size_t used,
                                             std::size_t i) noexcept {
  return Quad{{static_cast<std::size_t>(neighbours[k]), used > 1 ? static_cast<std::size_t>(neighbours[k + 1]) : i,
               used > 2 ? static_cast<std::size_t>(neighbours[k + 2]) : i, i}};
}
template <class V = Double4>
[[gnu::always_inline]] inline V gather(const double* a, const Quad& q) noexcept {
  return V{a[q.j[0]], a[q.j[1]], a[q.j[2]], a[q.j[3]]};
}

// The density pass's constants: w = m (sigma/h^2)(1 + 3q)(1 - q)^3, q = min(r/h, 1), as
// mass * SmoothingKernel::value_clamped(r).
template <class Unused = void>
struct DensityLanes {
  Double4 inv_h, one, three, scale, mass;
  DensityLanes(const SmoothingKernel& kernel, double m)
      : inv_h(splat(kernel.inv_support())), one(splat(1.0)), three(splat(3.0)), scale(splat(kernel.value_scale())),
        mass(splat(m)) {}
  template <class V>
    requires std::same_as<V, Double4>
  [[gnu::always_inline]] V weight(V dx, V dy) const noexcept {
    const V r = sqrt4(dx * dx + dy * dy);
    const V rq = r * inv_h;
    const V q = blend(one < rq, one, rq);  // std::min(r / h, 1)
    const V t = one - q;
    return mass * (scale * (one + three * q) * t * t * t);
  }
};

// rho += m w(r) over the fluid-fluid rows [first, last): both ends (add_density_team's
// DensitySides::both, the channel image).
template <class Unused = void>
[[gnu::always_inline]] inline void density_rows4(const particles::PairList& list, std::size_t first, std::size_t last,
                                                 double length, const double* __restrict px,
                                                 const double* __restrict py, const SmoothingKernel& kernel,
                                                 double mass, double* __restrict rho) {
  const std::size_t* offsets = list.offsets.data();
  const std::int32_t* neighbours = list.neighbours.data();
  const DensityLanes<> lane(kernel, mass);
  for (std::size_t i = first; i < last; ++i) {
    const Double4 xi = splat(px[i]), yi = splat(py[i]);
    double sum_i = 0.0;
    std::size_t k = offsets[i];
    const std::size_t end = offsets[i + 1];
    for (; k + 4 <= end; k += 4) {
      const Quad q = full_quad(neighbours, k);
      const Double4 w = lane.weight(minimum_image(xi - gather(px, q), length), yi - gather(py, q));
      sum_i += w[0];
      rho[q.j[0]] += w[0];
      sum_i += w[1];
      rho[q.j[1]] += w[1];
      sum_i += w[2];
      rho[q.j[2]] += w[2];
      sum_i += w[3];
      rho[q.j[3]] += w[3];
    }
    if (k < end) {
      const std::size_t used = end - k;
      const Quad q = tail_quad(neighbours, k, used, i);
      const Double4 w = lane.weight(minimum_image(xi - gather(px, q), length), yi - gather(py, q));
      for (std::size_t m = 0; m < used; ++m) {
        sum_i += w[m];
        rho[q.j[m]] += w[m];
      }
    }
    rho[i] += sum_i;
  }
}

// rho += m w(r) over rows [first, last) of a list with solid particles (fluid-wall,
// fluid-member): add_density_team's DensitySides::fluid_only. The row's sum takes every
// pair (as the scalar loop's), a neighbour only if it is fluid: for a solid neighbour the
// addend is replaced by +0 (bitwise), and x + (+0) is x for every x but -0, which no
// buffer ever holds (the buffers start at +0 and a sum is -0 only if both addends are).
// So the buffers get the scalar loop's bits, without its branch on the kind.
template <class Unused = void>
[[gnu::always_inline]] inline void density_fluid_only_rows4(const particles::PairList& list, std::size_t first,
                                                            std::size_t last, double length,
                                                            const double* __restrict px, const double* __restrict py,
                                                            const particles::Kind* __restrict kind,
                                                            const SmoothingKernel& kernel, double mass,
                                                            double* __restrict rho) {
  const std::size_t* offsets = list.offsets.data();
  const std::int32_t* neighbours = list.neighbours.data();
  const DensityLanes<> lane(kernel, mass);
  for (std::size_t i = first; i < last; ++i) {
    const Double4 xi = splat(px[i]), yi = splat(py[i]);
    double sum_i = 0.0;
    std::size_t k = offsets[i];
    const std::size_t end = offsets[i + 1];
    auto fluid = [kind](const Quad& q) __attribute__((always_inline)) {
      return Mask4{kind[q.j[0]] == particles::Kind::fluid ? -1 : 0, kind[q.j[1]] == particles::Kind::fluid ? -1 : 0,
                   kind[q.j[2]] == particles::Kind::fluid ? -1 : 0, kind[q.j[3]] == particles::Kind::fluid ? -1 : 0};
    };
    for (; k + 4 <= end; k += 4) {
      const Quad q = full_quad(neighbours, k);
      const Double4 w = lane.weight(minimum_image(xi - gather(px, q), length), yi - gather(py, q));
      const Double4 wj = blend(fluid(q), w, splat(0.0));
      for (int m = 0; m < 4; ++m) {
        sum_i += w[m];
        rho[q.j[m]] += wj[m];
      }
    }
    if (k < end) {
      const std::size_t used = end - k;
      const Quad q = tail_quad(neighbours, k, used, i);
      const Double4 w = lane.weight(minimum_image(xi - gather(px, q), length), yi - gather(py, q));
      const Double4 wj = blend(fluid(q), w, splat(0.0));
      for (std::size_t m = 0; m < used; ++m) {
        sum_i += w[m];
        rho[q.j[m]] += wj[m];
      }
    }
    if (kind[i] == particles::Kind::fluid) rho[i] += sum_i;
  }
}

// The force pass's constants and SphPairLaw::force_over_r lane by lane: the kernel
// gradient (SmoothingKernel::gradient_over_r of sqrt(r2)), MonaghanViscosity::term,
// CorePotential::force_over_r, in their operations' order.
template <class Unused = void>
struct ForceLanes {
  Double4 one, zero, inv_h, gscale, visc, eps, mm, core_a2, core_inv_a2, core_scale;
  explicit ForceLanes(const SphPairLaw& law)
      : one(splat(1.0)),
        zero(splat(0.0)),
        inv_h(splat(law.kernel.inv_support())),
        gscale(splat(law.kernel.gradient_scale())),
        visc(splat(-16.0 * law.viscosity.kinematic_viscosity())),
        eps(splat(law.viscosity.regulariser())),
        mm(splat(law.mass * law.mass)),
        core_a2(splat(law.core.cutoff2())),
        core_inv_a2(splat(1.0 / law.core.cutoff2())),
        core_scale(splat(2.0 * law.core.force() / law.core.cutoff())) {}
  // s of F_i = s (r_i - r_j) from r^2, rho_i + rho_j, P_i + P_j and v_ij . r_ij.
  template <class V>
    requires std::same_as<V, Double4>
  [[gnu::always_inline]] V force_over_r(V r2, V rho_sum, V pressure_sum, V v_dot_r) const noexcept {
    const V t0 = one - sqrt4(r2) * inv_h;
    const V t = blend(t0 < zero, zero, t0);  // std::max(1 - r/h, 0)
    const V g = gscale * t * t;
    const V s_visc = visc * v_dot_r / (rho_sum * (r2 + eps));
    const V c = one - r2 * core_inv_a2;
    const V core = blend(r2 < core_a2, core_scale * c * c * c, zero);
    return mm * (pressure_sum + s_visc) * g + core;
  }
};

// Fluid-fluid forces over rows [first, last), both ends (add_fluid_forces_team).
template <class Unused = void>
[[gnu::always_inline]] inline void fluid_force_rows4(const particles::PairList& list, std::size_t first,
                                                     std::size_t last, double length, const FluidView& v,
                                                     const SphPairLaw& law, double* __restrict fx,
                                                     double* __restrict fy) {
  const std::size_t* offsets = list.offsets.data();
  const std::int32_t* neighbours = list.neighbours.data();
  const double* __restrict px = v.x;
  const double* __restrict py = v.y;
  const double* __restrict pvx = v.vx;
  const double* __restrict pvy = v.vy;
  const double* __restrict prho = v.density;
  const double* __restrict pp = v.pressure_term;
  const ForceLanes<> lane(law);
  for (std::size_t i = first; i < last; ++i) {
    const Double4 xi = splat(px[i]), yi = splat(py[i]), vxi = splat(pvx[i]), vyi = splat(pvy[i]);
    const Double4 rho_i = splat(prho[i]), p_i = splat(pp[i]);
    double fxi = 0.0, fyi = 0.0;
    std::size_t k = offsets[i];
    const std::size_t end = offsets[i + 1];
    // gx, gy of the quad q (the scalar loop's s * dx, s * dy).
    auto evaluate = [&](const Quad& q, Double4& gx, Double4& gy) __attribute__((always_inline)) {
      const Double4 dx = minimum_image(xi - gather(px, q), length), dy = yi - gather(py, q);
      const Double4 r2 = dx * dx + dy * dy;
      const Double4 v_dot_r = (vxi - gather(pvx, q)) * dx + (vyi - gather(pvy, q)) * dy;
      const Double4 s = lane.force_over_r(r2, rho_i + gather(prho, q), p_i + gather(pp, q), v_dot_r);
      gx = s * dx;
      gy = s * dy;
    };
    for (; k + 4 <= end; k += 4) {
      const Quad q = full_quad(neighbours, k);
      Double4 gx, gy;
      evaluate(q, gx, gy);
      for (int m = 0; m < 4; ++m) {
        fxi += gx[m];
        fyi += gy[m];
        fx[q.j[m]] -= gx[m];
        fy[q.j[m]] -= gy[m];
      }
    }
    if (k < end) {
      const std::size_t used = end - k;
      const Quad q = tail_quad(neighbours, k, used, i);
      Double4 gx, gy;
      evaluate(q, gx, gy);
      for (std::size_t m = 0; m < used; ++m) {
        fxi += gx[m];
        fyi += gy[m];
        fx[q.j[m]] -= gx[m];
        fy[q.j[m]] -= gy[m];
      }
    }
    fx[i] += fxi;
    fy[i] += fyi;
  }
}

#if defined(__x86_64__) || defined(__i386__)
template <class Unused = void>
__attribute__((target("avx2"))) void density_rows4_avx2(const particles::PairList& list, std::size_t first,
                                                        std::size_t last, double length, const double* px,
                                                        const double* py, const SmoothingKernel& kernel,
                                                        double mass, double* rho) {
  density_rows4(list, first, last, length, px, py, kernel, mass, rho);
}
template <class Unused = void>
__attribute__((target("avx2"))) void density_fluid_only_rows4_avx2(const particles::PairList& list, std::size_t first,
                                                                   std::size_t last, double length, const double* px,
                                                                   const double* py, const particles::Kind* kind,
                                                                   const SmoothingKernel& kernel, double mass,
                                                                   double* rho) {
  density_fluid_only_rows4(list, first, last, length, px, py, kind, kernel, mass, rho);
}
template <class Unused = void>
__attribute__((target("avx2"))) void fluid_force_rows4_avx2(const particles::PairList& list, std::size_t first,
                                                            std::size_t last, double length, const FluidView& v,
                                                            const SphPairLaw& law, double* fx, double* fy) {
  fluid_force_rows4(list, first, last, length, v, law, fx, fy);
}
inline bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#define SUSPENSION_SPH_LANES 1
#endif
}  // namespace lanes

// Which ends of a pair a density pass adds to.
enum class DensitySides { both, fluid_only };

// rho += m w(r) over the pairs of `list` (the self term is added by the caller). With
// fluid_only, only an end of kind fluid receives (fluid-wall, fluid-member lists).
// Branch-free over the skin candidates (w = 0 beyond h).
template <DensitySides sides, class Image>
void add_density_team(const particles::PairList& list, const Image& image, const double* x, const double* y,
                      const particles::Kind* kind, const SmoothingKernel& kernel, double mass, ScalarAccumulator& acc,
                      int field) {
  if (list.pair_count() == 0) return;
  const int chunks = acc.chunks();
  for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
    double* __restrict rho = acc.data(t, field);
    const double* __restrict px = x;
    const double* __restrict py = y;
    const auto [first, last] = list.chunk(t, chunks);
#ifdef SUSPENSION_SPH_LANES
    if constexpr (std::is_same_v<Image, ChannelImage>) {
      if (lanes::has_avx2()) {
        if constexpr (sides == DensitySides::both) {
          lanes::density_rows4_avx2(list, first, last, image.box.length, px, py, kernel, mass, rho);
        } else {
          lanes::density_fluid_only_rows4_avx2(list, first, last, image.box.length, px, py, kind, kernel, mass, rho);
        }
        continue;
      }
    }
#endif
    for (std::size_t i = first; i < last; ++i) {
      const double xi = px[i], yi = py[i];
      double sum_i = 0.0;
      for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(list.neighbours[k]);
        const double dx = image.dx(xi - px[j]), dy = image.dy(yi - py[j]);
        const double w = mass * kernel.value_clamped(std::sqrt(dx * dx + dy * dy));
        sum_i += w;
        if constexpr (sides == DensitySides::both) {
          rho[j] += w;
        } else if (kind[j] == particles::Kind::fluid) {
          rho[j] += w;
        }
      }
      if (sides == DensitySides::both || kind[i] == particles::Kind::fluid) rho[i] += sum_i;
    }
  }
}

template <DensitySides sides, class Image>
void add_density(const particles::PairList& list, const Image& image, const double* x, const double* y,
                 const particles::Kind* kind, const SmoothingKernel& kernel, double mass, ScalarAccumulator& acc,
                 int field) {
  if (list.pair_count() == 0) return;
  const int chunks = acc.chunks();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  add_density_team<sides, Image>(list, image, x, y, kind, kernel, mass, acc, field);
}

// Fluid-fluid forces: both ends receive (Newton's third law).
template <class Image>
void add_fluid_forces_team(const particles::PairList& list, const Image& image, const FluidView& v,
                           const SphPairLaw& law, particles::ForceAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const int chunks = acc.chunks();
  for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
    // Restrict-qualified views: the force buffers never alias the inputs, so the loads of
    // the next pair need not wait for the stores of this one.
    double* __restrict fx = acc.fx(t);
    double* __restrict fy = acc.fy(t);
    const double* __restrict px = v.x;
    const double* __restrict py = v.y;
    const double* __restrict pvx = v.vx;
    const double* __restrict pvy = v.vy;
    const double* __restrict prho = v.density;
    const double* __restrict pp = v.pressure_term;
    const auto [first, last] = list.chunk(t, chunks);
#ifdef SUSPENSION_SPH_LANES
    if constexpr (std::is_same_v<Image, ChannelImage>) {
      if (lanes::has_avx2()) {
        lanes::fluid_force_rows4_avx2(list, first, last, image.box.length, v, law, fx, fy);
        continue;
      }
    }
#endif
    for (std::size_t i = first; i < last; ++i) {
      const double xi = px[i], yi = py[i], vxi = pvx[i], vyi = pvy[i];
      const double rho_i = prho[i], p_i = pp[i];
      double fxi = 0.0, fyi = 0.0;
      // Branch-free over the skin candidates: the law vanishes beyond its support.
      for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(list.neighbours[k]);
        const double dx = image.dx(xi - px[j]), dy = image.dy(yi - py[j]);
        const double r2 = dx * dx + dy * dy;
        const double v_dot_r = (vxi - pvx[j]) * dx + (vyi - pvy[j]) * dy;
        const double s = law.force_over_r(r2, rho_i, prho[j], p_i, pp[j], v_dot_r);
        fxi += s * dx;
        fyi += s * dy;
        fx[j] -= s * dx;
        fy[j] -= s * dy;
      }
      fx[i] += fxi;
      fy[i] += fyi;
    }
  }
}

template <class Image>
void add_fluid_forces(const particles::PairList& list, const Image& image, const FluidView& v,
                      const SphPairLaw& law, particles::ForceAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const int chunks = acc.chunks();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  add_fluid_forces_team<Image>(list, image, v, law, acc);
}

// The flat walls of the channel (planes y = 0 and y = L; wall particles lie outside)
// seen from the fluid: the no-slip velocity of the viscous term and the distances.
struct WallPlanes {
  double length = 1;         // L
  bool mirror = true;        // false: wall particles at rest (the paper's literal walls)
  double mirror_limit = 2;   // cap of beta (Morris et al. 1997 use 1.5; README)
  double min_distance = 0;   // floor of the fluid distance d_f in beta (length)

  // beta of Morris et al. (1997): the fluid-wall relative velocity is beta v_f, the wall
  // particle's velocity being the linear no-slip extrapolation -(d_w/d_f) v_f through the
  // plane; exact for a linear profile at a flat wall. 1 for walls at rest.
  double beta(double y_fluid, double y_wall) const noexcept {
    if (!mirror) return 1.0;
    const bool lower = y_wall < 0.5 * length;
    const double d_wall = lower ? -y_wall : y_wall - length;
    double d_fluid = lower ? y_fluid : length - y_fluid;
    if (d_fluid < min_distance) d_fluid = min_distance;
    const double b = 1.0 + d_wall / d_fluid;
    return b < mirror_limit ? b : mirror_limit;
  }
};

// Wall extrapolation (Adami, Hu & Adams 2012, without the hydrostatic term: the body force
// is parallel to the walls and the channel pressure is uniform): for every wall particle
// w, sum_f W_wf and sum_f p_f W_wf over its fluid neighbours, into fields 0 and 1.
template <class Image>
void add_wall_sums_team(const particles::PairList& list, const Image& image, const double* x, const double* y,
                        const particles::Kind* kind, const double* pressure, const SmoothingKernel& kernel,
                        ScalarAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const double h2 = kernel.support2();
  for_own_chunk_pairs(list, acc.chunks(), [&](int t) {
    double* weight = acc.data(t, 0);
    double* weighted_p = acc.data(t, 1);
    return [=, &image, &kernel](std::size_t i, std::size_t j) {
      const double dx = image.dx(x[i] - x[j]), dy = image.dy(y[i] - y[j]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= h2) return;
      const double w = kernel.value(std::sqrt(r2));
      const bool i_is_wall = kind[i] == particles::Kind::wall;
      const std::size_t wall = i_is_wall ? i : j, fluid = i_is_wall ? j : i;
      weight[wall] += w;
      weighted_p[wall] += w * pressure[fluid];
    };
  });
}

template <class Image>
void add_wall_sums(const particles::PairList& list, const Image& image, const double* x, const double* y,
                   const particles::Kind* kind, const double* pressure, const SmoothingKernel& kernel,
                   ScalarAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const int chunks = acc.chunks();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  add_wall_sums_team<Image>(list, image, x, y, kind, pressure, kernel, acc);
}

// Fluid-wall forces: only the fluid end receives (walls are frozen). The wall particle
// carries the extrapolated density and P = p/rho^2 in `v`, and the viscous term uses the
// relative velocity beta v_f (WallPlanes).
template <class Image>
void add_wall_forces_team(const particles::PairList& list, const Image& image, const FluidView& v,
                          const particles::Kind* kind, const WallPlanes& walls, const SphPairLaw& law,
                          particles::ForceAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const double h2 = law.kernel.support2();
  for_own_chunk_pairs(list, acc.chunks(), [&](int t) {
    double* fx = acc.fx(t);
    double* fy = acc.fy(t);
    return [=, &image, &v, &walls, &law](std::size_t i, std::size_t j) {
      const bool i_is_wall = kind[i] == particles::Kind::wall;
      const std::size_t f = i_is_wall ? j : i, w = i_is_wall ? i : j;
      const double dx = image.dx(v.x[f] - v.x[w]), dy = image.dy(v.y[f] - v.y[w]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= h2) return;
      const double beta = walls.beta(v.y[f], v.y[w]);
      const double v_dot_r = beta * (v.vx[f] * dx + v.vy[f] * dy);
      const double s = law.force_over_r(r2, v.density[f], v.density[w], v.pressure_term[f], v.pressure_term[w],
                                        v_dot_r);
      fx[f] += s * dx;
      fy[f] += s * dy;
    };
  });
}

template <class Image>
void add_wall_forces(const particles::PairList& list, const Image& image, const FluidView& v,
                     const particles::Kind* kind, const WallPlanes& walls, const SphPairLaw& law,
                     particles::ForceAccumulator& acc) {
  if (list.pair_count() == 0) return;
  const int chunks = acc.chunks();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  add_wall_forces_team<Image>(list, image, v, kind, walls, law, acc);
}

}  // namespace suspension::sph
