// Cell grid and spatial sort (see cell_grid.hpp).
#include <suspension/common/error.hpp>
#include <suspension/particles/cell_grid.hpp>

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
  const std::size_t n = x.size();
  std::vector<std::int32_t> cell(n);
  start_.assign(static_cast<std::size_t>(cell_count()) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(x[i], y[i]);
    ++start_[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (int c = 0; c < cell_count(); ++c) start_[c + 1] += start_[c];
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) sorted_[static_cast<std::size_t>(fill[cell[i]]++)] = static_cast<std::int32_t>(i);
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
