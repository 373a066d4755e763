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

#include <omp.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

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
