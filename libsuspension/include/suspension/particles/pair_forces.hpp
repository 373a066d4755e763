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
#include <suspension/particles/verlet_list.hpp>

#include <omp.h>

#include <cstddef>
#include <vector>

namespace suspension::particles {

// Per-chunk force buffers, reduced in a fixed order.
class ForceAccumulator {
 public:
  // Size for n particles and `chunks` chunks; all buffers zero.
  void reset(std::size_t n, int chunks);
  int chunks() const { return chunks_; }
  std::size_t size() const { return n_; }
  double* fx(int chunk) { return fx_[static_cast<std::size_t>(chunk)].data(); }
  double* fy(int chunk) { return fy_[static_cast<std::size_t>(chunk)].data(); }
  // fx = sum over chunks in order 0..chunks-1 (overwrites fx, fy).
  void reduce(std::vector<double>& fx, std::vector<double>& fy) const;

 private:
  int chunks_ = 1;
  std::size_t n_ = 0;
  std::vector<std::vector<double>> fx_, fy_;
};

// Add the forces of one pair class of `list`, evaluated by `pair`, into `acc`.
template <class Evaluator>
void add_pair_forces(const VerletList& list, int pair_class, const ChannelBox& box,
                     const std::vector<double>& x, const std::vector<double>& y,
                     const Evaluator& pair, ForceAccumulator& acc) {
  const PairList& pl = list.pairs(pair_class);
  if (pl.pair_count() == 0) return;
  const int chunks = acc.chunks();
  const std::size_t* offsets = pl.offsets.data();
  const std::int32_t* neighbours = pl.neighbours.data();
  const double* px = x.data();
  const double* py = y.data();
#pragma omp parallel num_threads(chunks)
  {
    // A chunk belongs to a buffer, not to a thread: correct even if OpenMP gives fewer threads.
    for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
      double* fx = acc.fx(t);
      double* fy = acc.fy(t);
      const auto [first, last] = pl.chunk(t, chunks);
      for (std::size_t i = first; i < last; ++i) {
        const double xi = px[i], yi = py[i];
        double fxi = 0.0, fyi = 0.0;
        for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
          const auto j = static_cast<std::size_t>(neighbours[k]);
          const double dx = box.minimum_image(xi - px[j]);
          const double dy = yi - py[j];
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
#pragma omp parallel num_threads(chunks)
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
