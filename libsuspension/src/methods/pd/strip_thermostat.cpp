// Berendsen strip thermostat on the thermal velocity (see strip_thermostat.hpp).
#include <suspension/particles/team.hpp>
#include <suspension/methods/pd/strip_thermostat.hpp>

#include <algorithm>
#include <cmath>

namespace suspension::pd {

using particles::Kind;

using particles::bin_sums;
using particles::temperature_from_sums;

StripThermostat::StripThermostat(const Params& p) : p_(p) {
  bins_ = std::max(1, static_cast<int>(std::lround(p.length / p.width)));
}

double StripThermostat::measure(const particles::ParticleArrays& particles, const particles::ChannelBox& box) const {
  return thermal_temperature(particles, box, p_.width, bins_, p_.length, p_.mass);
}

void StripThermostat::prepare(int chunks) {
  chunks = std::max(1, chunks);
  if (chunks == chunks_) return;
  chunks_ = chunks;
  const auto m = static_cast<std::size_t>(chunks);
  candidates_.assign(m, {});
  strip_.assign(m, {});
  partial_.assign(m, std::vector<double>(static_cast<std::size_t>(4 * bins_), 0.0));
  combined_.assign(m, std::vector<double>(static_cast<std::size_t>(4 * bins_), 0.0));
  selected_ = false;
}

void StripThermostat::select_candidates_team(const particles::ParticleArrays& particles, const std::vector<double>& x,
                                             const particles::ChannelBox& box, double margin, int c) {
  auto& out = candidates_[static_cast<std::size_t>(c)];
  out.clear();
  const auto [first, last] = particles::chunk_range(particles.size(), c, chunks_);
  for (std::size_t i = first; i < last; ++i) {
    if (particles.kind[i] != Kind::fluid) continue;
    const double w = box.wrap(x[i]);
    if (w < p_.width + margin || w >= box.length - margin) out.push_back(static_cast<int>(i));
  }
  if (c == 0) selected_ = true;
}

void StripThermostat::select_candidates(const particles::ParticleArrays& particles, const std::vector<double>& x,
                                        const particles::ChannelBox& box, double margin) {
  prepare(1);
  select_candidates_team(particles, x, box, margin, 0);
}

void StripThermostat::partial_sums(const particles::ParticleArrays& particles, const particles::ChannelBox& box,
                                   int c) {
  const auto k = static_cast<std::size_t>(c);
  if (selected_) {
    bin_sums(particles, box, p_.width, bins_, p_.length, partial_[k], &strip_[k], &candidates_[k]);
  } else {
    // No selection: scan the chunk's particles (as a subset, in increasing order).
    auto& all = candidates_[k];
    all.clear();
    const auto [first, last] = particles::chunk_range(particles.size(), c, chunks_);
    for (std::size_t i = first; i < last; ++i) all.push_back(static_cast<int>(i));
    bin_sums(particles, box, p_.width, bins_, p_.length, partial_[k], &strip_[k], &all);
  }
}

void StripThermostat::scale(particles::ParticleArrays& particles, double dt, int c) {
  auto& sums = combined_[static_cast<std::size_t>(c)];
  sums = partial_[0];
  for (std::size_t t = 1; t < partial_.size(); ++t) {
    for (std::size_t q = 0; q < sums.size(); ++q) sums[q] += partial_[t][q];
  }
  const double temperature = temperature_from_sums(sums, bins_, p_.mass);
  double lambda = 1.0;
  if (temperature > 0) {
    lambda = std::sqrt(std::max(0.0, 1.0 + dt / p_.time_constant * (p_.temperature / temperature - 1.0)));
    lambda = std::clamp(lambda, 0.8, 1.25);
  }
  if (c == 0) {
    temperature_ = temperature;
    lambda_ = lambda;
  }
  if (!(temperature > 0)) return;
  const auto& strip = strip_[static_cast<std::size_t>(c)];
  for (std::size_t k = 0; k + 1 < strip.size(); k += 2) {
    const auto i = static_cast<std::size_t>(strip[k]);
    const double* s = &sums[static_cast<std::size_t>(4 * strip[k + 1])];
    if (s[0] < 2.0) continue;  // a lone particle has no thermal velocity to scale
    const double ux = s[1] / s[0], uy = s[2] / s[0];
    particles.vx[i] = ux + lambda * (particles.vx[i] - ux);
    particles.vy[i] = uy + lambda * (particles.vy[i] - uy);
  }
}

double StripThermostat::apply(particles::ParticleArrays& particles, const particles::ChannelBox& box, double dt) {
  if (chunks_ < 1) prepare(1);
  for (int c = 0; c < chunks_; ++c) partial_sums(particles, box, c);
  for (int c = 0; c < chunks_; ++c) scale(particles, dt, c);
  return temperature_;
}

}  // namespace suspension::pd
