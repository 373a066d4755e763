// `fixed_discs: true`: the held discs and the record of their force and torque
// (fixed_discs.hpp, README "Fixed discs").
#include <suspension/methods/sph/fixed_discs.hpp>

#include <algorithm>

namespace suspension::sph {

void FixedDiscRecord::hold(const rigid::RigidDiscs& discs) {
  x = discs.x;
  y = discs.y;
  angle = discs.angle;
  sum_fx.assign(discs.count(), 0.0);
  sum_fy.assign(discs.count(), 0.0);
  sum_torque.assign(discs.count(), 0.0);
  in_block = recorded_steps = 0;
  time.clear();
  fx.clear();
  fy.clear();
  torque.clear();
}

void FixedDiscRecord::restore(rigid::RigidDiscs& discs, particles::ParticleArrays& particles) const {
  discs.x = x;
  discs.y = y;
  discs.angle = angle;
  std::fill(discs.vx.begin(), discs.vx.end(), 0.0);
  std::fill(discs.vy.begin(), discs.vy.end(), 0.0);
  std::fill(discs.omega.begin(), discs.omega.end(), 0.0);
  discs.place_members(particles);
}

void FixedDiscRecord::record(const rigid::RigidDiscs& discs, double time_step) {
  for (std::size_t d = 0; d < discs.count(); ++d) {
    sum_fx[d] += discs.fx[d];
    sum_fy[d] += discs.fy[d];
    sum_torque[d] += discs.torque[d];
  }
  ++recorded_steps;
  if (++in_block < block_steps) return;
  const double inv = 1.0 / static_cast<double>(in_block);
  time.push_back(static_cast<double>(recorded_steps) * time_step);
  for (std::size_t d = 0; d < discs.count(); ++d) {
    fx.push_back(sum_fx[d] * inv);
    fy.push_back(sum_fy[d] * inv);
    torque.push_back(sum_torque[d] * inv);
    sum_fx[d] = sum_fy[d] = sum_torque[d] = 0.0;
  }
  in_block = 0;
}

double FixedDiscRecord::mean(const std::vector<double>& series, std::size_t d, std::size_t first) const {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t b = first; b < blocks(); ++b, ++n) sum += series[b * discs() + d];
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace suspension::sph
