// Cell grid and spatial sort (see cell_grid.hpp).
#include <suspension/core/error.hpp>
#include <suspension/particles/cell_grid.hpp>
#include <suspension/particles/team.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace suspension::particles {

int CellGrid::cell_of(double x, double y) const {
  int cx = static_cast<int>(box_.wrap(x) / cell_width_);
  cx = std::clamp(cx, 0, columns_ - 1);
  int cy = static_cast<int>(std::floor((y - box_.y_min) / cell_height_));
  cy = std::clamp(cy, 0, rows_ - 1);
  return cy * columns_ + cx;
}

void CellGrid::build(const ChannelBox& box, double min_cell_size, const std::vector<double>& x,
                     const std::vector<double>& y) {
  setup(box, min_cell_size);
  bin_team(x, y, 1);  // outside a parallel region: a team of one
}

void CellGrid::setup(const ChannelBox& box, double min_cell_size) {
  box_ = box;
  columns_ = static_cast<int>(std::floor(box.length / min_cell_size));
  if (columns_ < 3) {
    throw Error("cell grid: the channel length " + std::to_string(box.length) +
                " is less than 3 interaction ranges (" + std::to_string(min_cell_size) +
                "); use more particles");
  }
  const double height = box.y_max - box.y_min;
  rows_ = std::max(1, static_cast<int>(std::floor(height / min_cell_size)));
  cell_width_ = box.length / columns_;
  cell_height_ = rows_ > 1 ? height / rows_ : std::max(height, min_cell_size);
}

void CellGrid::bin_team(const std::vector<double>& x, const std::vector<double>& y, int chunks) {
  const std::size_t n = x.size();
  const auto cells = static_cast<std::size_t>(cell_count());
  team_single([&] {
    cell_.resize(n);
    sorted_.resize(n);
    start_.resize(cells + 1);
    counts_.assign(cells * static_cast<std::size_t>(chunks), 0);
  });
  for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = chunk_range(n, c, chunks);
    std::int32_t* count = counts_.data() + static_cast<std::size_t>(c) * cells;
    for (std::size_t i = first; i < last; ++i) {
      cell_[i] = cell_of(x[i], y[i]);
      ++count[cell_[i]];
    }
  });
  team_barrier();
  team_single([&] {
    // Start of (cell, chunk) in the cell order: chunk c's particles of a cell follow
    // those of chunks < c, so the order inside a cell is the particle order (stable).
    std::int32_t at = 0;
    for (std::size_t cell = 0; cell < cells; ++cell) {
      start_[cell] = at;
      for (int c = 0; c < chunks; ++c) {
        std::int32_t& slot = counts_[static_cast<std::size_t>(c) * cells + cell];
        const std::int32_t k = slot;
        slot = at;
        at += k;
      }
    }
    start_[cells] = at;
  });
  for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = chunk_range(n, c, chunks);
    std::int32_t* fill = counts_.data() + static_cast<std::size_t>(c) * cells;
    for (std::size_t i = first; i < last; ++i) sorted_[static_cast<std::size_t>(fill[cell_[i]]++)] = static_cast<std::int32_t>(i);
  });
  team_barrier();
}

void CellGrid::adopt_sorted_team(const CellGrid& grid, int chunks) {
  const std::size_t n = grid.sorted_.size();
  team_single([&] {
    box_ = grid.box_;
    columns_ = grid.columns_;
    rows_ = grid.rows_;
    cell_width_ = grid.cell_width_;
    cell_height_ = grid.cell_height_;
    start_ = grid.start_;
    sorted_.resize(n);
    cell_.resize(n);
  });
  for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = chunk_range(n, c, chunks);
    for (std::size_t p = first; p < last; ++p) {
      sorted_[p] = static_cast<std::int32_t>(p);
      cell_[p] = grid.cell_[static_cast<std::size_t>(grid.sorted_[p])];
    }
  });
  team_barrier();
}

int CellGrid::forward_neighbours(int c, int out[4]) const {
  const int cx = c % columns_, cy = c / columns_;
  const int right = (cx + 1) % columns_, left = (cx + columns_ - 1) % columns_;
  int count = 0;
  out[count++] = cy * columns_ + right;  // (+1, 0)
  if (cy + 1 < rows_) {
    out[count++] = (cy + 1) * columns_ + left;   // (-1, +1)
    out[count++] = (cy + 1) * columns_ + cx;     // ( 0, +1)
    out[count++] = (cy + 1) * columns_ + right;  // (+1, +1)
  }
  return count;
}

std::vector<std::int32_t> spatial_order(const ChannelBox& box, double min_cell_size,
                                        const std::vector<double>& x, const std::vector<double>& y) {
  CellGrid grid;
  grid.build(box, min_cell_size, x, y);
  return grid.sorted();
}

}  // namespace suspension::particles
