// Central finite differences for the closure tests.
//
// The step is h = fraction * (distance to the nearest singularity or kink), so the
// truncation error (h/d)^2 stays ~1e-8 however close to c* the point is; the actual
// step is recomputed from the rounded abscissae, (c + h) - (c - h), so rounding of c + h
// does not bias the quotient near c* where h is tiny against c.
#pragma once

#include <algorithm>

namespace suspension::closure::testing {

template <class F>
double central_difference(F&& f, double x, double h) {
  const double up = x + h, down = x - h;
  return (f(up) - f(down)) / (up - down);
}

}  // namespace suspension::closure::testing
