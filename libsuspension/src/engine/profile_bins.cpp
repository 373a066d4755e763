// ProfileBins::add (simulation.hpp): the method adds every mobile fluid particle of a
// sample to bins of equal width across the channel, y in [0, L].
#include <suspension/engine/simulation.hpp>

#include <cmath>

namespace suspension::channel {

void ProfileBins::size_on_first_use() {
  const auto n = static_cast<std::size_t>(bins);
  if (count.size() != n) {  // first use of default-constructed bins: size them
    count.assign(n, 0.0);
    sum_vx.assign(n, 0.0);
    sum_vx2.assign(n, 0.0);
    sum_thermal.assign(n, 0.0);
  }
}

void ProfileBins::add(double y, double vx, double thermal_kinetic) {
  const auto n = static_cast<std::size_t>(bins);
  size_on_first_use();
  // A particle a rounding error outside [0, L] (on a wall row's edge) goes to the edge bin.
  double position = std::floor(y / length * static_cast<double>(bins));
  if (!(position >= 0)) position = 0;  // also catches NaN: the health check reports it
  auto bin = static_cast<std::size_t>(position);
  if (bin >= n) bin = n - 1;
  count[bin] += 1;
  sum_vx[bin] += vx;
  sum_vx2[bin] += vx * vx;
  sum_thermal[bin] += thermal_kinetic;
}

}  // namespace suspension::channel
