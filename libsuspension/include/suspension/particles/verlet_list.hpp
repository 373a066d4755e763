// Half Verlet (neighbour) list with a skin, built from the cell grid.
//
// Every pair closer than cutoff + skin at build time is stored once, in the row of one
// of its two particles, and sorted into one of several pair classes by a `classify`
// functor (PD: class 0 = the fluid law (6) for fluid-fluid, fluid-wall, fluid-disc and
// disc-wall pairs, class 1 = the repulsive disc-disc law; -1 = no interaction: wall-wall,
// members of the same disc). A class is a CSR list (offsets by particle, neighbour
// indices), so the force loop of each law is one branch-free loop over one evaluator.
//
// The list stays valid while no particle has moved more than skin/2 since the build
// (needs_rebuild()). The build is deterministic: the same positions give the same list
// whatever the thread count (threads only split the work). Positions need not be
// wrapped into [0, L); they must not change by a period between builds.
#pragma once

#include <suspension/particles/cell_grid.hpp>
#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/team.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace suspension::particles {

namespace detail {
// One uniform-class row of the list build: the candidates in the cell-order slots
// [lo[r], hi[r]), r < ranges (the particle in slot s is sorted[s], or s itself when
// `identity`: after the spatial sort), within range2 of (xi, yi), are appended to o[m..]
// in slot order; returns the new m and widens [low, high] by every candidate. Four
// candidates per evaluation (the last 1-3 of a range in lanes masked off): the distances
// are the scalar loop's numbers (x - L or x + L selected as minimum_image does, the same
// products and sum), so the kept set and its order, hence the list, are the same bits;
// the compaction stays branch-free and scalar. o must have room for every candidate + 3.
template <bool identity>
[[gnu::always_inline]] inline std::size_t near_candidates(const ChannelBox& box, double xi, double yi, const double* x,
                                                          const double* y, const std::int32_t* sorted, const int* lo,
                                                          const int* hi, int ranges, double range2, std::int32_t* o,
                                                          std::size_t m, std::int32_t& low, std::int32_t& high) {
  using V = double __attribute__((vector_size(32)));
  using M = std::int64_t __attribute__((vector_size(32)));
  const double length = box.length;
  const V l4 = {length, length, length, length};
  const V half = 0.5 * l4, minus_half = -half;
  const V xi4 = {xi, xi, xi, xi}, yi4 = {yi, yi, yi, yi};
  const V r4 = {range2, range2, range2, range2};
  const M lane = {0, 1, 2, 3};
  std::int32_t lowest = low, highest = high;
  for (int r = 0; r < ranges; ++r) {
    const int first = lo[r], last = hi[r];
    for (int s = first; s < last; s += 4) {
      const int left = last - s;  // >= 1
      std::int32_t j[4];
      V xv, yv;
      if (identity && left >= 4) {
        for (int q = 0; q < 4; ++q) j[q] = s + q;
        __builtin_memcpy(&xv, x + s, sizeof xv);
        __builtin_memcpy(&yv, y + s, sizeof yv);
      } else {
        for (int q = 0; q < 4; ++q) {
          const int slot = s + (q < left ? q : left - 1);  // unused lanes repeat the last candidate
          j[q] = identity ? slot : sorted[slot];
        }
        xv = V{x[j[0]], x[j[1]], x[j[2]], x[j[3]]};
        yv = V{y[j[0]], y[j[1]], y[j[2]], y[j[3]]};
      }
      V dx = xi4 - xv;
      dx = dx - reinterpret_cast<V>(reinterpret_cast<M>(l4) & (dx > half)) +
           reinterpret_cast<V>(reinterpret_cast<M>(l4) & (dx < minus_half));
      const V dy = yi4 - yv;
      const M used = lane < M{left, left, left, left};
      const M near = (dx * dx + dy * dy < r4) & used;  // -1 or 0 per lane
      for (int q = 0; q < 4; ++q) {
        o[m] = j[q];
        m -= static_cast<std::size_t>(near[q]);
      }
      if constexpr (identity) {
        lowest = std::min(lowest, j[0]);
        highest = std::max(highest, j[3]);  // the last used slot (unused lanes repeat it)
      } else {
        lowest = std::min({lowest, j[0], j[1], j[2], j[3]});
        highest = std::max({highest, j[0], j[1], j[2], j[3]});
      }
    }
  }
  low = lowest;
  high = highest;
  return m;
}
template <bool identity>
std::size_t near_candidates_baseline(const ChannelBox& box, double xi, double yi, const double* x, const double* y,
                                     const std::int32_t* sorted, const int* lo, const int* hi, int ranges,
                                     double range2, std::int32_t* o, std::size_t m, std::int32_t& low,
                                     std::int32_t& high) {
  return near_candidates<identity>(box, xi, yi, x, y, sorted, lo, hi, ranges, range2, o, m, low, high);
}
#if defined(__x86_64__) || defined(__i386__)
// The same compiled for AVX2 (no FMA: the same bits), chosen at run time.
template <bool identity>
__attribute__((target("avx2"))) std::size_t near_candidates_avx2(const ChannelBox& box, double xi, double yi,
                                                                 const double* x, const double* y,
                                                                 const std::int32_t* sorted, const int* lo,
                                                                 const int* hi, int ranges, double range2,
                                                                 std::int32_t* o, std::size_t m, std::int32_t& low,
                                                                 std::int32_t& high) {
  return near_candidates<identity>(box, xi, yi, x, y, sorted, lo, hi, ranges, range2, o, m, low, high);
}
inline bool build_has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#endif
template <bool identity>
std::size_t near_candidates_dispatch(const ChannelBox& box, double xi, double yi, const double* x, const double* y,
                                     const std::int32_t* sorted, const int* lo, const int* hi, int ranges,
                                     double range2, std::int32_t* o, std::size_t m, std::int32_t& low,
                                     std::int32_t& high) {
#if defined(__x86_64__) || defined(__i386__)
  if (build_has_avx2()) {
    return near_candidates_avx2<identity>(box, xi, yi, x, y, sorted, lo, hi, ranges, range2, o, m, low, high);
  }
#endif
  return near_candidates_baseline<identity>(box, xi, yi, x, y, sorted, lo, hi, ranges, range2, o, m, low, high);
}
}  // namespace detail

