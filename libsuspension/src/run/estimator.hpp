// From the sampled series and profile to the run's estimates (estimates.hpp), through
// suspension::analysis: steady-state detection (Chodera's maximum of effective samples),
// the blocking error of v_av over the steady window, eq. (5) with the delta method, and
// the curvature fit of the steady profile.
#pragma once

#include <suspension/analysis/profile_fit.hpp>
#include <suspension/run/estimates.hpp>
#include <suspension/engine/simulation.hpp>

#include <optional>

#include "profile_accumulator.hpp"
#include "series.hpp"

namespace suspension::channel {

// The flux-mode floor of tau_int (ChannelConstants::flux_mode_floor): where the blocking
// estimate of v_av's correlation time lies below rho_s L^2 / (12 mu_s), the floor replaces
// it and the errors of v_av, mu_s and Re grow by sqrt(floor / estimate); the estimate is
// kept in correlation_time_estimate. Called by estimate_from_series.
void apply_flux_mode_floor(Estimates& e, const ChannelConstants& constants);

// The series part: steady window, v_av, eq. (5), temperature, Reynolds number.
// `sample_time`: simulation time between samples. Fewer than 16 samples: not steady.
Estimates estimate_from_series(const Series& series, const ChannelConstants& constants,
                               double sample_time);

struct ProfileEstimate {
  SteadyProfile profile;
  std::vector<char> used;  // bins that entered the fit (1) or not (0: margin, empty, no error)
  std::optional<analysis::QuadraticProfileFit> fit;
};

// The profile part for the steady window of `estimates` (fills viscosity_profile and its
// error, profile_fit_chi2). Bins whose centre lies within `margin` * L of a wall are left
// out of the fit (the layered fluid next to the wall rows is not the bulk).
ProfileEstimate estimate_from_profile(Estimates& estimates, const ProfileAccumulator& profile,
                                      const ChannelConstants& constants, double margin,
                                      double statistical_inefficiency);

}  // namespace suspension::channel
