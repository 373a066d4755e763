#include "mock_simulation.hpp"

#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <numbers>
#include <thread>

namespace suspension::testing {

namespace {
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
}  // namespace

double hashed_uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const auto h = splitmix(splitmix(splitmix(seed) ^ a) ^ (b * 0x632be59bd9b4e019ULL));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

double hashed_normal(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const double u1 = 1.0 - hashed_uniform(seed, a, 2 * b);  // (0, 1]
  const double u2 = hashed_uniform(seed, a, 2 * b + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

MockSimulation::MockSimulation(const MockParameters& p) : p_(p) {}

double MockSimulation::mean_velocity() const {
  const double v_inf = p_.terminal_velocity();
  return v_inf + (p_.initial_ratio - 1.0) * v_inf * std::exp(-time() / p_.relaxation_time);
}

void MockSimulation::advance(std::int64_t steps) {
  const double phi = std::exp(-p_.time_step / p_.noise_time);
  const double kick = std::sqrt(1.0 - phi * phi);
  for (std::int64_t i = 0; i < steps; ++i) {
    ++step_;
    noise_state_ = phi * noise_state_ + kick * hashed_normal(p_.seed, static_cast<std::uint64_t>(step_), 0);
    if (p_.sleep_microseconds > 0) std::this_thread::sleep_for(std::chrono::microseconds(p_.sleep_microseconds));
    if (step_ == p_.raise_signal_step) std::raise(SIGTERM);
  }
}

channel::Sample MockSimulation::sample() const {
  channel::Sample s;
  s.time = time();
  s.v_av = mean_velocity() + p_.noise * p_.terminal_velocity() * noise_state_;
  if (p_.nan_sample_step >= 0 && step_ >= p_.nan_sample_step) s.v_av = std::nan("");
  const double mass = p_.density * p_.length * p_.length;
  s.kinetic_energy = 0.5 * mass * 1.2 * s.v_av * s.v_av;
  s.potential_energy = -1.0;
  s.temperature = 0.0375 * (1.0 + 0.01 * noise_state_);
  if (p_.heating_time > 0) s.temperature *= 1.0 - 0.5 * std::exp(-time() / p_.heating_time);
  s.momentum_x = mass * s.v_av;
  s.momentum_y = 0.0;
  return s;
}

void MockSimulation::add_to_profile(channel::ProfileBins& bins) const {
  const double v = mean_velocity() + p_.noise * p_.terminal_velocity() * noise_state_;
  const double L = p_.length;
  for (std::int64_t i = 0; i < p_.particles; ++i) {
    const double y = (static_cast<double>(i) + 0.5) * L / static_cast<double>(p_.particles);
    const double vx = 6.0 * v * y * (L - y) / (L * L) +
                      p_.profile_noise * p_.terminal_velocity() *
                          hashed_normal(p_.seed + 1, static_cast<std::uint64_t>(step_), static_cast<std::uint64_t>(i));
    bins.add(y, vx, 0.0375);
  }
}

channel::ChannelConstants MockSimulation::constants() const {
  channel::ChannelConstants c;
  c.length = p_.length;
  c.body_force = p_.body_force;
  c.density = p_.density;
  c.fluid_mass = p_.density * p_.length * p_.length / static_cast<double>(p_.particles);
  c.sound_speed = 1.0;
  c.time_unit = 1.0;
  c.fluid_particles = p_.particles;
  c.discs = p_.discs;
  return c;
}

channel::Snapshot MockSimulation::snapshot() const {
  channel::Snapshot s;
  s.length = p_.length;
  const double L = p_.length;
  for (std::int64_t i = 0; i < p_.particles; ++i) {
    const double y = (static_cast<double>(i) + 0.5) * L / static_cast<double>(p_.particles);
    s.x.push_back(std::fmod(hashed_uniform(p_.seed, 7, static_cast<std::uint64_t>(i)) * L + time() * mean_velocity(), L));
    s.y.push_back(y);
    s.kind.push_back(0);
  }
  for (int w = 0; w < 20; ++w) {  // a row of wall particles on each side
    for (const double y : {-0.5, L + 0.5}) {
      s.x.push_back((w + 0.5) * L / 20);
      s.y.push_back(y);
      s.kind.push_back(1);
    }
  }
  for (std::int64_t d = 0; d < p_.discs; ++d) {
    s.disc_x.push_back((static_cast<double>(d) + 0.5) * L / static_cast<double>(p_.discs));
    s.disc_y.push_back(0.5 * L);
    s.disc_angle.push_back(0.01 * time() + static_cast<double>(d));
    s.disc_radius.push_back(0.05 * L);
    s.x.push_back(s.disc_x.back());
    s.y.push_back(s.disc_y.back());
    s.kind.push_back(2);
  }
  return s;
}

void MockSimulation::check_health() const {
  if (p_.blow_up_step >= 0 && step_ >= p_.blow_up_step) {
    throw Error("mock: v_av is not finite at step " + std::to_string(step_));
  }
}

void MockSimulation::write_checkpoint(h5::File& file, const std::string& group) const {
  if (p_.fail_checkpoint_step >= 0 && step_ >= p_.fail_checkpoint_step) {
    throw Error("mock: cannot write the checkpoint at step " + std::to_string(step_));
  }
  file.set_attribute(group, "step", step_);
  file.set_attribute(group, "noise_state", noise_state_);
}

void MockSimulation::read_checkpoint(const h5::File& file, const std::string& group) {
  step_ = file.attribute_int(group, "step");
  noise_state_ = file.attribute_double(group, "noise_state");
}

void MockSimulation::write_parameters(h5::File& file, const std::string& object) const {
  file.set_attribute(object, "viscosity", p_.viscosity);
  file.set_attribute(object, "relaxation_time", p_.relaxation_time);
  file.set_attribute(object, "noise", p_.noise);
  file.set_attribute(object, "concentration", 0.0);
}

void register_mock_method() {
  const auto read = [](yaml::Reader& scene, const channel::CommonOptions& options) {
    auto m = scene.child("mock");
    MockParameters p;
    p.seed = options.seed;
    p.viscosity = m.number("viscosity", p.viscosity, yaml::positive());
    p.density = m.number("density", p.density, yaml::positive());
    p.body_force = m.number("body_force", p.body_force, yaml::non_negative());
    p.length = m.number("length", p.length, yaml::positive());
    p.relaxation_time = m.number("relaxation_time", p.relaxation_time, yaml::positive());
    p.initial_ratio = m.number("initial_ratio", p.initial_ratio, yaml::positive());
    p.noise = m.number("noise", p.noise, yaml::non_negative());
    p.noise_time = m.number("noise_time", p.noise_time, yaml::positive());
    p.heating_time = m.number("heating_time", 0.0, yaml::non_negative());
    p.time_step = m.number("time_step", p.time_step, yaml::positive());
    p.particles = m.integer("particles", p.particles, 1, 10'000'000);
    p.discs = m.integer("discs", p.discs, 0, 1000);
    p.profile_noise = m.number("profile_noise", p.profile_noise, yaml::non_negative());
    p.blow_up_step = m.integer("blow_up_step", -1);
    p.nan_sample_step = m.integer("nan_sample_step", -1);
    p.fail_checkpoint_step = m.integer("fail_checkpoint_step", -1);
    p.raise_signal_step = m.integer("raise_signal_step", -1);
    p.sleep_microseconds = m.integer("sleep_microseconds", 0, 0, 1'000'000);
    m.finish();
    channel::MethodParameters out;
    out.value = std::make_shared<const MockParameters>(p);
    return out;
  };
  const auto build = [](const channel::MethodParameters& parameters, const channel::CommonOptions& options) {
    MockParameters p = *std::static_pointer_cast<const MockParameters>(parameters.value);
    p.seed = options.seed;
    return std::unique_ptr<channel::Simulation>(std::make_unique<MockSimulation>(p));
  };
  channel::register_method("mock", read, build);
}

}  // namespace suspension::testing
