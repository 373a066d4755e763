// Steady-state detection on synthetic relaxations: x(t) = x_inf + A exp(-t/tau) + AR(1)
// noise, the shape of v_av(t) after the start from the pure-fluid Poiseuille profile.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <suspension/analysis/blocking.hpp>
#include <suspension/analysis/steady_state.hpp>
#include <suspension/core/error.hpp>

#include "synthetic.hpp"

namespace sa = suspension::analysis;
namespace st = suspension::analysis::testing;

namespace {

struct Relaxation {
  std::size_t n;
  double tau;        // relaxation time [samples]
  double amplitude;  // A in units of the noise sigma
  double phi;        // AR(1) coefficient of the noise
};

constexpr double noise_sigma = 0.1;
constexpr double steady_value = 1.0;

std::vector<double> relaxation_series(const Relaxation& c, std::mt19937_64& rng) {
  std::vector<double> x = st::ar1_series(c.n, c.phi, noise_sigma, rng, steady_value);
  for (std::size_t i = 0; i < c.n; ++i)
    x[i] += c.amplitude * noise_sigma * std::exp(-static_cast<double>(i) / c.tau);
  return x;
}

// Exact bias of the mean of x[s:) from the transient.
double transient_bias(const Relaxation& c, std::size_t s) {
  double sum = 0.0;
  for (std::size_t i = s; i < c.n; ++i)
    sum += c.amplitude * noise_sigma * std::exp(-static_cast<double>(i) / c.tau);
  return sum / static_cast<double>(c.n - s);
}

}  // namespace

class SteadyState
    : public ::testing::TestWithParam<std::tuple<sa::SteadyStateMethod, Relaxation>> {};

