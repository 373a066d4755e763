// Per-particle arrays (see particle_arrays.hpp).
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/team.hpp>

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

void ParticleArrays::permute_team(const std::vector<std::int32_t>& order, ParticleArrays& scratch, int chunks) {
  const std::size_t n = order.size();
  team_single([&] {
    scratch.x.resize(n);
    scratch.y.resize(n);
    scratch.vx.resize(n);
    scratch.vy.resize(n);
    scratch.fx.resize(n);
    scratch.fy.resize(n);
    scratch.kind.resize(n);
    scratch.body.resize(n);
    scratch.tag.resize(n);
  });
  for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = chunk_range(n, c, chunks);
    for (std::size_t p = first; p < last; ++p) {
      const auto o = static_cast<std::size_t>(order[p]);
      scratch.x[p] = x[o];
      scratch.y[p] = y[o];
      scratch.vx[p] = vx[o];
      scratch.vy[p] = vy[o];
      scratch.fx[p] = fx[o];
      scratch.fy[p] = fy[o];
      scratch.kind[p] = kind[o];
      scratch.body[p] = body[o];
      scratch.tag[p] = tag[o];
    }
  });
  team_barrier();
  team_single([&] {
    x.swap(scratch.x);
    y.swap(scratch.y);
    vx.swap(scratch.vx);
    vy.swap(scratch.vy);
    fx.swap(scratch.fx);
    fy.swap(scratch.fy);
    kind.swap(scratch.kind);
    body.swap(scratch.body);
    tag.swap(scratch.tag);
  });
}

std::size_t ParticleArrays::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

std::vector<std::int32_t> ParticleArrays::stable_ids(std::int32_t members_per_body) const {
  std::int32_t first_member = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (kind[i] != Kind::member) first_member = std::max(first_member, tag[i] + 1);
  }
  std::vector<std::int32_t> ids(size());
  for (std::size_t i = 0; i < size(); ++i) {
    ids[i] = kind[i] == Kind::member ? first_member + body[i] * members_per_body + tag[i] : tag[i];
  }
  return ids;
}

}  // namespace suspension::particles
