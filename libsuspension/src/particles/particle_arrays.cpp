// Per-particle arrays (see particle_arrays.hpp).
#include <suspension/particles/particle_arrays.hpp>

#include <algorithm>

namespace suspension::particles {

void ParticleArrays::add(double px, double py, Kind k, std::int32_t body_index, std::int32_t tag_value) {
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  kind.push_back(k);
  body.push_back(body_index);
  tag.push_back(tag_value);
}

void ParticleArrays::permute(const std::vector<std::int32_t>& order) {
  apply_permutation(order, x);
  apply_permutation(order, y);
  apply_permutation(order, vx);
  apply_permutation(order, vy);
  apply_permutation(order, fx);
  apply_permutation(order, fy);
  apply_permutation(order, kind);
  apply_permutation(order, body);
  apply_permutation(order, tag);
}

std::size_t ParticleArrays::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace suspension::particles