struct PairList {
  std::vector<std::size_t> offsets;       // row i is neighbours[offsets[i] .. offsets[i+1])
  std::vector<std::int32_t> neighbours;
  std::size_t pair_count() const { return neighbours.size(); }
  // Rows [first, second) of chunk t of `chunks`: contiguous rows with about equal
  // numbers of pairs. Fixed by the list and the chunk count (deterministic).
  std::pair<std::size_t, std::size_t> chunk(int t, int chunks) const;
};

class VerletList {
 public:
  static constexpr std::size_t max_classes = 8;
  // A classifier's row_class(i) may return this: row i has no pairs at all (its pairs are
  // computed elsewhere, e.g. PD's cluster kernel for the fluid); the row is left empty.
  static constexpr int empty_row = -3;
  VerletList() = default;
  // classes in [1, max_classes].
  VerletList(double cutoff, double skin, int classes);

  double cutoff() const { return cutoff_; }
  double skin() const { return skin_; }
  int classes() const { return static_cast<int>(lists_.size()); }
  const PairList& pairs(int pair_class) const { return lists_[static_cast<std::size_t>(pair_class)]; }
  std::size_t builds() const { return builds_; }

  // Build from positions. classify(i, j) -> pair class in [0, classes) or -1 (skip).
  // A classifier may also have row_class(i): a class >= 0 that every pair of row i has
  // (the loop then skips classify for that row), empty_row (no pairs), or another value
  // < 0 (ask per pair).
  template <class Classify>
  void build(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
             Classify&& classify, int threads);

