// Pairs in a doubly periodic box (see periodic_box.hpp).
#include <suspension/core/error.hpp>
#include "periodic_box.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace suspension::sph {

particles::PairList periodic_pairs(const PeriodicBox& box, const std::vector<double>& x,
                                   const std::vector<double>& y, double range) {
  const int nx = static_cast<int>(std::floor(box.lx / range));
  const int ny = static_cast<int>(std::floor(box.ly / range));
  if (nx < 3 || ny < 3) {
    throw Error("periodic box " + std::to_string(box.lx) + " x " + std::to_string(box.ly) +
                " is smaller than 3 interaction ranges (" + std::to_string(range) + ") across");
  }
  const double cw = box.lx / nx, ch = box.ly / ny;
  const std::size_t n = x.size();
  std::vector<std::int32_t> cell(n), start(static_cast<std::size_t>(nx * ny) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = std::clamp(static_cast<int>(PeriodicBox::wrap(x[i], box.lx) / cw), 0, nx - 1);
    const int cy = std::clamp(static_cast<int>(PeriodicBox::wrap(y[i], box.ly) / ch), 0, ny - 1);
    cell[i] = cy * nx + cx;
    ++start[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::int32_t> sorted(n), slot(n), fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = fill[static_cast<std::size_t>(cell[i])]++;
    sorted[static_cast<std::size_t>(s)] = static_cast<std::int32_t>(i);
    slot[i] = s;
  }
  const double range2 = range * range;
  particles::PairList list;
  list.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    auto consider = [&](std::int32_t js) {
      const auto j = static_cast<std::size_t>(js);
      const double dx = box.dx(x[i] - x[j]), dy = box.dy(y[i] - y[j]);
      if (dx * dx + dy * dy < range2) list.neighbours.push_back(js);
    };
    const int c = cell[i], cx = c % nx, cy = c / nx;
    for (std::int32_t s = slot[i] + 1; s < start[static_cast<std::size_t>(c) + 1]; ++s) {
      consider(sorted[static_cast<std::size_t>(s)]);
    }
    const int right = (cx + 1) % nx, left = (cx + nx - 1) % nx, up = (cy + 1) % ny;
    const int forward[4] = {cy * nx + right, up * nx + left, up * nx + cx, up * nx + right};
    for (int nc : forward) {
      for (std::int32_t s = start[static_cast<std::size_t>(nc)]; s < start[static_cast<std::size_t>(nc) + 1]; ++s) {
        consider(sorted[static_cast<std::size_t>(s)]);
      }
    }
    list.offsets[i + 1] = list.neighbours.size();
  }
  return list;
}

}  // namespace suspension::sph
