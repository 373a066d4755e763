// The SPH fluid in a doubly periodic box (see periodic_fluid.hpp).
#include <suspension/core/error.hpp>
#include "periodic_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace suspension::sph {

PeriodicFluid::PeriodicFluid(const Params& params) : p_(params) {
  if (p_.columns < 3 || p_.rows < 3 || !(p_.spacing > 0) || !(p_.distance > 0) || !(p_.mass > 0)) {
    throw Error("periodic SPH fluid: need at least 3 x 3 particles and positive spacing, distance, mass");
  }
  const double a = p_.distance, m = p_.mass, f = p_.force;
  sound_speed_ = p_.sound_speed > 0 ? p_.sound_speed : std::sqrt(6.0 * f * a / m);
  time_unit_ = 2.0 * std::numbers::pi * std::sqrt(m * a / (6.0 * f));
  dt_ = p_.time_step * time_unit_;
  skin_ = p_.skin * a;
  const double h = p_.cutoff_ratio * a;
  law_.kernel = SmoothingKernel(h);
  law_.viscosity = MonaghanViscosity(p_.alpha, p_.beta, h, sound_speed_, p_.epsilon, a);
  law_.core = CorePotential(p_.core_force * f, p_.core_cutoff * a);
  law_.mass = m;
  box_.lx = p_.columns * p_.spacing;
  box_.ly = p_.rows * p_.spacing;
  for (int j = 0; j < p_.rows; ++j) {
    for (int i = 0; i < p_.columns; ++i) {
      x.push_back((i + 0.5) * p_.spacing);
      y.push_back((j + 0.5) * p_.spacing);
    }
  }
  const std::size_t n = x.size();
  vx.assign(n, 0.0);
  vy.assign(n, 0.0);
  rho0_ = m / (p_.spacing * p_.spacing);
  const double b = p_.stiffness * rho0_ * sound_speed_ * sound_speed_;
  eos_ = TaitEquationOfState(b, rho0_, p_.gamma);
  // The reference density that gives the perfect lattice the background pressure.
  rebuild();
  density_acc_.reset(n, 1, 1);
  add_density<DensitySides::both>(pairs_, box_, x.data(), y.data(), no_kinds_, law_.kernel, m, density_acc_, 0);
  density_acc_.reduce(0, density, 1);
  rho_lattice_ = m * law_.kernel.self_value() + density[0];
  const double target = p_.background_pressure * eos_.bulk_modulus();
  eos_.set_reference_density(rho_lattice_ / std::pow(1.0 + target / b, 1.0 / p_.gamma));
  refresh();
}

void PeriodicFluid::rebuild() {
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = PeriodicBox::wrap(x[i], box_.lx);
    y[i] = PeriodicBox::wrap(y[i], box_.ly);
  }
  pairs_ = periodic_pairs(box_, x, y, law_.kernel.support() + skin_);
  x_build_ = x;
  y_build_ = y;
}

void PeriodicFluid::compute_forces(const std::vector<double>& ux, const std::vector<double>& uy) {
  const std::size_t n = x.size();
  const int chunks = std::max(1, p_.threads);
  const double m = p_.mass;
  // 1. density by summation, self term included
  density_acc_.reset(n, 1, chunks);
  add_density<DensitySides::both>(pairs_, box_, x.data(), y.data(), no_kinds_, law_.kernel, m, density_acc_, 0);
  density_acc_.reduce(0, density, chunks);
  const double self = m * law_.kernel.self_value();
  // 2. equation of state
  pressure.resize(n);
  pressure_term_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    density[i] += self;
    pressure[i] = eos_.pressure(density[i]);
    pressure_term_[i] = pressure[i] / (density[i] * density[i]);
  }
  // 3. forces
  FluidView view{x.data(), y.data(), ux.data(), uy.data(), density.data(), pressure_term_.data()};
  force_acc_.reset(n, chunks);
  add_fluid_forces(pairs_, box_, view, law_, force_acc_);
  force_acc_.reduce(fx, fy);
}

