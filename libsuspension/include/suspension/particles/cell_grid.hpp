// Cell grid over the channel box: square-ish cells of side >= a minimum size (the
// interaction range), periodic in x, clamped in y. Used three ways:
//  * spatial_order(): the permutation that sorts particles by cell (cache locality of
//    the pair loops; the simulation applies it at every neighbour-list rebuild);
//  * for_each_pair(): every pair closer than the cut-off exactly once, through a
//    half stencil (own cell: j after i; then the 4 forward neighbours (+1,0), (-1,+1),
//    (0,+1), (+1,+1)), with the minimum image in x;
//  * the candidate source of VerletList.
// The grid needs at least 3 columns so that a periodic neighbour cell is never the
// cell itself or counted twice (L >= 3 x cell size).
#pragma once

#include <suspension/particles/channel_box.hpp>

#include <cstdint>
#include <vector>

namespace suspension::particles {

class CellGrid {
 public:
  // Bin the particles (x need not be wrapped; y is clamped to the grid). Throws
  // suspension::Error if the box is narrower than 3 cells.
  void build(const ChannelBox& box, double min_cell_size, const std::vector<double>& x,
             const std::vector<double>& y);
  // The two halves of build() for use inside a parallel region: setup() fixes the grid
  // (outside the region: it throws like build()); bin_team(), called by every thread of
  // the team, bins the particles, chunk c (particle_range of `chunks`) counting its own
  // particles per cell, then a prefix in (cell, chunk) order: the same stable result as
  // build() for any chunk count. Ends with a barrier.
  void setup(const ChannelBox& box, double min_cell_size);
  void bin_team(const std::vector<double>& x, const std::vector<double>& y, int chunks);
  // In a region (every thread): this grid for particles reordered to grid.sorted(): the
  // same cells, sorted() the identity. Ends with a barrier.
  void adopt_sorted_team(const CellGrid& grid, int chunks);

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int cell_count() const { return columns_ * rows_; }
  // Particles of cell c are sorted()[cell_start(c) .. cell_start(c+1)), in increasing
  // particle index (the counting sort is stable).
  const std::vector<std::int32_t>& cell_start() const { return start_; }
  const std::vector<std::int32_t>& sorted() const { return sorted_; }
  // Cell of particle i (as binned).
  const std::vector<std::int32_t>& particle_cell() const { return cell_; }
  int cell_of(double x, double y) const;

  // Half stencil of cell c: its forward neighbour cells (periodic in x, none outside
  // in y). Returns their number (<= 4).
  int forward_neighbours(int c, int out[4]) const;

  // f(i, j, dx, dy, r2) for every pair with r2 < cutoff2, once; dx = x_i - x_j
  // (minimum image), dy = y_i - y_j.
  template <class F>
  void for_each_pair(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
                     double cutoff2, F&& f) const;

 private:
  ChannelBox box_;
  int columns_ = 0, rows_ = 0;
  double cell_width_ = 1, cell_height_ = 1;
  std::vector<std::int32_t> start_, sorted_, cell_;
  std::vector<std::int32_t> counts_;  // bin_team scratch: per chunk and cell
};

// The permutation that sorts particles by cell: new particle p is old order[p].
std::vector<std::int32_t> spatial_order(const ChannelBox& box, double min_cell_size,
                                        const std::vector<double>& x, const std::vector<double>& y);

template <class F>
void CellGrid::for_each_pair(const ChannelBox& box, const std::vector<double>& x,
                             const std::vector<double>& y, double cutoff2, F&& f) const {
  int neighbours[4];
  for (int c = 0; c < cell_count(); ++c) {
    const int begin = start_[c], end = start_[c + 1];
    const int count = forward_neighbours(c, neighbours);
    for (int a = begin; a < end; ++a) {
      const auto i = static_cast<std::size_t>(sorted_[a]);
      auto visit = [&](int b) {
        const auto j = static_cast<std::size_t>(sorted_[b]);
        const double dx = box.minimum_image(x[i] - x[j]);
        const double dy = y[i] - y[j];
        const double r2 = dx * dx + dy * dy;
        if (r2 < cutoff2) f(i, j, dx, dy, r2);
      };
      for (int b = a + 1; b < end; ++b) visit(b);
      for (int n = 0; n < count; ++n) {
        const int nc = neighbours[n];
        for (int b = start_[nc]; b < start_[nc + 1]; ++b) visit(b);
      }
    }
  }
}

}  // namespace suspension::particles