  // The same inside a parallel region, called by every thread of the team (build() is
  // setup() plus a region around this). setup(box) must have been called (outside the
  // region: it throws if the box is narrower than 3 interaction ranges). `sorted_by`
  // (optional): a grid set up with the range cutoff + skin whose bins were made from
  // these particles before they were reordered to its sorted() order; its cells are
  // then reused instead of binning again. Ends with a barrier. Also fills touched().
  void setup(const ChannelBox& box);
  template <class Classify>
  void build_team(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
                  Classify&& classify, int chunks, const CellGrid* sorted_by = nullptr);

  // Particles [first, second) whose forces chunk t of the pair loop writes (rows of
  // chunk t of every class, PairList::chunk, and their neighbours), for the chunk count
  // of the last build; a chunk's force buffer need only be zeroed and summed there.
  int touched_chunks() const { return static_cast<int>(touched_.size()); }
  std::pair<std::size_t, std::size_t> touched(int t) const { return touched_[static_cast<std::size_t>(t)]; }

  // True if some particle moved more than skin/2 since the last build.
  bool needs_rebuild(const std::vector<double>& x, const std::vector<double>& y, int threads) const;

  // Positions at the last build (part of a checkpoint: rebuilding from them reproduces
  // the list, hence the summation order, bit for bit).
  const std::vector<double>& build_x() const { return x_build_; }
  const std::vector<double>& build_y() const { return y_build_; }

  // f(i, j, dx, dy, r2) for every listed pair of one class with r2 < cutoff^2
  // (dx = x_i - x_j, minimum image; dy = y_i - y_j). Serial.
  template <class F>
  void for_each_pair(int pair_class, const ChannelBox& box, const std::vector<double>& x,
                     const std::vector<double>& y, F&& f) const;

 private:
  double cutoff_ = 1, skin_ = 0;
  std::vector<PairList> lists_;
  std::vector<double> x_build_, y_build_;
  std::size_t builds_ = 0;
  CellGrid grid_;
  // build_team scratch, kept between builds (no allocation per build).
  std::vector<std::int32_t> slot_, row_lo_, row_hi_;
  std::vector<std::vector<std::vector<std::int32_t>>> local_;  // per chunk and class
  std::vector<std::size_t> used_, base_;                       // per chunk x max_classes
  std::vector<std::pair<std::size_t, std::size_t>> touched_;
};

// ----------------------------------------------------------------------------------
template <class Classify>
void VerletList::build(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
                       Classify&& classify, int threads) {
  setup(box);
  const int chunks = threads < 1 ? 1 : threads;
#pragma omp parallel num_threads(chunks) if (chunks > 1)
  build_team(box, x, y, classify, chunks);
}

