// Per-particle state of a channel simulation, as structure-of-arrays (the pair loops
// stream x and y; the integrator streams v and f). Method-independent: PD and SPH both
// use it, SPH adds its own density/pressure arrays next to it (a PD scene allocates none).
//
// Every particle is fluid (integrated), wall (frozen, never moves) or a member of a
// rigid disc (moved by the rigid-body integrator, src/rigid). `body` is the disc index
// of a member and -1 otherwise; `tag` is a stable identity that survives the spatial
// sort (for members: the member slot in RigidDiscs, for others: the creation index).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace suspension::particles {

enum class Kind : std::int8_t { fluid = 0, wall = 1, member = 2 };

struct ParticleArrays {
  std::vector<double> x, y;    // position
  std::vector<double> vx, vy;  // velocity
  std::vector<double> fx, fy;  // force (pair forces only; body force is added by the integrator)
  std::vector<Kind> kind;
  std::vector<std::int32_t> body;  // disc index of a member, -1 for fluid and wall
  std::vector<std::int32_t> tag;   // stable identity (see above)

  std::size_t size() const { return x.size(); }
  // Append one particle at rest.
  void add(double px, double py, Kind k, std::int32_t body_index, std::int32_t tag_value);
  // Reorder all arrays: new particle p is old particle order[p].
  void permute(const std::vector<std::int32_t>& order);
  // The same inside a parallel region (every thread calls it; chunk c of `chunks` moves
  // its share of the new order), through `scratch`, whose arrays are swapped in (no
  // allocation once scratch has the size). Ends with a barrier.
  void permute_team(const std::vector<std::int32_t>& order, ParticleArrays& scratch, int chunks);
  // Number of particles of one kind.
  std::size_t count(Kind k) const;
  // A unique, sort-independent id per particle (in array order): a fluid or wall particle's
  // tag, a member's T + body x members_per_body + slot with T = 1 + the largest fluid or
  // wall tag (not their count: PD removes trapped fluid after tagging, leaving gaps).
  // Snapshots carry it so trajectory files keep one particle per index.
  std::vector<std::int32_t> stable_ids(std::int32_t members_per_body) const;
};

// Reorder `values` so that new element p is old element order[p] (order may also be a
// selection: fewer, distinct indices).
template <class T>
void apply_permutation(const std::vector<std::int32_t>& order, std::vector<T>& values) {
  std::vector<T> out(order.size());  // order may select fewer elements
  for (std::size_t p = 0; p < order.size(); ++p) out[p] = values[static_cast<std::size_t>(order[p])];
  values.swap(out);
}

}  // namespace suspension::particles
