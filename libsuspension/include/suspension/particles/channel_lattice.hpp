// The initial particle lattice of the channel (§2): fluid particles on a perfect square
// lattice of spacing a0, n columns x n rows, filling the mobile region [0, L) x [0, L]
// with L = n a0 (site centres at (i + 1/2) a0); the walls are `wall_rows` further rows
// of the same lattice below y = 0 and above y = L (the paper: two rows of fixed fluid
// particles on each side). The wall rows continue the fluid lattice without a gap, so
// the walls are as dense as the fluid and the no-slip planes lie near y = 0 and y = L.
#pragma once

#include <suspension/particles/channel_box.hpp>

#include <vector>

namespace suspension::particles {

struct LatticeSite {
  double x = 0, y = 0;
};

struct ChannelLattice {
  ChannelBox box;                   // L = n a0, y extent includes the wall rows
  double spacing = 1;               // a0
  int columns = 0;                  // n (rows of fluid = n as well)
  std::vector<LatticeSite> fluid;   // n*n sites, row by row
  std::vector<LatticeSite> walls;   // 2 * wall_rows * n sites
};

// n = columns (>= 3), spacing a0 > 0, wall_rows >= 0 on each side (0: no walls, for
// tests of conservation laws only).
ChannelLattice make_channel_lattice(int columns, double spacing, int wall_rows);

}  // namespace suspension::particles
