// Measurements and snapshots of the channel system (measurements.hpp). The loops and the
// order of every sum are those of the methods' former copies: the same bits.
#include <suspension/engine/measurements.hpp>
#include <suspension/particles/thermal_motion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace suspension::engine {

using particles::Kind;

double kinetic_energy(const ChannelSystem& s) {
  const auto& p = s.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) e += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  }
  e *= 0.5 * s.scale.mass;
  if (s.discs) e += s.discs->kinetic_energy();
  return e;
}

double channel_temperature(const ChannelSystem& s, double bin_width) {
  const int bins = std::max(1, static_cast<int>(std::lround(s.scale.length / bin_width)));
  return particles::thermal_temperature(s.particles, s.box, s.box.length, bins, s.scale.length, s.scale.mass);
}

channel::Sample measure_sample(const ChannelSystem& s, double potential_energy, double bin_width) {
  const auto& p = s.particles;
  const double m = s.scale.mass;
  channel::Sample out;
  out.time = s.time();
  // Momentum and kinetic_energy()'s sum in one pass (each sum in its own order: the same bits).
  double px = 0.0, py = 0.0, fluid = 0.0, kinetic = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    px += p.vx[i];
    py += p.vy[i];
    fluid += 1.0;
    kinetic += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  }
  kinetic *= 0.5 * m;
  if (s.discs) kinetic += s.discs->kinetic_energy();
  px *= m;
  py *= m;
  double mass = m * fluid;
  if (s.discs) {
    px += s.discs->momentum_x();
    py += s.discs->momentum_y();
    mass += s.disc_mass();
  }
  out.momentum_x = px;
  out.momentum_y = py;
  out.v_av = mass > 0 ? px / mass : 0.0;
  out.kinetic_energy = kinetic;  // = kinetic_energy(s)
  out.potential_energy = potential_energy;
  out.temperature = channel_temperature(s, bin_width);
  return out;
}

void add_to_profile(const ChannelSystem& s, channel::ProfileBins& bins) {
  const auto& p = s.particles;
  const int nb = std::max(1, bins.bins);
  const double length = s.scale.length;
  std::vector<double> count(static_cast<std::size_t>(nb), 0.0), mean_x(count), mean_y(count), unbias(count);
  // Each fluid particle's bin, computed once (the second pass reuses it; issue 14: the
  // profile is taken at every sample).
  std::vector<std::int32_t> bin(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const auto b = static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(p.y[i] / length * nb)), 0, nb - 1));
    bin[i] = static_cast<std::int32_t>(b);
    count[b] += 1.0;
    mean_x[b] += p.vx[i];
    mean_y[b] += p.vy[i];
  }
  for (std::size_t b = 0; b < count.size(); ++b) {
    if (count[b] > 0) {
      mean_x[b] /= count[b];
      mean_y[b] /= count[b];
    }
    // n/(n-1): the bin mean removed one velocity sample's worth of fluctuation.
    unbias[b] = count[b] > 1 ? count[b] / (count[b] - 1.0) : 0.0;
  }
  const double half_mass = 0.5 * s.scale.mass;
  if (bins.length != length || bins.bins != nb) {  // other bins than the first pass's: ProfileBins::add bins anew
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid) continue;
      const auto b = static_cast<std::size_t>(bin[i]);
      const double ex = p.vx[i] - mean_x[b], ey = p.vy[i] - mean_y[b];
      bins.add(p.y[i], p.vx[i], half_mass * (ex * ex + ey * ey) * unbias[b]);
    }
    return;
  }
  // The same L and bin count: ProfileBins::add's bin of y (floor(y / L bins), the edge bin
  // for a y outside [0, L]) is the first pass's, so its sums are added here directly, in
  // the same order (the same bits without its division and call per particle).
  bins.size_on_first_use();
  double* count_out = bins.count.data();
  double* vx_out = bins.sum_vx.data();
  double* vx2_out = bins.sum_vx2.data();
  double* thermal_out = bins.sum_thermal.data();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const auto b = static_cast<std::size_t>(bin[i]);
    const double vx = p.vx[i];
    const double ex = vx - mean_x[b], ey = p.vy[i] - mean_y[b];
    count_out[b] += 1;
    vx_out[b] += vx;
    vx2_out[b] += vx * vx;
    thermal_out[b] += half_mass * (ex * ex + ey * ey) * unbias[b];
  }
}

channel::ChannelConstants channel_constants(const ChannelSystem& s, double reference_viscosity) {
  channel::ChannelConstants c;
  c.length = s.scale.length;
  c.body_force = s.body_force;
  c.density = s.suspension_density;
  c.fluid_mass = s.scale.mass;
  c.sound_speed = s.scale.sound_speed;
  c.time_unit = s.scale.time_unit;
  c.reference_viscosity = reference_viscosity;
  c.flux_mode_floor = true;  // fluid between the two no-slip wall rows of the channel
  c.fluid_particles = static_cast<std::int64_t>(s.particles.count(Kind::fluid));
  c.discs = s.discs ? static_cast<std::int64_t>(s.discs->count()) : 0;
  c.particle_distance = s.scale.distance;
  c.disc_radius = s.discs ? s.scale.radius : 0.0;
  c.disc_ring_radius = s.discs ? s.discs->shape().ring_radius : 0.0;
  return c;
}

channel::Snapshot snapshot(const ChannelSystem& s) {
  const auto& p = s.particles;
  channel::Snapshot out;
  out.length = s.scale.length;
  out.x.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.x.push_back(s.box.wrap(p.x[i]));
    out.y.push_back(p.y[i]);
    out.kind.push_back(static_cast<int>(p.kind[i]));
  }
  out.id = p.stable_ids(s.discs ? s.discs->shape().members() : 0);
  if (s.discs) {
    for (std::size_t n = 0; n < s.discs->count(); ++n) {
      out.disc_x.push_back(s.box.wrap(s.discs->x[n]));
      out.disc_y.push_back(s.discs->y[n]);
      out.disc_angle.push_back(s.discs->angle[n]);
      out.disc_radius.push_back(s.discs->shape().ring_radius);
    }
  }
  return out;
}

}  // namespace suspension::engine
