// The thermal motion of the fluid (thermal_motion.hpp).
#include <suspension/particles/thermal_motion.hpp>

#include <algorithm>
#include <cmath>

namespace suspension::particles {

// Per bin: n, sum vx, sum vy, sum |v|^2 of the fluid particles with wrapped x < x_width;
// `members` (optional) receives pairs (particle index, bin).
// `subset` (optional): the candidate particle indices, in increasing order (the sums are
// then accumulated in the same order as a full scan: the same bits).
void bin_sums(const ParticleArrays& particles, const ChannelBox& box, double x_width,
              int bins, double length, std::vector<double>& sums, std::vector<int>* members,
              const std::vector<int>* subset) {
  sums.assign(static_cast<std::size_t>(4 * bins), 0.0);
  if (members) members->clear();
  const double bin_scale = bins / length;
  const bool whole = x_width >= box.length;
  const std::size_t count = subset ? subset->size() : particles.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = subset ? static_cast<std::size_t>((*subset)[k]) : k;
    if (particles.kind[i] != Kind::fluid) continue;
    if (!whole && box.wrap(particles.x[i]) >= x_width) continue;
    const int b = std::clamp(static_cast<int>(std::floor(particles.y[i] * bin_scale)), 0, bins - 1);
    double* s = &sums[static_cast<std::size_t>(4 * b)];
    const double vx = particles.vx[i], vy = particles.vy[i];
    s[0] += 1.0;
    s[1] += vx;
    s[2] += vy;
    s[3] += vx * vx + vy * vy;
    if (members) {
      members->push_back(static_cast<int>(i));
      members->push_back(b);
    }
  }
}

// Thermal kinetic energy per particle from the bin sums (DOF = 2(n - 1) per bin).
double temperature_from_sums(const std::vector<double>& sums, int bins, double mass) {
  double energy = 0.0, dof = 0.0;
  for (int b = 0; b < bins; ++b) {
    const double* s = &sums[static_cast<std::size_t>(4 * b)];
    if (s[0] < 2.0) continue;
    energy += 0.5 * mass * (s[3] - (s[1] * s[1] + s[2] * s[2]) / s[0]);
    dof += 2.0 * (s[0] - 1.0);
  }
  return dof > 0 ? energy / (0.5 * dof) : 0.0;
}

double thermal_temperature(const ParticleArrays& particles, const ChannelBox& box,
                           double x_width, int bins, double length, double mass) {
  std::vector<double> sums;
  bin_sums(particles, box, x_width, bins, length, sums, nullptr);
  return temperature_from_sums(sums, bins, mass);
}

}  // namespace suspension::particles
