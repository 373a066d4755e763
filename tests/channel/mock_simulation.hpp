// A deterministic fake channel::Simulation for the driver tests: no particles are
// integrated, but every output the driver reads behaves like a channel with a known
// viscosity mu: v_av relaxes as
//     v(t) = v_inf + (v_0 - v_inf) exp(-t / tau),   v_inf = rho g L^2 / (12 mu)   (eq. 5)
// plus AR(1) noise of relative amplitude `noise` and correlation time `noise_time`; the
// profile is the Poiseuille parabola with mean v(t) plus independent per-particle noise.
// Random numbers are a hash of (seed, step, index), so the only dynamic state is (step,
// AR(1) value): checkpoints are exact by construction. Options let a test make it blow up,
// fail a checkpoint, raise a signal, or go slowly (sleep per step).
//
// Scene keys, under `mock:` (all optional): viscosity, density, body_force, length,
// relaxation_time, initial_ratio (v_0 / v_inf), noise, noise_time, time_step, particles,
// discs, heating_time, profile_noise, blow_up_step, nan_sample_step (v_av NaN, health check silent), fail_checkpoint_step, raise_signal_step,
// sleep_microseconds.
#pragma once

#include <suspension/engine/simulation.hpp>

namespace suspension::testing {

struct MockParameters {
  double viscosity = 0.2, density = 1.0, body_force = 2e-3, length = 10.0;
  double relaxation_time = 20.0, initial_ratio = 2.0, noise = 0.02, noise_time = 2.0;
  double time_step = 0.1;
  double heating_time = 0;  // > 0: T rises as T0 (1 - exp(-t / heating_time) / 2)
  std::int64_t particles = 400, discs = 0;
  double profile_noise = 0.05;  // per-particle vx noise relative to v_inf
  std::int64_t blow_up_step = -1, nan_sample_step = -1, fail_checkpoint_step = -1, raise_signal_step = -1;
  std::int64_t sleep_microseconds = 0;
  std::uint64_t seed = 1;
  double terminal_velocity() const { return density * body_force * length * length / (12 * viscosity); }
};

class MockSimulation : public channel::Simulation {
 public:
  explicit MockSimulation(const MockParameters& p);
  std::string method() const override { return "mock"; }
  void advance(std::int64_t steps) override;
  std::int64_t step_count() const override { return step_; }
  double time() const override { return static_cast<double>(step_) * p_.time_step; }
  double time_step() const override { return p_.time_step; }
  channel::Sample sample() const override;
  void add_to_profile(channel::ProfileBins& bins) const override;
  channel::ChannelConstants constants() const override;
  channel::Snapshot snapshot() const override;
  void check_health() const override;
  void write_checkpoint(h5::File& file, const std::string& group) const override;
  void read_checkpoint(const h5::File& file, const std::string& group) override;
  void write_parameters(h5::File& file, const std::string& object) const override;

  double mean_velocity() const;  // v(t) without noise

 private:
  MockParameters p_;
  std::int64_t step_ = 0;
  double noise_state_ = 0;  // AR(1), unit variance
};

// Register the mock as method "mock" (idempotent).
void register_mock_method();

// A uniform number in [0, 1) and a standard normal from (seed, a, b), reproducible.
double hashed_uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b);
double hashed_normal(std::uint64_t seed, std::uint64_t a, std::uint64_t b);

}  // namespace suspension::testing
