// Eq. (8) of the seed paper: the channel at resolution N (channel_scale.hpp).
#include <suspension/core/error.hpp>
#include <suspension/engine/channel_scale.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace suspension::engine {

ChannelScale scale_channel(const ChannelScaleInputs& p, const char* method) {
  ChannelScale d;
  d.columns = static_cast<int>(std::lround(std::sqrt(static_cast<double>(p.fluid_particles))));
  if (d.columns < 3) throw Error(std::string(method) + ": fluid_particles gives fewer than 3 lattice columns");
  d.lattice_sites = static_cast<std::int64_t>(d.columns) * d.columns;
  d.scale = p.reference_particles / static_cast<double>(d.lattice_sites);
  const double root = std::sqrt(d.scale);
  d.distance = root * p.distance;  // eq. (8): a1 = sqrt(N0/N1) a0
  d.mass = d.scale * p.mass;       //          m1 = (N0/N1) m0
  d.force = root * p.force;        //          f1 = sqrt(N0/N1) f0
  d.spacing = p.lattice_ratio * d.distance;
  d.length = d.columns * d.spacing;
  d.sound_speed = std::sqrt(6.0 * d.force * d.distance / d.mass);
  d.time_unit = 2.0 * std::numbers::pi * std::sqrt(d.mass * d.distance / (6.0 * d.force));
  d.time_step = p.time_step_ratio * d.time_unit;
  d.cutoff = p.cutoff_ratio * d.distance;
  d.fluid_density = d.mass / (d.spacing * d.spacing);
  d.reference_body_force = p.body_force_on ? d.scale * p.body_force_ratio * p.force / p.mass : 0.0;
  d.radius = p.radius_over_length * d.length;
  d.ring_radius = d.radius + p.ring_offset * d.distance;
  d.discs = static_cast<std::int64_t>(
      std::llround(p.concentration * d.length * d.length / (std::numbers::pi * d.radius * d.radius)));
  return d;
}

}  // namespace suspension::engine
