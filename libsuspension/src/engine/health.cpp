// Health checks of the channel system (health.hpp).
#include <suspension/core/error.hpp>
#include <suspension/engine/health.hpp>

#include <cmath>

namespace suspension::engine {

using particles::Kind;

void check_fluid(const ChannelSystem& s, const std::string& at, const std::string& state,
                 const std::function<bool(std::size_t)>& finite_too,
                 const std::function<void(std::size_t, const std::string&)>& more) {
  const auto& p = s.particles;
  const double vs = s.scale.sound_speed, vmax = 5.0 * vs;
  const double margin = s.scale.distance;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    auto who = [&] { return at + ": fluid particle " + std::to_string(p.tag[i]); };
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(v2) || (finite_too && !finite_too(i))) {
      throw Error(who() + " has a non-finite " + state);
    }
    if (v2 > vmax * vmax) {
      throw Error(who() + " moves at " + std::to_string(std::sqrt(v2) / vs) +
                  " v_s (limit 5 v_s); the time step is too large or the state is broken");
    }
    if (more) more(i, who());
    if (p.y[i] < s.box.y_min - margin || p.y[i] > s.box.y_max + margin) {
      throw Error(who() + " left the channel through a wall (y = " + std::to_string(p.y[i]) + ")");
    }
  }
}

void check_discs(const ChannelSystem& s, const std::string& at) {
  if (!s.discs) return;
  const auto& d = *s.discs;
  const double radius = d.shape().ring_radius;  // the member rings must not overlap
  for (std::size_t n = 0; n < d.count(); ++n) {
    if (!std::isfinite(d.x[n]) || !std::isfinite(d.y[n]) || !std::isfinite(d.vx[n]) || !std::isfinite(d.vy[n]) ||
        !std::isfinite(d.omega[n])) {
      throw Error(at + ": disc " + std::to_string(n) + " has a non-finite state");
    }
    if (d.y[n] < 0.0 || d.y[n] > s.scale.length) {
      throw Error(at + ": disc " + std::to_string(n) + " entered a wall (centre y = " + std::to_string(d.y[n]) + ")");
    }
  }
  for (std::size_t m = 0; m < d.count(); ++m) {
    for (std::size_t n = m + 1; n < d.count(); ++n) {
      const double dx = s.box.minimum_image(d.x[m] - d.x[n]), dy = d.y[m] - d.y[n];
      if (dx * dx + dy * dy < 4.0 * radius * radius) {
        throw Error(at + ": discs " + std::to_string(m) + " and " + std::to_string(n) + " overlap (centre distance " +
                    std::to_string(std::sqrt(dx * dx + dy * dy) / radius) + " R < 2R)");
      }
    }
  }
}

}  // namespace suspension::engine
