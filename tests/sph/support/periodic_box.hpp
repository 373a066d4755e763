// A box periodic in both x and y, for the verification runs of the SPH fluid that need
// no walls (the decaying shear wave, the uniform lattice, momentum conservation, the
// stability scan). The channel code (particles::CellGrid, VerletList) is periodic in x
// only; this is the small doubly periodic counterpart, producing the same CSR
// particles::PairList, so the SPH pair passes (pair_loops.hpp) run unchanged on it.
// (Candidate for src/particles if another component needs it; see README.md.)
#pragma once

#include <suspension/particles/verlet_list.hpp>

#include <cmath>
#include <vector>

namespace suspension::sph {

struct PeriodicBox {
  double lx = 1, ly = 1;  // periods
  double dx(double d) const noexcept { return image(d, lx); }
  double dy(double d) const noexcept { return image(d, ly); }
  static double wrap(double v, double period) noexcept {
    double w = v - period * std::floor(v / period);
    if (w >= period) w -= period;
    return w;
  }

 private:
  static double image(double d, double period) noexcept {
    const double half = 0.5 * period;
    if (d > half) return d - period;
    if (d < -half) return d + period;
    return d;
  }
};

// Every pair closer than `range` once (half stencil on a periodic cell grid of at least
// 3 x 3 cells), rows in particle order, each row's neighbours in cell order. Positions
// must be wrapped into the box. Deterministic. Throws suspension::Error if the box is
// smaller than 3 ranges in either direction.
particles::PairList periodic_pairs(const PeriodicBox& box, const std::vector<double>& x,
                                   const std::vector<double>& y, double range);

}  // namespace suspension::sph