void PeriodicFluid::refresh() {
  rebuild();
  compute_forces(vx, vy);
}

void PeriodicFluid::step(double gx) {
  const std::size_t n = x.size();
  const double inv_m = 1.0 / p_.mass, half = 0.5 * dt_;
  // 4. integrate: kick, drift (the forces of the previous step)
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += (fx[i] * inv_m + gx) * half;
    vy[i] += fy[i] * inv_m * half;
    x[i] += vx[i] * dt_;
    y[i] += vy[i] * dt_;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x_build_[i], dy = y[i] - y_build_[i];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  if (worst > 0.25 * skin_ * skin_) rebuild();
  // Velocity in S_ij: the half-step velocity, or its extrapolation to the force time.
  const double w = p_.extrapolate_velocity ? half : 0.0;
  ux_.resize(n);
  uy_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ux_[i] = vx[i] + (fx[i] * inv_m + gx) * w;
    uy_[i] = vy[i] + fy[i] * inv_m * w;
  }
  compute_forces(ux_, uy_);
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += (fx[i] * inv_m + gx) * half;
    vy[i] += fy[i] * inv_m * half;
  }
  time_ += dt_;
  ++steps_;
}

void PeriodicFluid::advance(std::int64_t steps, double gx) {
  for (std::int64_t s = 0; s < steps; ++s) step(gx);
}

double PeriodicFluid::momentum_x() const {
  double sum = 0.0;
  for (double v : vx) sum += v;
  return p_.mass * sum;
}
double PeriodicFluid::momentum_y() const {
  double sum = 0.0;
  for (double v : vy) sum += v;
  return p_.mass * sum;
}
double PeriodicFluid::kinetic_energy() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < vx.size(); ++i) sum += vx[i] * vx[i] + vy[i] * vy[i];
  return 0.5 * p_.mass * sum;
}
double PeriodicFluid::potential_energy() const {
  const double b = eos_.coefficient(), rr = eos_.reference_density(), g = p_.gamma;
  double e = 0.0;
  for (double rho : density) e += b * ((std::pow(rho / rr, g - 1.0) - 1.0) / ((g - 1.0) * rr) + 1.0 / rho - 1.0 / rr);
  e *= p_.mass;
  for (std::size_t i = 0; i + 1 < pairs_.offsets.size(); ++i) {
    for (std::size_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(pairs_.neighbours[k]);
      const double dx = box_.dx(x[i] - x[j]), dy = box_.dy(y[i] - y[j]);
      e += law_.core.energy(dx * dx + dy * dy);
    }
  }
  return e;
}

double PeriodicFluid::force_sum_x() const {
  double sum = 0.0;
  for (double f : fx) sum += f;
  return sum;
}
double PeriodicFluid::force_sum_y() const {
  double sum = 0.0;
  for (double f : fy) sum += f;
  return sum;
}

double PeriodicFluid::minimum_pair_distance() const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < pairs_.offsets.size(); ++i) {
    for (std::size_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(pairs_.neighbours[k]);
      const double dx = box_.dx(x[i] - x[j]), dy = box_.dy(y[i] - y[j]);
      best = std::min(best, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best);
}

void PeriodicFluid::check_health() const {
  const double vmax = 5.0 * sound_speed_, rho_ref = eos_.reference_density();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i];
    const std::string where = "SPH blow-up at step " + std::to_string(steps_) + ": particle " + std::to_string(i);
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(v2) || !std::isfinite(density[i])) {
      throw Error(where + " has a non-finite position, velocity or density");
    }
    if (v2 > vmax * vmax) {
      throw Error(where + " moves at " + std::to_string(std::sqrt(v2) / sound_speed_) +
                  " v_s (limit 5 v_s); the time step is too large or the state is broken");
    }
    if (!(density[i] > 0.5 * rho_ref && density[i] < 1.5 * rho_ref)) {
      throw Error(where + " has density " + std::to_string(density[i] / rho_ref) +
                  " rho_ref (allowed (0.5, 1.5)); the fluid is tearing or collapsing");
    }
  }
}

}  // namespace suspension::sph
