// Square lattice of the channel and its wall rows (see channel_lattice.hpp).
#include <suspension/core/error.hpp>
#include <suspension/particles/channel_lattice.hpp>

#include <string>

namespace suspension::particles {

ChannelLattice make_channel_lattice(int columns, double spacing, int wall_rows) {
  if (columns < 3 || !(spacing > 0) || wall_rows < 0) {
    throw Error("channel lattice: need columns >= 3, spacing > 0, wall rows >= 0 (got " +
                std::to_string(columns) + ", " + std::to_string(spacing) + ", " + std::to_string(wall_rows) + ")");
  }
  ChannelLattice lattice;
  lattice.spacing = spacing;
  lattice.columns = columns;
  const double length = columns * spacing;
  lattice.box.length = length;
  // Without walls (tests of conservation laws) the grid spans the fluid only.
  lattice.box.y_min = wall_rows > 0 ? -(wall_rows - 0.5) * spacing : 0.0;
  lattice.box.y_max = wall_rows > 0 ? length + (wall_rows - 0.5) * spacing : length;
  const auto n = static_cast<std::size_t>(columns);
  lattice.fluid.reserve(n * n);
  for (int j = 0; j < columns; ++j) {
    for (int i = 0; i < columns; ++i) lattice.fluid.push_back({(i + 0.5) * spacing, (j + 0.5) * spacing});
  }
  for (int r = 0; r < wall_rows; ++r) {
    const double below = -(r + 0.5) * spacing;
    const double above = length + (r + 0.5) * spacing;
    for (int i = 0; i < columns; ++i) lattice.walls.push_back({(i + 0.5) * spacing, below});
    for (int i = 0; i < columns; ++i) lattice.walls.push_back({(i + 0.5) * spacing, above});
  }
  return lattice;
}

}  // namespace suspension::particles
