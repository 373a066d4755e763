// The one leap-frog step of the channel (kick-drift-kick form), for both force models:
//   discs:  V += (F/m_p + g) dt/2, omega += T/Theta dt/2; centre += V dt, angle += omega dt;
//           members placed rigidly
//   fluid:  v += (F/m + g) dt/2;  x += v dt      (walls frozen)
//   list rebuilt (with the spatial sort) if a particle moved more than skin/2
//   forces of the model (PD: eq. 6; SPH: density, EOS, eq. 9, eq. 6 for the discs)
//   fluid:  v += (F/m + g) dt/2;  discs: forces gathered, second half kick
//   the model's end of step (PD: the strip thermostat).
// Called by every thread of a team (particles/team.hpp). The per-particle loops cut the
// particles into the same fixed chunks (chunk_range), so a thread works on the same
// particles from one phase to the next without a barrier in between; the discs (at most a
// few hundred bodies) are integrated by one thread.
//
// A Model provides (called by every thread of the team):
//   static constexpr bool packs_positions;  double* packed();   // x, y interleaved (PD's pair loop)
//   optional: void pack(std::size_t i, double x, double y);     // with packs_positions: a second layout (PD's clusters)
//   void rebuild_team(bool sort);           // the list (and sort); ends with a barrier
//   void forces_team(double g);             // pair forces into per-chunk buffers (no final barrier)
//   void reduce(std::size_t i, double& fx, double& fy);  // the force on particle i from the buffers
//   void after_kick(int chunk);             // after the second kick of a chunk (PD: thermostat sums)
//   bool barrier_after_kick() const;        // a barrier is needed before end_team without discs
//   void end_team(double dt);               // after the discs' second kick (PD: thermostat scaling)
#pragma once

#include <suspension/engine/channel_system.hpp>

#include <algorithm>

namespace suspension::engine {

template <class Model>
void leapfrog_step_team(ChannelSystem& s, Model& model, double g) {
  auto& p = s.particles;
  const double dt = s.scale.time_step, half = 0.5 * dt;
  const double inv_mass = 1.0 / s.scale.mass;
  const int chunks = s.threads;
  const std::size_t n = p.size();

  // First half kick and drift. Discs first: their members' new positions enter the
  // displacement check below.
  if (s.discs) {
    particles::team_single([&] {
      s.discs->kick(half, g, 0.0);
      s.discs->drift(dt);
      s.discs->place_members(p);
    });
  }
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    double* x = p.x.data();
    double* y = p.y.data();
    double* vx = p.vx.data();
    double* vy = p.vy.data();
    const double* fx = p.fx.data();
    const double* fy = p.fy.data();
    const particles::Kind* kind = p.kind.data();
    const double* x0 = s.list.build_x().data();
    const double* y0 = s.list.build_y().data();
    [[maybe_unused]] double* xy = model.packed();
    double moved2 = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      if (kind[i] == particles::Kind::fluid) {
        vx[i] += (fx[i] * inv_mass + g) * half;
        vy[i] += fy[i] * inv_mass * half;
        x[i] += vx[i] * dt;
        y[i] += vy[i] * dt;
      }
      if constexpr (Model::packs_positions) {
        xy[2 * i] = x[i];
        xy[2 * i + 1] = y[i];
        if constexpr (requires { model.pack(i, x[i], y[i]); }) model.pack(i, x[i], y[i]);  // a second layout
      }
      const double dx = x[i] - x0[i], dy = y[i] - y0[i];
      moved2 = std::max(moved2, dx * dx + dy * dy);
    }
    s.moved[static_cast<std::size_t>(c)].value = moved2;
  });
  particles::team_barrier();
  // Rebuild (and re-sort) when a particle may have crossed the skin (the same decision
  // on every thread).
  if (list_expired(s)) model.rebuild_team(true);

  model.forces_team(g);
  particles::team_barrier();

  // The reduction fused with the second half kick.
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    double* vx = p.vx.data();
    double* vy = p.vy.data();
    double* fx = p.fx.data();
    double* fy = p.fy.data();
    const particles::Kind* kind = p.kind.data();
    for (std::size_t i = first; i < last; ++i) {
      model.reduce(i, fx[i], fy[i]);
      if (kind[i] == particles::Kind::fluid) {
        vx[i] += (fx[i] * inv_mass + g) * half;
        vy[i] += fy[i] * inv_mass * half;
      }
    }
    model.after_kick(c);
  });
  if (s.discs || model.barrier_after_kick()) particles::team_barrier();
  if (s.discs) {
    particles::team_single([&] {
      s.discs->gather_forces(p);
      s.discs->kick(half, g, 0.0);
      s.discs->place_members(p);  // member velocities (positions unchanged)
    });
  }
  model.end_team(dt);
}

}  // namespace suspension::engine