template <class Classify>
void VerletList::build_team(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
                            Classify&& classify, int chunks, const CellGrid* sorted_by) {
  const double range = cutoff_ + skin_;
  const double range2 = range * range;
  const std::size_t n = x.size();
  const std::size_t classes = lists_.size();
  const auto chunk_count = static_cast<std::size_t>(chunks);
  if (sorted_by) {
    grid_.adopt_sorted_team(*sorted_by, chunks);
  } else {
    grid_.bin_team(x, y, chunks);
  }
  team_single([&] {
    slot_.resize(n);
    row_lo_.resize(n);
    row_hi_.resize(n);
    local_.resize(chunk_count);
    for (auto& l : local_) l.resize(classes);
    used_.assign(chunk_count * max_classes, 0);
    base_.assign(chunk_count * max_classes, 0);
    for (auto& list : lists_) list.offsets.resize(n + 1);
    x_build_.resize(n);
    y_build_.resize(n);
    touched_.assign(chunk_count, {0, 0});
    ++builds_;
  });
  const auto& start = grid_.cell_start();
  const auto& sorted = grid_.sorted();
  const auto& cell = grid_.particle_cell();
  // Slot of each particle in the cell order, to know which same-cell partners follow it.
  for_own_chunks(chunks, [&](int t) {
    const auto [first, last] = chunk_range(n, t, chunks);
    for (std::size_t s = first; s < last; ++s) slot_[static_cast<std::size_t>(sorted[s])] = static_cast<std::int32_t>(s);
  });
  team_barrier();
  // Rows of chunk t into its own buffers (per class: the neighbours, flat, with spare room).
  for_own_chunks(chunks, [&](int t) {
    const auto [first, last] = chunk_range(n, t, chunks);
    auto& out = local_[static_cast<std::size_t>(t)];
    std::size_t count[max_classes] = {};
    int forward[4];
    int nf = 0, previous_cell = -1;
    for (std::size_t i = first; i < last; ++i) {
      int uniform = -2;  // >= 0: every pair of row i is of this class (the classifier says so)
      if constexpr (requires { classify.row_class(i); }) uniform = classify.row_class(i);
      if (uniform == empty_row) {  // no pairs: the row touches only i
        row_lo_[i] = row_hi_[i] = static_cast<std::int32_t>(i);
        for (std::size_t k = 0; k < classes; ++k) lists_[k].offsets[i + 1] = 0;
        continue;
      }
      const double xi = x[i], yi = y[i];
      const int c = cell[i];
      if (c != previous_cell) {  // rows come in cell order after a sort
        nf = grid_.forward_neighbours(c, forward);
        previous_cell = c;
      }
      // Candidate ranges in the cell order: the rest of the own cell, the forward cells.
      int lo[5], hi[5];
      lo[0] = slot_[i] + 1;
      hi[0] = start[static_cast<std::size_t>(c) + 1];
      std::size_t candidates = static_cast<std::size_t>(hi[0] - lo[0]);
      for (int m = 0; m < nf; ++m) {
        lo[m + 1] = start[static_cast<std::size_t>(forward[m])];
        hi[m + 1] = start[static_cast<std::size_t>(forward[m]) + 1];
        candidates += static_cast<std::size_t>(hi[m + 1] - lo[m + 1]);
      }
      for (std::size_t k = 0; k < classes; ++k) {
        if (out[k].size() < count[k] + candidates + 4) out[k].resize(2 * (count[k] + candidates) + 64);
      }
      std::size_t before[max_classes];
      for (std::size_t k = 0; k < classes; ++k) before[k] = count[k];
      auto low = static_cast<std::int32_t>(i), high = static_cast<std::int32_t>(i);  // particles this row touches
      if (uniform >= 0) {
        // One class for the whole row (PD: a fluid particle): no classification per pair.
        // Four candidates at a time (after the sort the slots are the particles themselves).
        std::int32_t* o = out[static_cast<std::size_t>(uniform)].data();
        std::size_t m = count[static_cast<std::size_t>(uniform)];
        if (sorted_by) {
          m = detail::near_candidates_dispatch<true>(box, xi, yi, x.data(), y.data(), sorted.data(), lo, hi, nf + 1,
                                                     range2, o, m, low, high);
        } else {
          m = detail::near_candidates_dispatch<false>(box, xi, yi, x.data(), y.data(), sorted.data(), lo, hi, nf + 1,
                                                      range2, o, m, low, high);
        }
        count[static_cast<std::size_t>(uniform)] = m;
      } else {
        for (int r = 0; r <= nf; ++r) {
          for (int s = lo[r]; s < hi[r]; ++s) {
            const std::int32_t js = sorted[static_cast<std::size_t>(s)];
            const auto j = static_cast<std::size_t>(js);
            const double dx = box.minimum_image(xi - x[j]);
            const double dy = yi - y[j];
            // Branch-free stream compaction: write the candidate, keep it by advancing
            // the count (about half of the candidates are beyond the range: a branch on
            // the distance would be mispredicted half of the time).
            const int near = static_cast<int>(dx * dx + dy * dy < range2);  // setcc, no jump
            const int k = classify(i, j) | (near - 1);  // -1 unless near (classify >= -1)
            for (std::size_t q = 0; q < classes; ++q) {
              out[q][count[q]] = js;
              count[q] += static_cast<std::size_t>(k == static_cast<int>(q));
            }
            low = std::min(low, js);  // a candidate bound (a superset of the pairs)
            high = std::max(high, js);
          }
        }
      }
      row_lo_[i] = low;
      row_hi_[i] = high;
      for (std::size_t k = 0; k < classes; ++k) lists_[k].offsets[i + 1] = count[k] - before[k];
    }
    for (std::size_t k = 0; k < classes; ++k) used_[static_cast<std::size_t>(t) * max_classes + k] = count[k];
  });
  team_barrier();
  team_single([&] {
    for (std::size_t k = 0; k < classes; ++k) {
      std::size_t at = 0;
      for (std::size_t t = 0; t < chunk_count; ++t) {
        base_[t * max_classes + k] = at;
        at += used_[t * max_classes + k];
      }
      lists_[k].neighbours.resize(at);
      lists_[k].offsets[0] = 0;
    }
  });
  // Each chunk turns its row counts into offsets and copies its rows into place.
  for_own_chunks(chunks, [&](int t) {
    const auto [first, last] = chunk_range(n, t, chunks);
    const auto tt = static_cast<std::size_t>(t);
    for (std::size_t k = 0; k < classes; ++k) {
      auto& list = lists_[k];
      std::size_t at = base_[tt * max_classes + k];
      const std::size_t m = used_[tt * max_classes + k];
      std::copy(local_[tt][k].begin(), local_[tt][k].begin() + static_cast<std::ptrdiff_t>(m),
                list.neighbours.begin() + static_cast<std::ptrdiff_t>(at));
      for (std::size_t i = first; i < last; ++i) {
        at += list.offsets[i + 1];
        list.offsets[i + 1] = at;
      }
    }
    std::copy(x.begin() + static_cast<std::ptrdiff_t>(first), x.begin() + static_cast<std::ptrdiff_t>(last),
              x_build_.begin() + static_cast<std::ptrdiff_t>(first));
    std::copy(y.begin() + static_cast<std::ptrdiff_t>(first), y.begin() + static_cast<std::ptrdiff_t>(last),
              y_build_.begin() + static_cast<std::ptrdiff_t>(first));
  });
  team_barrier();
  // Particles touched by each chunk of the pair loop.
  for_own_chunks(chunks, [&](int t) {
    std::size_t low = n, high = 0;
    for (std::size_t k = 0; k < classes; ++k) {
      const auto [first, last] = lists_[k].chunk(t, chunks);
      for (std::size_t i = first; i < last; ++i) {
        low = std::min(low, static_cast<std::size_t>(row_lo_[i]));
        high = std::max(high, static_cast<std::size_t>(row_hi_[i]) + 1);
      }
    }
    touched_[static_cast<std::size_t>(t)] = low < high ? std::make_pair(low, high) : std::make_pair(std::size_t{0}, std::size_t{0});
  });
  team_barrier();
}

template <class F>
void VerletList::for_each_pair(int pair_class, const ChannelBox& box, const std::vector<double>& x,
                               const std::vector<double>& y, F&& f) const {
  const PairList& list = pairs(pair_class);
  const double cutoff2 = cutoff_ * cutoff_;
  const std::size_t n = list.offsets.empty() ? 0 : list.offsets.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(list.neighbours[k]);
      const double dx = box.minimum_image(x[i] - x[j]);
      const double dy = y[i] - y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 < cutoff2) f(i, j, dx, dy, r2);
    }
  }
}

}  // namespace suspension::particles
