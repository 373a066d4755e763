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

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace suspension::particles {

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
  VerletList() = default;
  // classes in [1, max_classes].
  VerletList(double cutoff, double skin, int classes);

  double cutoff() const { return cutoff_; }
  double skin() const { return skin_; }
  int classes() const { return static_cast<int>(lists_.size()); }
  const PairList& pairs(int pair_class) const { return lists_[static_cast<std::size_t>(pair_class)]; }
  std::size_t builds() const { return builds_; }

  // Build from positions. classify(i, j) -> pair class in [0, classes) or -1 (skip).
  template <class Classify>
  void build(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
             Classify&& classify, int threads);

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
};

// ----------------------------------------------------------------------------------
template <class Classify>
void VerletList::build(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
                       Classify&& classify, int threads) {
  const double range = cutoff_ + skin_;
  const double range2 = range * range;
  grid_.build(box, range, x, y);
  const std::size_t n = x.size();
  const auto& start = grid_.cell_start();
  const auto& sorted = grid_.sorted();
  // Slot of each particle in the cell order, to know which same-cell partners follow it.
  std::vector<std::int32_t> slot(n), cell(n);
  for (int c = 0; c < grid_.cell_count(); ++c) {
    for (int s = start[c]; s < start[c + 1]; ++s) {
      slot[static_cast<std::size_t>(sorted[s])] = s;
      cell[static_cast<std::size_t>(sorted[s])] = c;
    }
  }
  const auto classes = lists_.size();
  const int chunks = threads < 1 ? 1 : threads;
  // Per chunk of rows and per class: the neighbours (flat, with spare room) and their count.
  std::vector<std::vector<std::vector<std::int32_t>>> local(
      static_cast<std::size_t>(chunks), std::vector<std::vector<std::int32_t>>(classes));
  std::vector<std::vector<std::size_t>> used(static_cast<std::size_t>(chunks), std::vector<std::size_t>(classes, 0));
  for (auto& list : lists_) list.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
  for (int t = 0; t < chunks; ++t) {
    const std::size_t first = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(chunks);
    const std::size_t last = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(chunks);
    auto& out = local[static_cast<std::size_t>(t)];
    auto& count = used[static_cast<std::size_t>(t)];
    int forward[4];
    for (std::size_t i = first; i < last; ++i) {
      const double xi = x[i], yi = y[i];
      const int c = cell[i];
      const int nf = grid_.forward_neighbours(c, forward);
      // Candidate ranges in the cell order: the rest of the own cell, the forward cells.
      int lo[5], hi[5];
      lo[0] = slot[i] + 1;
      hi[0] = start[c + 1];
      std::size_t candidates = static_cast<std::size_t>(hi[0] - lo[0]);
      for (int m = 0; m < nf; ++m) {
        lo[m + 1] = start[forward[m]];
        hi[m + 1] = start[forward[m] + 1];
        candidates += static_cast<std::size_t>(hi[m + 1] - lo[m + 1]);
      }
      for (std::size_t k = 0; k < classes; ++k) {
        if (out[k].size() < count[k] + candidates) out[k].resize(2 * (count[k] + candidates) + 64);
      }
      std::size_t before[max_classes];
      for (std::size_t k = 0; k < classes; ++k) before[k] = count[k];
      for (int r = 0; r <= nf; ++r) {
        for (int s = lo[r]; s < hi[r]; ++s) {
          const std::int32_t js = sorted[s];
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
        }
      }
      for (std::size_t k = 0; k < classes; ++k) {
        lists_[k].offsets[i + 1] = count[k] - before[k];
      }
    }
  }
  for (std::size_t k = 0; k < classes; ++k) {
    auto& list = lists_[k];
    for (std::size_t i = 0; i < n; ++i) list.offsets[i + 1] += list.offsets[i];
    list.neighbours.resize(list.offsets[n]);
    std::size_t at = 0;
    for (int t = 0; t < chunks; ++t) {
      const auto& part = local[static_cast<std::size_t>(t)][k];
      const std::size_t m = used[static_cast<std::size_t>(t)][k];
      std::copy(part.begin(), part.begin() + static_cast<std::ptrdiff_t>(m), list.neighbours.begin() + static_cast<std::ptrdiff_t>(at));
      at += m;
    }
  }
  x_build_ = x;
  y_build_ = y;
  ++builds_;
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
