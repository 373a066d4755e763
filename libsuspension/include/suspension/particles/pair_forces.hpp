// The central-force pair loop, written once for any pair evaluator.
//
// An evaluator is a small value type with
//   double force_over_r(double r2) const;   // |F|/r, > 0 repulsive, from r^2 (no sqrt needed)
//   double energy(double r2) const;         // pair potential U(r)
// that vanishes at and beyond its cut-off (so candidates of the Verlet skin need no
// branch). The loop owns everything that is not the formula: minimum image, Newton's
// third law (each pair once: F_i += F, F_j -= F), threading and the reduction.
//
// Determinism: the rows of a pair class are split into `chunks` fixed contiguous
// chunks (PairList::chunk); chunk t accumulates into its own force buffer t; the
// buffers are summed in the order 0, 1, ..., chunks-1. The floating-point result
// depends on the chunk count (the thread count of the run), never on scheduling.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/simd.hpp>
#include <suspension/particles/team.hpp>
#include <suspension/particles/verlet_list.hpp>

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace suspension::particles {

// Per-chunk force buffers, reduced in a fixed order.
class ForceAccumulator {
 public:
  // Size for n particles and `chunks` chunks; all buffers zero.
  void reset(std::size_t n, int chunks);
  // Size for n particles (contents unspecified; compute_pair_forces zeroes them).
  void resize(std::size_t n);
  int chunks() const { return chunks_; }
  std::size_t size() const { return n_; }
  double* fx(int chunk) { return fx_[static_cast<std::size_t>(chunk)].data(); }
  double* fy(int chunk) { return fy_[static_cast<std::size_t>(chunk)].data(); }
  const double* fx(int chunk) const { return fx_[static_cast<std::size_t>(chunk)].data(); }
  const double* fy(int chunk) const { return fy_[static_cast<std::size_t>(chunk)].data(); }
  // fx = sum over chunks in order 0..chunks-1 (overwrites fx, fy).
  void reduce(std::vector<double>& fx, std::vector<double>& fy) const;
  // The same for particle i only (to fuse the reduction into another loop).
  void reduce_one(std::size_t i, double& fx, double& fy) const {
    double sx = fx_[0][i], sy = fy_[0][i];
    for (std::size_t t = 1; t < fx_.size(); ++t) {
      sx += fx_[t][i];
      sy += fy_[t][i];
    }
    fx = sx;
    fy = sy;
  }

 private:
  int chunks_ = 1;
  std::size_t n_ = 0;
  std::vector<std::vector<double>> fx_, fy_;
};

// Forces of one pair class over the rows of chunk t (accumulated into buffer t). The
// building block of add_pair_forces; callable inside an enclosing parallel region.
template <class Evaluator>
void add_chunk_forces(const PairList& pl, int t, int chunks, const ChannelBox& box_ref, const double* px,
                      const double* py, const Evaluator& pair_ref, double* fx, double* fy) {
  // Local copies: the stores to fx[j] could alias the members of objects behind
  // references, which would force a reload of every constant after every store.
  const ChannelBox box = box_ref;
  const Evaluator pair = pair_ref;
  const std::size_t* offsets = pl.offsets.data();
  const std::int32_t* neighbours = pl.neighbours.data();
  const auto [first, last] = pl.chunk(t, chunks);
  if constexpr (requires(const Evaluator& e, Double2 v) { e.force_over_r(v); }) {
    // Two pairs of a row per evaluation (a law written as a template over the real
    // type): the arithmetic, incl. the division, runs in both lanes of one SSE2
    // register; the loads and the Newton's-third-law stores stay scalar.
    const Double2 length = {box.length, box.length};
    const Double2 half = 0.5 * length;
    const Double2 minus_half = -half;
    for (std::size_t i = first; i < last; ++i) {
      const Double2 xi = {px[i], px[i]}, yi = {py[i], py[i]};
      Double2 sum_x = {0.0, 0.0}, sum_y = {0.0, 0.0};
      std::size_t k = offsets[i];
      const std::size_t end = offsets[i + 1];
      for (; k + 1 < end; k += 2) {
        const auto j0 = static_cast<std::size_t>(neighbours[k]);
        const auto j1 = static_cast<std::size_t>(neighbours[k + 1]);
        Double2 dx = xi - Double2{px[j0], px[j1]};
        dx = dx - select(dx > half, length) + select(dx < minus_half, length);  // minimum image
        const Double2 dy = yi - Double2{py[j0], py[j1]};
        const Double2 s = pair.force_over_r(dx * dx + dy * dy);
        const Double2 gx = s * dx, gy = s * dy;
        sum_x += gx;
        sum_y += gy;
        fx[j0] -= gx[0];
        fy[j0] -= gy[0];
        fx[j1] -= gx[1];
        fy[j1] -= gy[1];
      }
      double fxi = sum_x[0] + sum_x[1], fyi = sum_y[0] + sum_y[1];
      if (k < end) {  // odd row length: the last pair alone
        const auto j = static_cast<std::size_t>(neighbours[k]);
        const double dx = box.minimum_image(px[i] - px[j]);
        const double dy = py[i] - py[j];
        const double s = pair.force_over_r(dx * dx + dy * dy);
        fxi += s * dx;
        fyi += s * dy;
        fx[j] -= s * dx;
        fy[j] -= s * dy;
      }
      fx[i] += fxi;
      fy[i] += fyi;
    }
  } else {
    for (std::size_t i = first; i < last; ++i) {
      const double xi = px[i], yi = py[i];
      double fxi = 0.0, fyi = 0.0;
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(neighbours[k]);
        const double dx = box.minimum_image(xi - px[j]);
        const double dy = yi - py[j];
        // The evaluator vanishes beyond its cut-off: skin candidates need no branch.
        const double s = pair.force_over_r(dx * dx + dy * dy);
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

// Zero `acc` (sized for x.size() particles) and add the forces of every pair class:
// class k is evaluated by the k-th evaluator. One parallel region for all classes;
// each chunk only writes its own buffer, so zeroing and the classes need no barrier.
template <class... Evaluators>
void compute_pair_forces(const VerletList& list, const ChannelBox& box, const std::vector<double>& x,
                         const std::vector<double>& y, ForceAccumulator& acc, const Evaluators&... laws) {
  const int chunks = acc.chunks();
  const std::size_t n = x.size();
  acc.resize(n);
  const double* px = x.data();
  const double* py = y.data();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  {
    // A chunk belongs to a buffer, not to a thread: correct even if OpenMP gives fewer threads.
    for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
      double* fx = acc.fx(t);
      double* fy = acc.fy(t);
      std::fill(fx, fx + n, 0.0);
      std::fill(fy, fy + n, 0.0);
      int k = 0;
      (add_chunk_forces(list.pairs(k++), t, chunks, box, px, py, laws, fx, fy), ...);
    }
  }
}

// compute_pair_forces inside a parallel region (every thread of the team calls it; no
// barrier at the end: the caller synchronises before reading the buffers). `acc` must be
// sized for x.size() particles with list.touched_chunks() chunks; buffer t is zeroed and
// written only on the particles chunk t touches (list.touched(t)): with two threads each
// buffer is about half used, so zeroing and summing move half the memory.
template <class... Evaluators>
void compute_pair_forces_team(const VerletList& list, const ChannelBox& box, const std::vector<double>& x,
                              const std::vector<double>& y, ForceAccumulator& acc, const Evaluators&... laws) {
  const int chunks = acc.chunks();
  const double* px = x.data();
  const double* py = y.data();
  for_own_chunks(chunks, [&](int t) {
    const auto [lo, hi] = list.touched(t);
    double* fx = acc.fx(t);
    double* fy = acc.fy(t);
    std::fill(fx + lo, fx + hi, 0.0);
    std::fill(fy + lo, fy + hi, 0.0);
    int k = 0;
    (add_chunk_forces(list.pairs(k++), t, chunks, box, px, py, laws, fx, fy), ...);
  });
}

// The pair force on particle i after compute_pair_forces_team: the buffers of the
// chunks that touch i, summed in chunk order (deterministic).
inline void touched_force(const VerletList& list, const ForceAccumulator& acc, std::size_t i, double& fx,
                          double& fy) {
  double sx = 0.0, sy = 0.0;
  for (int t = 0; t < acc.chunks(); ++t) {
    const auto [lo, hi] = list.touched(t);
    if (i >= lo && i < hi) {
      sx += acc.fx(t)[i];
      sy += acc.fy(t)[i];
    }
  }
  fx = sx;
  fy = sy;
}

// Add the forces of one pair class of `list`, evaluated by `pair`, into `acc`
// (which must be sized and zeroed: reset()).
template <class Evaluator>
void add_pair_forces(const VerletList& list, int pair_class, const ChannelBox& box,
                     const std::vector<double>& x, const std::vector<double>& y,
                     const Evaluator& pair, ForceAccumulator& acc) {
  const PairList& pl = list.pairs(pair_class);
  if (pl.pair_count() == 0) return;
  const int chunks = acc.chunks();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  {
    for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
      add_chunk_forces(pl, t, chunks, box, x.data(), y.data(), pair, acc.fx(t), acc.fy(t));
    }
  }
}

// Total pair energy of one pair class (pairs within the cut-off), summed per chunk and
// then in chunk order (deterministic).
template <class Evaluator>
double pair_energy(const VerletList& list, int pair_class, const ChannelBox& box,
                   const std::vector<double>& x, const std::vector<double>& y,
                   const Evaluator& pair, int chunks) {
  const PairList& pl = list.pairs(pair_class);
  if (pl.pair_count() == 0) return 0.0;
  if (chunks < 1) chunks = 1;
  std::vector<double> partial(static_cast<std::size_t>(chunks), 0.0);
  const double cutoff2 = list.cutoff() * list.cutoff();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  {
    for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
      const auto [first, last] = pl.chunk(t, chunks);
      double sum = 0.0;
      for (std::size_t i = first; i < last; ++i) {
        for (std::size_t k = pl.offsets[i]; k < pl.offsets[i + 1]; ++k) {
          const auto j = static_cast<std::size_t>(pl.neighbours[k]);
          const double dx = box.minimum_image(x[i] - x[j]);
          const double dy = y[i] - y[j];
          const double r2 = dx * dx + dy * dy;
          if (r2 < cutoff2) sum += pair.energy(r2);
        }
      }
      partial[static_cast<std::size_t>(t)] = sum;
    }
  }
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace suspension::particles
