// Berendsen strip thermostat on the thermal velocity (see strip_thermostat.hpp).
#include <suspension/pd/strip_thermostat.hpp>

#include <algorithm>
#include <cmath>

namespace suspension::pd {

using particles::Kind;

namespace {
// Per bin: n, sum vx, sum vy, sum |v|^2 of the fluid particles with wrapped x < x_width;
// `members` (optional) receives pairs (particle index, bin).
// `subset` (optional): the candidate particle indices, in increasing order (the sums are
// then accumulated in the same order as a full scan: the same bits).
void bin_sums(const particles::ParticleArrays& particles, const particles::ChannelBox& box, double x_width,
              int bins, double length, std::vector<double>& sums, std::vector<int>* members,
              const std::vector<int>* subset = nullptr) {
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
}  // namespace

double thermal_temperature(const particles::ParticleArrays& particles, const particles::ChannelBox& box,
                           double x_width, int bins, double length, double mass) {
  std::vector<double> sums;
  bin_sums(particles, box, x_width, bins, length, sums, nullptr);
  return temperature_from_sums(sums, bins, mass);
}

StripThermostat::StripThermostat(const Params& p) : p_(p) {
  bins_ = std::max(1, static_cast<int>(std::lround(p.length / p.width)));
}

double StripThermostat::measure(const particles::ParticleArrays& particles, const particles::ChannelBox& box) const {
  return thermal_temperature(particles, box, p_.width, bins_, p_.length, p_.mass);
}

void StripThermostat::select_candidates(const particles::ParticleArrays& particles, const std::vector<double>& x,
                                        const particles::ChannelBox& box, double margin) {
  candidates_.clear();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] != Kind::fluid) continue;
    const double w = box.wrap(x[i]);
    if (w < p_.width + margin || w >= box.length - margin) candidates_.push_back(static_cast<int>(i));
  }
  selected_ = true;
}

double StripThermostat::apply(particles::ParticleArrays& particles, const particles::ChannelBox& box, double dt) {
  std::vector<double> sums;
  bin_sums(particles, box, p_.width, bins_, p_.length, sums, &strip_, selected_ ? &candidates_ : nullptr);
  temperature_ = temperature_from_sums(sums, bins_, p_.mass);
  lambda_ = 1.0;
  if (!(temperature_ > 0)) return temperature_;
  lambda_ = std::sqrt(std::max(0.0, 1.0 + dt / p_.time_constant * (p_.temperature / temperature_ - 1.0)));
  lambda_ = std::clamp(lambda_, 0.8, 1.25);
  for (std::size_t k = 0; k + 1 < strip_.size(); k += 2) {
    const auto i = static_cast<std::size_t>(strip_[k]);
    const double* s = &sums[static_cast<std::size_t>(4 * strip_[k + 1])];
    if (s[0] < 2.0) continue;  // a lone particle has no thermal velocity to scale
    const double ux = s[1] / s[0], uy = s[2] / s[0];
    particles.vx[i] = ux + lambda_ * (particles.vx[i] - ux);
    particles.vy[i] = uy + lambda_ * (particles.vy[i] - uy);
  }
  return temperature_;
}

}  // namespace suspension::pd