// Over 20 realizations per case: the detected start lies after the transient in the sense
// that matters, the remaining bias of the mean is below its standard error (allowed to
// fail in at most 2 of 20: the guard's target is a quarter of an error, this checks a
// whole one); the steady mean covers the true value at 2 sigma in >= 16 of 20 (at the
// nominal 95.4%, P(<= 15 of 20) = 0.3%); the fitted relaxation time is within 3 of its
// reported errors of the true one in >= 18 of 20, with an rms pull near 1, and, for
// transients well above the noise
// (A = 30 sigma), within 10% in all but one.
TEST_P(SteadyState, StartsAfterTheTransient) {
  const auto [method, c] = GetParam();
  std::mt19937_64 rng(31 + c.n + static_cast<std::size_t>(c.amplitude));
  sa::SteadyStateOptions options;
  options.method = method;
  options.sample_interval = 0.5;  // times in the result are in these units
  int unbiased = 0, covered = 0, fitted = 0, pulls = 0;
  double pull_squares = 0.0;
  double start_sum = 0.0;
  const int trials = 20;
  for (int t = 0; t < trials; ++t) {
    const std::vector<double> x = relaxation_series(c, rng);
    const sa::SteadyStateResult r = sa::detect_steady_state(x, options);
    const sa::MeanEstimate e =
        sa::blocking_analysis(std::span<const double>(x).subspan(r.start_index)).estimate;
    if (transient_bias(c, r.start_index) < e.standard_error) ++unbiased;
    if (std::abs(e.mean - steady_value) < 2.0 * e.standard_error) ++covered;
    EXPECT_TRUE(r.relaxation_fit_valid);
    EXPECT_TRUE(r.reliable);
    EXPECT_DOUBLE_EQ(r.start_time, 0.5 * static_cast<double>(r.start_index));
    EXPECT_GE(r.start_index, r.detected_start_index);
    const double true_tau = c.tau * options.sample_interval;
    if (std::abs(r.relaxation_time / true_tau - 1.0) < 0.1) ++fitted;
    if (std::abs(r.relaxation_time - true_tau) < 3.0 * r.relaxation_time_stderr) ++pulls;
    pull_squares += std::pow((r.relaxation_time - true_tau) / r.relaxation_time_stderr, 2);
    start_sum += static_cast<double>(r.start_index);
  }
  std::printf("[ steady ] %s n=%zu A=%.0f sigma: start %.2f tau (mean), unbiased %d/%d, "
              "2-sigma coverage %d/%d, tau fit within 10%% %d/%d, within 3 se %d/%d (rms pull %.2f)\n",
              sa::to_string(method), c.n, c.amplitude, start_sum / trials / c.tau, unbiased,
              trials, covered, trials, fitted, trials, pulls, trials, std::sqrt(pull_squares / trials));
  EXPECT_GE(unbiased, trials - 2);
  EXPECT_GE(covered, 16);
  EXPECT_GE(pulls, trials - 2);
  // The reported error of tau is calibrated: rms pull 1 (20 draws: sd of the rms ~0.16).
  EXPECT_NEAR(std::sqrt(pull_squares / trials), 1.0, 0.5);
  if (c.amplitude >= 30.0) {
    EXPECT_GE(fitted, trials - 1);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Relaxations, SteadyState,
    ::testing::Combine(::testing::Values(sa::SteadyStateMethod::max_effective_samples,
                                         sa::SteadyStateMethod::mser),
                       ::testing::Values(Relaxation{20000, 1000.0, 3.0, 0.9},
                                         Relaxation{20000, 1000.0, 30.0, 0.9},
                                         Relaxation{100000, 5000.0, 30.0, 0.5})));

TEST(SteadyStateStationary, KeepsAlmostEverything) {
  // No transient: the discarded part is small, the fit reports no transient.
  std::mt19937_64 rng(41);
  for (auto method : {sa::SteadyStateMethod::max_effective_samples, sa::SteadyStateMethod::mser}) {
    sa::SteadyStateOptions options;
    options.method = method;
    int invalid_fits = 0;
    double discarded = 0.0;
    const int trials = 20;
    for (int t = 0; t < trials; ++t) {
      const std::vector<double> x = st::ar1_series(20000, 0.9, 1.0, rng);
      const sa::SteadyStateResult r = sa::detect_steady_state(x, options);
      discarded += static_cast<double>(r.start_index) / 20000.0;
      if (!r.relaxation_fit_valid) ++invalid_fits;
    }
    std::printf("[ steady ] stationary, %s: mean discarded fraction %.3f, no transient in %d/%d\n",
                sa::to_string(method), discarded / trials, invalid_fits, trials);
    // On average less than 10% thrown away (the search bound is 50%).
    EXPECT_LT(discarded / trials, 0.10);
    EXPECT_GE(invalid_fits, trials - 2);
  }
}

TEST(SteadyStateNotReached, IsFlagged) {
  // tau = n: the series relaxes throughout; the start hits the 50% bound, not reliable.
  std::mt19937_64 rng(42);
  const Relaxation c{20000, 20000.0, 300.0, 0.5};
  const sa::SteadyStateResult r = sa::detect_steady_state(relaxation_series(c, rng));
  EXPECT_FALSE(r.reliable);
  EXPECT_EQ(r.start_index, 10000u);
}

TEST(SteadyStateOptions, GridAndBadInput) {
  std::mt19937_64 rng(43);
  const std::vector<double> x = relaxation_series(Relaxation{4000, 200.0, 30.0, 0.5}, rng);
  const sa::SteadyStateResult r = sa::detect_steady_state(x);
  ASSERT_EQ(r.candidate_start.size(), r.candidate_objective.size());
  EXPECT_LE(r.candidate_start.size(), 100u);
  EXPECT_EQ(r.candidate_start.front(), 0.0);
  EXPECT_LE(r.candidate_start.back(), 2000.0);
  EXPECT_THROW(sa::detect_steady_state(std::vector<double>(10, 1.0)), suspension::Error);
  sa::SteadyStateOptions bad;
  bad.max_discard_fraction = 1.0;
  EXPECT_THROW(sa::detect_steady_state(x, bad), suspension::Error);
  bad = {};
  bad.sample_interval = 0.0;
  EXPECT_THROW(sa::detect_steady_state(x, bad), suspension::Error);
  EXPECT_EQ(sa::steady_state_method_from_string("mser"), sa::SteadyStateMethod::mser);
  EXPECT_THROW(sa::steady_state_method_from_string("none"), suspension::Error);
}
