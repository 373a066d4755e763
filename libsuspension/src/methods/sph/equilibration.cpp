// The equilibration of §2.2 (sph_simulation.hpp, README "equilibration"): the fluid,
// compressed to 0.8 rho0 with small random velocities, is held, then its reference density
// raised until the mean pressure falls to the target, then settled; then the Poiseuille
// velocities of the pure fluid are set.
#include <suspension/core/error.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>

namespace suspension::sph {

using particles::Kind;

// ---------------------------------------------------------------------------- equilibration
void SphSimulation::equilibrate() {
  const auto start = std::chrono::steady_clock::now();
  const Derived& d = derived_;
  auto& p = system_.particles;
  // Random velocities of amplitude v0 in random directions (fluid), zero net momentum:
  // they break the symmetry of the lattice while the voids close.
  const double v0 = params_.random_velocity * d.sound_speed;
  double mx = 0.0, my = 0.0, count = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const double theta = system_.random.uniform(0.0, 2 * std::numbers::pi);
    p.vx[i] = v0 * std::cos(theta);
    p.vy[i] = v0 * std::sin(theta);
    mx += p.vx[i];
    my += p.vy[i];
    count += 1.0;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    p.vx[i] -= mx / count;
    p.vy[i] -= my / count;
  }
  const double rho0 = d.fluid_density;
  // "compressed by multiplying rho0 by 0.8": of the density of the fluid lattice actually
  // laid (up to 10% finer with discs), so that the start pressure is the paper's 0.54 K.
  const double lattice_spacing = d.length / fluid_columns_;
  double rho_ref = params_.compression * d.mass / (lattice_spacing * lattice_spacing);
  eos_.set_reference_density(rho_ref);
  ux_ = p.vx;
  uy_ = p.vy;
  compute_forces();

  const double dt = d.time_step;
  const auto steps_of = [&](double crossings) {
    return static_cast<std::int64_t>(std::ceil(crossings * d.acoustic_time / dt));
  };
  const double rate = (1.0 - params_.compression) * rho0 / (std::max(params_.ramp, 1e-12) * d.acoustic_time);
  const double target = params_.target_pressure * eos_.bulk_modulus();
  // Hold, then raise rho_ref until the mean pressure falls to the target, then settle.
  // One parallel region per phase; thread 0 does the per-step bookkeeping (the serial
  // pressure mean, the ramp, the health check: an exception is carried out of the region).
  ensure_buffers();
  auto run = [&](std::int64_t steps, bool ramping) {
    bool reached = false, stop = false;
    std::exception_ptr error;
    in_team([&] {
      for (std::int64_t s = 0; s < steps; ++s) {
        step_team(0.0);
        particles::team_barrier();
        particles::team_single([&] {
          ++report_.steps;
          if (ramping) {
            if (mean_fluid_pressure() <= target) {
              reached = stop = true;
              return;
            }
            rho_ref += rate * dt;
            eos_.set_reference_density(rho_ref);
          }
          if (report_.steps % 200 == 0) {
            try {
              check_health();
            } catch (...) {
              error = std::current_exception();
              stop = true;
            }
          }
        });
        if (stop) break;  // the same on every thread (read after the barrier)
      }
    });
    if (error) std::rethrow_exception(error);
    return reached;
  };
  run(steps_of(params_.hold), false);
  // The ramp is allowed to overshoot rho0 by 50% of the compression before giving up.
  const std::int64_t ramp_limit = steps_of(1.5 * std::max(params_.ramp, 1e-12)) + 1;
  if (mean_fluid_pressure() > target && !run(ramp_limit, true)) {
    throw Error("SPH equilibration: the mean pressure " + std::to_string(mean_fluid_pressure() / eos_.bulk_modulus()) +
                " K did not fall to the target " + std::to_string(params_.target_pressure) + " K while rho_ref rose to " +
                std::to_string(rho_ref / rho0) + " rho0; the fluid has holes or the scene is broken");
  }
  run(steps_of(params_.settle), false);
  check_health();

  // The state the procedure leaves (README: uniform within the stated tolerance).
  double sum = 0.0, sum2 = 0.0, n = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    sum += density_[i];
    sum2 += density_[i] * density_[i];
    n += 1.0;
  }
  const double mean = sum / n;
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) worst = std::max(worst, std::abs(density_[i] / mean - 1.0));
  }
  report_.reference_density = eos_.reference_density() / rho0;
  report_.mean_pressure = mean_fluid_pressure() / eos_.bulk_modulus();
  report_.density_mean = mean / rho0;
  report_.density_spread = std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
  report_.density_max_deviation = worst;
  report_.minimum_pair_distance = minimum_fluid_distance() / d.distance;
  report_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report_.done = true;

  // §2.2: "After the equilibration, the particle velocities are set in accordance with
  // parabolic velocity profile corresponding to the Poiseuille flow."
  if (params_.initial_flow) {
    set_poiseuille_velocities();
  } else {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == Kind::fluid) p.vx[i] = p.vy[i] = 0.0;
    }
    if (system_.discs) {
      std::fill(system_.discs->vx.begin(), system_.discs->vx.end(), 0.0);
      std::fill(system_.discs->vy.begin(), system_.discs->vy.end(), 0.0);
      std::fill(system_.discs->omega.begin(), system_.discs->omega.end(), 0.0);
      system_.discs->place_members(p);
    }
  }
  ux_ = p.vx;
  uy_ = p.vy;
  compute_forces();
  system_.step = 0;
}

void SphSimulation::set_poiseuille_velocities() {
  const Derived& d = derived_;
  auto& p = system_.particles;
  // u(y) = g0 y (L - y) / (2 nu): the pure fluid under the same rho_s g = rho0 g0.
  const double curvature = d.reference_body_force / (2.0 * d.kinematic_viscosity);
  auto profile = [&](double yy) { return curvature * yy * (d.length - yy); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    p.vx[i] = profile(p.y[i]);
    p.vy[i] = 0.0;
  }
  if (system_.discs) {
    for (std::size_t n = 0; n < system_.discs->count(); ++n) {
      system_.discs->vx[n] = profile(system_.discs->y[n]);
      system_.discs->vy[n] = 0.0;
      system_.discs->omega[n] = -0.5 * curvature * (d.length - 2.0 * system_.discs->y[n]);  // half the vorticity
    }
    system_.discs->place_members(p);
    if (fixed_) fixed_->restore(*system_.discs, p);  // held discs stay at rest
  }
}

// The measurements the equilibration uses.
double SphSimulation::mean_fluid_pressure() const {
  double sum = 0.0, n = 0.0;
  for (std::size_t i = 0; i < system_.particles.size(); ++i) {
    if (system_.particles.kind[i] != Kind::fluid) continue;
    sum += pressure_[i];
    n += 1.0;
  }
  return n > 0 ? sum / n : 0.0;
}

double SphSimulation::minimum_fluid_distance() const {
  double best = std::numeric_limits<double>::infinity();
  const ChannelImage image{system_.box};
  const auto& p = system_.particles;
  for (int c : {static_cast<int>(fluid_fluid), static_cast<int>(fluid_wall)}) {
    const auto& list = system_.list.pairs(c);
    for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i) {
      for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(list.neighbours[k]);
        const double dx = image.dx(p.x[i] - p.x[j]), dy = p.y[i] - p.y[j];
        best = std::min(best, dx * dx + dy * dy);
      }
    }
  }
  return std::sqrt(best);
}

}  // namespace suspension::sph
