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
#include <concepts>
#include <cstddef>
#include <type_traits>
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

// One pair (i, j) of row i, scalar: the force on i added to (fxi, fyi), minus it to j
// (Newton's third law). dx with the minimum image; the evaluator is 0 beyond its cut-off.
template <class Evaluator>
[[gnu::always_inline]] inline void add_one_pair(const ChannelBox& box, const Evaluator& pair, double xi, double yi,
                                                const double* px, const double* py, std::size_t j, double& fxi,
                                                double& fyi, double* fx, double* fy) {
  const double dx = box.minimum_image(xi - px[j]);
  const double dy = yi - py[j];
  const double s = pair.force_over_r(dx * dx + dy * dy);
  fxi += s * dx;
  fyi += s * dy;
  fx[j] -= s * dx;
  fy[j] -= s * dy;
}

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
        add_one_pair(box, pair, px[i], py[i], px, py, static_cast<std::size_t>(neighbours[k]), fxi, fyi, fx, fy);
      }
      fx[i] += fxi;
      fy[i] += fyi;
    }
  } else {
    for (std::size_t i = first; i < last; ++i) {
      const double xi = px[i], yi = py[i];
      double fxi = 0.0, fyi = 0.0;
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        add_one_pair(box, pair, xi, yi, px, py, static_cast<std::size_t>(neighbours[k]), fxi, fyi, fx, fy);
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

// ---------------------------------------------------------------- interleaved layout
// The pair loop of the PD step: positions interleaved, xy = (x0, y0, x1, y1, ...), and
// interleaved per-chunk force buffers (a neighbour's x, y and fx, fy share one cache
// line instead of lying in four arrays), four pairs per evaluation (packed_rows4).
class PackedForces {
 public:
  // Size for n particles and `chunks` chunks (contents unspecified: the team loop zeroes
  // what it uses).
  void reset(std::size_t n, int chunks) {
    chunks_ = chunks < 1 ? 1 : chunks;
    n_ = n;
    f_.resize(static_cast<std::size_t>(chunks_));
    for (auto& b : f_) b.assign(2 * n, 0.0);
  }
  int chunks() const { return chunks_; }
  std::size_t size() const { return n_; }
  double* f(int chunk) { return f_[static_cast<std::size_t>(chunk)].data(); }
  const double* f(int chunk) const { return f_[static_cast<std::size_t>(chunk)].data(); }

 private:
  int chunks_ = 1;
  std::size_t n_ = 0;
  std::vector<std::vector<double>> f_;
};

// The potential energy of the pairs of a force evaluation (the step before a sample):
// the pair loop stores r^2 of every listed pair within the cut-off, in list order, into
// its chunk's buffer (a law with two branches, eq. 6: into one buffer per branch); the
// energies are then evaluated over the contiguous buffers and summed (pair_energy_sum),
// per chunk, then the chunks in order. step_pair_energy, the separate pass, collects the
// same r^2 (the packed minimum image adds or subtracts exactly what minimum_image does)
// and sums them the same way, so the two have the same bits; what is saved is the second
// walk over the list and its unpredictable branches.
class PairEnergySums {
 public:
  // Size for `classes` pair classes and `chunks` chunks.
  void reset(int classes, int chunks) {
    classes_ = classes;
    chunks_ = chunks < 1 ? 1 : chunks;
    r2_.resize(static_cast<std::size_t>(chunks_));
    outer_r2_.resize(static_cast<std::size_t>(chunks_));
    partial_.assign(static_cast<std::size_t>(classes_ * chunks_), 0.0);
  }
  int classes() const { return classes_; }
  int chunks() const { return chunks_; }
  // Chunk t's r^2 buffers (all pairs, or a two-branch law's inner branch; its outer
  // branch), with room for `pairs` values and an 8-value tail (pair_energy_sum).
  double* r2(int t, std::size_t pairs) { return sized(r2_[static_cast<std::size_t>(t)], pairs); }
  double* outer_r2(int t, std::size_t pairs) { return sized(outer_r2_[static_cast<std::size_t>(t)], pairs); }
  double& partial(int pair_class, int t) { return partial_[static_cast<std::size_t>(pair_class * chunks_ + t)]; }
  // The sum over the classes of (the sum over the chunks in order): pair_energy's order.
  double total() const {
    double e = 0.0;
    for (int k = 0; k < classes_; ++k) {
      double sum = 0.0;
      for (int t = 0; t < chunks_; ++t) sum += partial_[static_cast<std::size_t>(k * chunks_ + t)];
      e = k == 0 ? sum : e + sum;
    }
    return e;
  }

 private:
  static double* sized(std::vector<double>& b, std::size_t pairs) {
    if (b.size() < pairs + 8) b.resize(pairs + 8);
    return b.data();
  }
  int classes_ = 1, chunks_ = 1;
  std::vector<std::vector<double>> r2_, outer_r2_;
  std::vector<double> partial_;
};

// A pair law whose energy has two branches, evaluated four pairs at a time each
// (interactions::SplinePair, eq. 6: the k = 1 branch and the spline branch).
template <class Evaluator>
concept TwoBranchEnergy = requires(const Evaluator& e, Double4 v) {
  e.energy4_inner(v);
  e.energy4_outer(v);
  { e.energy_branch2() } -> std::convertible_to<double>;
};

// The sum of the energies of the pairs within the cut-off whose r^2 are in the buffers,
// in a fixed order given the buffers (each has room for 8 more values).
// A two-branch law: `inner` holds the pairs with r^2 < energy_branch2(), `outer` the rest,
// each in list order; each branch's own formula (not both, picked per lane, as energy()
// does) over its buffer eight at a time into eight lane sums (value k of a buffer into
// lane k mod 8, the inner buffer first; the tails padded with 4 cut-off^2, where both
// branches give +0), combined as (lanes 0-3 + lanes 4-7), then (0 + 1) + (2 + 3). Issue 14:
// half the work of evaluating both branches for every pair, and no chain of one add per
// pair (~4 cycles a pair) as in a single running sum.
// Any other law: `inner` holds all pairs (outer unused), summed one by one in list order
// (pair_energy's order).
template <class Evaluator>
[[gnu::always_inline]] inline double pair_energy_sum(const Evaluator& pair, double* inner, std::size_t inner_count,
                                                     double* outer, std::size_t outer_count) {
  if constexpr (TwoBranchEnergy<Evaluator>) {
    const double far2 = 4.0 * pair.cutoff2();
    for (std::size_t m = inner_count; m % 8 != 0; ++m) inner[m] = far2;
    for (std::size_t m = outer_count; m % 8 != 0; ++m) outer[m] = far2;
    Double4 low = {0.0, 0.0, 0.0, 0.0}, high = low;
    for (std::size_t k = 0; k < inner_count; k += 8) {
      low += pair.energy4_inner(Double4{inner[k], inner[k + 1], inner[k + 2], inner[k + 3]});
      high += pair.energy4_inner(Double4{inner[k + 4], inner[k + 5], inner[k + 6], inner[k + 7]});
    }
    for (std::size_t k = 0; k < outer_count; k += 8) {
      low += pair.energy4_outer(Double4{outer[k], outer[k + 1], outer[k + 2], outer[k + 3]});
      high += pair.energy4_outer(Double4{outer[k + 4], outer[k + 5], outer[k + 6], outer[k + 7]});
    }
    const Double4 lanes = low + high;
    return (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
  } else {
    (void)outer;
    (void)outer_count;
    double sum = 0.0;
    for (std::size_t k = 0; k < inner_count; ++k) sum += pair.energy(inner[k]);
    return sum;
  }
}

// Rows [first, last), four pairs of a row per evaluation (Double4 lanes; the evaluator's
// force_over_r is a template over the real type). A row's last 1-3 pairs go through one
// more evaluation whose unused lanes are the particle itself (distance 0) with r^2
// replaced by 4 cut-off^2, where every evaluator is exactly 0. The four lanes are summed
// separately and combined as (0 + 1) + (2 + 3): the order is fixed by the list alone.
//
// With `energy` set (the step before a sample), r^2 of every pair within energy.cutoff2
// (pair_energy's test: the list's cut-off) is also appended in list order to energy.r2 (a
// two-branch law: to energy.r2 or energy.outer_r2 by branch) and the chunk's energy sum
// stored in *energy.sum (PairEnergySums, pair_energy_sum).
struct PairEnergyOut {
  double* r2 = nullptr;       // room for the chunk's pairs (PairEnergySums::r2)
  double* outer_r2 = nullptr; // a two-branch law's outer branch (PairEnergySums::outer_r2)
  double cutoff2 = 0.0;       // the list's cut-off^2
  double* sum = nullptr;      // the chunk's energy of this class
};

template <class Evaluator, bool with_energy = false>
[[gnu::always_inline]] inline void packed_rows4(const PairList& pl, std::size_t first, std::size_t last,
                                                const ChannelBox& box, const double* xy, const Evaluator& pair,
                                                double* f, const PairEnergyOut energy = {}) {
  [[maybe_unused]] std::size_t stored = 0, stored_outer = 0;  // r^2 values within the cut-off so far
  [[maybe_unused]] double* const r2_out = energy.r2;
  [[maybe_unused]] double* const outer_out = energy.outer_r2;
  [[maybe_unused]] const double energy_cut2 = energy.cutoff2;
  [[maybe_unused]] double branch2 = 0.0;  // a two-branch law: r^2 below -> energy.r2, else energy.outer_r2
  if constexpr (TwoBranchEnergy<Evaluator>) branch2 = pair.energy_branch2();
  [[maybe_unused]] const Double4 cut4 = {energy_cut2, energy_cut2, energy_cut2, energy_cut2};
  [[maybe_unused]] const Double4 branch4 = {branch2, branch2, branch2, branch2};
  // Branch-free compaction of lanes 0 .. lanes-1: every r^2 is stored, a count advances
  // only for a pair within the cut-off (and on its branch), by the lane's compare mask
  // (0 or -1) rather than a bool (which GCC turns into branches).
  [[maybe_unused]] auto keep = [&](const Double4 r2, std::size_t lanes) {
    const Mask4 within = r2 < cut4;
    if constexpr (TwoBranchEnergy<Evaluator>) {
      const Mask4 inner = within & (r2 < branch4), outer = within & ~(r2 < branch4);
      for (std::size_t m = 0; m < lanes; ++m) {
        r2_out[stored] = r2[m];
        outer_out[stored_outer] = r2[m];
        stored -= static_cast<std::size_t>(inner[m]);
        stored_outer -= static_cast<std::size_t>(outer[m]);
      }
    } else {
      for (std::size_t m = 0; m < lanes; ++m) {
        r2_out[stored] = r2[m];
        stored -= static_cast<std::size_t>(within[m]);
      }
    }
  };
  const std::size_t* offsets = pl.offsets.data();
  const std::int32_t* neighbours = pl.neighbours.data();
  const Double4 length = {box.length, box.length, box.length, box.length};
  const Double4 half = 0.5 * length;
  const Double4 minus_half = -half;
  const double far2 = 4.0 * pair.cutoff2();
  const Double4 far = {far2, far2, far2, far2};
  for (std::size_t i = first; i < last; ++i) {
    const double xi = xy[2 * i], yi = xy[2 * i + 1];
    const Double4 xi4 = {xi, xi, xi, xi}, yi4 = {yi, yi, yi, yi};
    Double4 sum_x = {0.0, 0.0, 0.0, 0.0}, sum_y = {0.0, 0.0, 0.0, 0.0};
    std::size_t k = offsets[i];
    const std::size_t end = offsets[i + 1];
    for (; k + 3 < end; k += 4) {
      const auto j0 = static_cast<std::size_t>(neighbours[k]);
      const auto j1 = static_cast<std::size_t>(neighbours[k + 1]);
      const auto j2 = static_cast<std::size_t>(neighbours[k + 2]);
      const auto j3 = static_cast<std::size_t>(neighbours[k + 3]);
      Double4 dx = xi4 - Double4{xy[2 * j0], xy[2 * j1], xy[2 * j2], xy[2 * j3]};
      dx = dx - select(dx > half, length) + select(dx < minus_half, length);  // minimum image
      const Double4 dy = yi4 - Double4{xy[2 * j0 + 1], xy[2 * j1 + 1], xy[2 * j2 + 1], xy[2 * j3 + 1]};
      const Double4 r2 = dx * dx + dy * dy;
      if constexpr (with_energy) keep(r2, 4);
      const Double4 s = pair.force_over_r(r2);
      const Double4 gx = s * dx, gy = s * dy;
      sum_x += gx;
      sum_y += gy;
      f[2 * j0] -= gx[0];
      f[2 * j0 + 1] -= gy[0];
      f[2 * j1] -= gx[1];
      f[2 * j1 + 1] -= gy[1];
      f[2 * j2] -= gx[2];
      f[2 * j2 + 1] -= gy[2];
      f[2 * j3] -= gx[3];
      f[2 * j3 + 1] -= gy[3];
    }
    if (k < end) {
      const std::size_t m = end - k;  // 1, 2 or 3 pairs left
      const auto j0 = static_cast<std::size_t>(neighbours[k]);
      const std::size_t j1 = m > 1 ? static_cast<std::size_t>(neighbours[k + 1]) : i;
      const std::size_t j2 = m > 2 ? static_cast<std::size_t>(neighbours[k + 2]) : i;
      const std::int64_t on1 = m > 1 ? -1 : 0, on2 = m > 2 ? -1 : 0;
      const Mask4 used = {-1, on1, on2, 0};
      Double4 dx = xi4 - Double4{xy[2 * j0], xy[2 * j1], xy[2 * j2], xi};
      dx = dx - select(dx > half, length) + select(dx < minus_half, length);
      const Double4 dy = yi4 - Double4{xy[2 * j0 + 1], xy[2 * j1 + 1], xy[2 * j2 + 1], yi};
      const Double4 r2 = select(used, dx * dx + dy * dy) + select(~used, far);
      if constexpr (with_energy) keep(r2, m);
      const Double4 s = pair.force_over_r(r2);
      const Double4 gx = s * dx, gy = s * dy;  // 0 in the unused lanes (dx = dy = 0)
      sum_x += gx;
      sum_y += gy;
      f[2 * j0] -= gx[0];
      f[2 * j0 + 1] -= gy[0];
      if (m > 1) {
        f[2 * j1] -= gx[1];
        f[2 * j1 + 1] -= gy[1];
      }
      if (m > 2) {
        f[2 * j2] -= gx[2];
        f[2 * j2 + 1] -= gy[2];
      }
    }
    f[2 * i] += (sum_x[0] + sum_x[1]) + (sum_x[2] + sum_x[3]);
    f[2 * i + 1] += (sum_y[0] + sum_y[1]) + (sum_y[2] + sum_y[3]);
  }
  if constexpr (with_energy) *energy.sum = pair_energy_sum(pair, r2_out, stored, outer_out, stored_outer);
}

// The same loop compiled twice, chosen at run time: with AVX2 (one 4-lane register per
// Double4; no FMA, so the same bits as the baseline build) and for baseline x86-64.
template <class Evaluator, bool with_energy = false>
void packed_rows4_baseline(const PairList& pl, std::size_t first, std::size_t last, const ChannelBox& box,
                           const double* xy, const Evaluator& pair, double* f, const PairEnergyOut energy = {}) {
  packed_rows4<Evaluator, with_energy>(pl, first, last, box, xy, pair, f, energy);
}
#if defined(__x86_64__) || defined(__i386__)
template <class Evaluator, bool with_energy = false>
__attribute__((target("avx2"))) void packed_rows4_avx2(const PairList& pl, std::size_t first, std::size_t last,
                                                       const ChannelBox& box, const double* xy, const Evaluator& pair,
                                                       double* f, const PairEnergyOut energy = {}) {
  packed_rows4<Evaluator, with_energy>(pl, first, last, box, xy, pair, f, energy);
}
inline bool cpu_has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#endif

template <class Evaluator, bool with_energy = false>
void add_chunk_forces_packed(const PairList& pl, int t, int chunks, const ChannelBox& box_ref, const double* xy,
                             const Evaluator& pair_ref, double* f, const PairEnergyOut energy = {}) {
  if (pl.pair_count() == 0) {  // (PD's cluster kernel: the list of a pure fluid is empty)
    if constexpr (with_energy) *energy.sum = 0.0;  // what the loop sums over no pairs: +0
    return;
  }
  const ChannelBox box = box_ref;   // local copies (see add_chunk_forces)
  const Evaluator pair = pair_ref;
  const auto [first, last] = pl.chunk(t, chunks);
#if defined(__x86_64__) || defined(__i386__)
  if (cpu_has_avx2()) {
    packed_rows4_avx2<Evaluator, with_energy>(pl, first, last, box, xy, pair, f, energy);
    return;
  }
#endif
  packed_rows4_baseline<Evaluator, with_energy>(pl, first, last, box, xy, pair, f, energy);
}

// compute_pair_forces_team on the interleaved layout (every thread of a region calls it;
// no barrier at the end). `acc` sized for the list's particles, list.touched_chunks() chunks.
// With `energy` (sized for the classes and chunks: PairEnergySums::reset), also the
// potential energy of the listed pairs, with the bits of pair_energy (energy->total()
// after the team's next barrier).
template <class... Evaluators>
void compute_packed_forces_team(const VerletList& list, const ChannelBox& box, const double* xy,
                                PackedForces& acc, PairEnergySums* energy, const Evaluators&... laws) {
  const int chunks = acc.chunks();
  for_own_chunks(chunks, [&](int t) {
    const auto [lo, hi] = list.touched(t);
    double* f = acc.f(t);
    std::fill(f + 2 * lo, f + 2 * hi, 0.0);
    int k = 0;
    if (energy == nullptr) {
      (add_chunk_forces_packed(list.pairs(k++), t, chunks, box, xy, laws, f), ...);
      return;
    }
    const double cutoff2 = list.cutoff() * list.cutoff();
    auto with_energy = [&](const PairList& pl, int pair_class, const auto& law) {
      const auto [first, last] = pl.chunk(t, chunks);
      const std::size_t pairs = first < last ? pl.offsets[last] - pl.offsets[first] : 0;
      using Law = std::decay_t<decltype(law)>;
      double* outer = TwoBranchEnergy<Law> ? energy->outer_r2(t, pairs) : nullptr;
      const PairEnergyOut out{energy->r2(t, pairs), outer, cutoff2, &energy->partial(pair_class, t)};
      add_chunk_forces_packed<Law, true>(pl, t, chunks, box, xy, law, f, out);
    };
    ((with_energy(list.pairs(k), k, laws), ++k), ...);
  });
}

inline void touched_force(const VerletList& list, const PackedForces& acc, std::size_t i, double& fx, double& fy) {
  double sx = 0.0, sy = 0.0;
  for (int t = 0; t < acc.chunks(); ++t) {
    const auto [lo, hi] = list.touched(t);
    if (i >= lo && i < hi) {
      sx += acc.f(t)[2 * i];
      sy += acc.f(t)[2 * i + 1];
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

// r^2 of every listed pair of rows [first, last) within cutoff2, in list order, to visit(r2):
// the walk that pair_energy and step_pair_energy share (scalar minimum image).
template <class Visit>
inline void for_each_r2_within(const PairList& pl, std::size_t first, std::size_t last, const ChannelBox& box,
                               const std::vector<double>& x, const std::vector<double>& y, double cutoff2,
                               Visit&& visit) {
  for (std::size_t i = first; i < last; ++i) {
    for (std::size_t k = pl.offsets[i]; k < pl.offsets[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(pl.neighbours[k]);
      const double dx = box.minimum_image(x[i] - x[j]);
      const double dy = y[i] - y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 < cutoff2) visit(r2);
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
      for_each_r2_within(pl, first, last, box, x, y, cutoff2, [&](double r2) { sum += pair.energy(r2); });
      partial[static_cast<std::size_t>(t)] = sum;
    }
  }
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

// The separate pass with the bits of the force loop's energy (compute_packed_forces_team
// with PairEnergySums): per chunk the r^2 of the listed pairs within the cut-off in list
// order (a two-branch law: per branch), summed by pair_energy_sum, the chunks added in
// order. For a law with one formula that is pair_energy's sum.
template <class Evaluator>
double step_pair_energy(const VerletList& list, int pair_class, const ChannelBox& box, const std::vector<double>& x,
                        const std::vector<double>& y, const Evaluator& pair, int chunks) {
  if constexpr (!TwoBranchEnergy<Evaluator>) {
    return pair_energy(list, pair_class, box, x, y, pair, chunks);
  } else {
    const PairList& pl = list.pairs(pair_class);
    if (pl.pair_count() == 0) return 0.0;
    if (chunks < 1) chunks = 1;
    std::vector<double> partial(static_cast<std::size_t>(chunks), 0.0);
    const double cutoff2 = list.cutoff() * list.cutoff();
    const double branch2 = pair.energy_branch2();
#pragma omp parallel num_threads(chunks) if (chunks > 1)
    {
      std::vector<double> inner, outer;
      for (int t = omp_get_thread_num(); t < chunks; t += omp_get_num_threads()) {
        const auto [first, last] = pl.chunk(t, chunks);
        inner.clear();
        outer.clear();
        for_each_r2_within(pl, first, last, box, x, y, cutoff2,
                           [&](double r2) { (r2 < branch2 ? inner : outer).push_back(r2); });
        const std::size_t inner_count = inner.size(), outer_count = outer.size();
        inner.resize(inner_count + 8);
        outer.resize(outer_count + 8);
        partial[static_cast<std::size_t>(t)] =
            pair_energy_sum(pair, inner.data(), inner_count, outer.data(), outer_count);
      }
    }
    double total = 0.0;
    for (double p : partial) total += p;
    return total;
  }
}

}  // namespace suspension::particles
