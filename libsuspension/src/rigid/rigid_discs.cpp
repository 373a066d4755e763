// Rigid discs, eq. (7) (see rigid_discs.hpp).
#include <suspension/rigid/rigid_discs.hpp>

#include <cmath>

namespace suspension::rigid {

using particles::Kind;
using particles::ParticleArrays;

void RigidDiscs::add(double cx, double cy, double phi, double ux, double uy, double w) {
  x.push_back(cx);
  y.push_back(cy);
  angle.push_back(phi);
  vx.push_back(ux);
  vy.push_back(uy);
  omega.push_back(w);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
}

void RigidDiscs::add_members(ParticleArrays& particles) {
  const int members = shape_.members();
  for (std::size_t d = 0; d < count(); ++d) {
    for (int k = 0; k < members; ++k) {
      const auto slot = static_cast<std::int32_t>(d * static_cast<std::size_t>(members) + static_cast<std::size_t>(k));
      particles.add(0.0, 0.0, Kind::member, static_cast<std::int32_t>(d), slot);
    }
  }
  index_members(particles);
  place_members(particles);
}

void RigidDiscs::index_members(const ParticleArrays& particles) {
  member_particle_.assign(member_count(), -1);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] == Kind::member) {
      member_particle_[static_cast<std::size_t>(particles.tag[i])] = static_cast<std::int32_t>(i);
    }
  }
}

void RigidDiscs::place_members(ParticleArrays& particles) const {
  const int members = shape_.members();
  const long discs = static_cast<long>(count());
  for (long dl = 0; dl < discs; ++dl) {
    const auto d = static_cast<std::size_t>(dl);
    const double c = std::cos(angle[d]), s = std::sin(angle[d]);
    for (int k = 0; k < members; ++k) {
      const auto i = static_cast<std::size_t>(member_particle(d, k));
      const double ox = c * shape_.offset_x[static_cast<std::size_t>(k)] - s * shape_.offset_y[static_cast<std::size_t>(k)];
      const double oy = s * shape_.offset_x[static_cast<std::size_t>(k)] + c * shape_.offset_y[static_cast<std::size_t>(k)];
      particles.x[i] = x[d] + ox;
      particles.y[i] = y[d] + oy;
      particles.vx[i] = vx[d] - omega[d] * oy;
      particles.vy[i] = vy[d] + omega[d] * ox;
    }
  }
}

void RigidDiscs::gather_forces(const ParticleArrays& particles) {
  const int members = shape_.members();
  const long discs = static_cast<long>(count());
  for (long dl = 0; dl < discs; ++dl) {
    const auto d = static_cast<std::size_t>(dl);
    const double c = std::cos(angle[d]), s = std::sin(angle[d]);
    double sx = 0.0, sy = 0.0, st = 0.0;
    for (int k = 0; k < members; ++k) {
      const auto i = static_cast<std::size_t>(member_particle(d, k));
      const double ox = c * shape_.offset_x[static_cast<std::size_t>(k)] - s * shape_.offset_y[static_cast<std::size_t>(k)];
      const double oy = s * shape_.offset_x[static_cast<std::size_t>(k)] + c * shape_.offset_y[static_cast<std::size_t>(k)];
      sx += particles.fx[i];
      sy += particles.fy[i];
      st += ox * particles.fy[i] - oy * particles.fx[i];
    }
    fx[d] = sx;
    fy[d] = sy;
    torque[d] = st;
  }
}

void RigidDiscs::kick(double dt, double gx, double gy) {
  const double inv_mass = 1.0 / shape_.mass, inv_inertia = 1.0 / shape_.inertia;
  for (std::size_t d = 0; d < count(); ++d) {
    vx[d] += (fx[d] * inv_mass + gx) * dt;
    vy[d] += (fy[d] * inv_mass + gy) * dt;
    omega[d] += torque[d] * inv_inertia * dt;
  }
}

void RigidDiscs::drift(double dt) {
  for (std::size_t d = 0; d < count(); ++d) {
    x[d] += vx[d] * dt;
    y[d] += vy[d] * dt;
    angle[d] += omega[d] * dt;
  }
}

void RigidDiscs::wrap(const particles::ChannelBox& box) {
  for (auto& cx : x) cx = box.wrap(cx);
}

double RigidDiscs::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t d = 0; d < count(); ++d) {
    e += 0.5 * shape_.mass * (vx[d] * vx[d] + vy[d] * vy[d]) + 0.5 * shape_.inertia * omega[d] * omega[d];
  }
  return e;
}

double RigidDiscs::momentum_x() const {
  double p = 0.0;
  for (double v : vx) p += shape_.mass * v;
  return p;
}

double RigidDiscs::momentum_y() const {
  double p = 0.0;
  for (double v : vy) p += shape_.mass * v;
  return p;
}

double RigidDiscs::angular_momentum() const {
  double l = 0.0;
  for (std::size_t d = 0; d < count(); ++d) {
    l += shape_.mass * (x[d] * vy[d] - y[d] * vx[d]) + shape_.inertia * omega[d];
  }
  return l;
}

}  // namespace suspension::rigid
