// The channel box of the seed paper (§2): an L x L square, periodic along the flow (x)
// with period L, closed across (y) by rigid walls made of frozen particles. The mobile
// region is y in [0, L]; the wall rows lie just outside it, so all particles (mobile and
// frozen) lie in y in [y_min, y_max] (used to size the cell grid).
//
// Only x is periodic: the minimum image is applied to dx, never to dy.
#pragma once

#include <cmath>

namespace suspension::particles {

struct ChannelBox {
  double length = 1;  // L: period along x and width of the mobile region in y
  double y_min = 0;   // lowest particle coordinate (the outer wall row)
  double y_max = 1;   // highest particle coordinate

  // dx reduced to the nearest periodic image, for |dx| < 1.5 L (true for any two
  // particles whose coordinates were wrapped at the last neighbour-list rebuild and
  // have moved less than L/4 since).
  double minimum_image(double dx) const noexcept {
    const double half = 0.5 * length;
    if (dx > half) return dx - length;
    if (dx < -half) return dx + length;
    return dx;
  }
  // x mapped into [0, L).
  double wrap(double x) const noexcept {
    double w = x - length * std::floor(x / length);
    if (w >= length) w -= length;  // x slightly below 0 can round up to L
    return w;
  }
};

}  // namespace suspension::particles
