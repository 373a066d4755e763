// Estimates of a channel run (estimator.hpp). Eq. (5): mu_s = rho_s g L^2 / (12 v_av).
#include "estimator.hpp"

#include <suspension/analysis/blocking.hpp>
#include <suspension/analysis/estimate.hpp>
#include <suspension/analysis/steady_state.hpp>
#include <suspension/analysis/viscosity.hpp>

#include <suspension/core/error.hpp>

#include <cmath>
#include <span>

namespace suspension::channel {

namespace {
// Blocks of the profile needed before the per-bin errors come from the block means
// (blocking analysis of each bin's block-mean series); below it, the single-particle
// variance with the statistical inefficiency of v_av (bin_standard_error).
constexpr std::int64_t min_profile_blocks = 16;
}  // namespace

void apply_flux_mode_floor(Estimates& e, const ChannelConstants& constants) {
  e.correlation_time_estimate = e.correlation_time;
  e.error_scale = 1;
  if (!constants.flux_mode_floor) return;
  const auto f = analysis::flux_mode_correlation_floor(constants.density, constants.length, e.viscosity,
                                                       e.correlation_time);
  e.correlation_time_floor = f.floor;
  if (!(f.error_scale > 1)) return;
  const double estimate = e.correlation_time;
  // The effective samples T / (2 tau_int) fall as 1 / tau_int.
  e.error_scale = f.error_scale;
  e.correlation_time = f.time;
  e.v_av_stderr *= e.error_scale;
  e.viscosity_stderr *= e.error_scale;
  e.reynolds_stderr *= e.error_scale;
  e.effective_samples *= estimate / f.time;
}

Estimates estimate_from_series(const Series& series, const ChannelConstants& constants,
                               double sample_time) {
  Estimates e;
  e.density = constants.density;
  const std::size_t n = series.size();
  if (n < 16) return e;  // detect_steady_state needs 16 samples

  analysis::SteadyStateOptions options;
  options.sample_interval = sample_time;
  const auto steady = analysis::detect_steady_state(series.v_av, options);
  // The temperature relaxes too (viscous heating against the thermostat), and the
  // viscosity depends on it: the steady window starts when both v_av and T are steady.
  std::size_t start = steady.start_index;
  bool reliable = steady.reliable;
  e.steady_start_time_v_av = series.time[steady.start_index];
  try {
    const auto heat = analysis::detect_steady_state(series.temperature, options);
    e.steady_start_time_temperature = series.time[heat.start_index];
    if (heat.start_index > start) {
      start = heat.start_index;
      reliable = heat.reliable;
    }
  } catch (const Error&) {
    // A constant temperature series (a method without heating) has no transient.
  }
  e.steady = reliable;
  e.steady_start_sample = static_cast<std::int64_t>(start);
  e.steady_start_time = series.time[start];
  e.steady_start_wall = series.wall_time[start];
  e.steady_samples = static_cast<std::int64_t>(n - start);
  e.relaxation_time = steady.relaxation_time;
  e.relaxation_fit_valid = steady.relaxation_fit_valid;
  if (n - start < 2) return e;

  const std::span<const double> v(series.v_av.data() + start, n - start);
  const auto velocity = analysis::estimate_mean(v, analysis::ErrorMethod::blocking);
  e.error_reliable = velocity.reliable;
  e.v_av = velocity.mean;
  e.v_av_stderr = velocity.standard_error;
  e.correlation_time = velocity.tau_int * sample_time;
  e.effective_samples = velocity.effective_samples;

  const std::span<const double> t(series.temperature.data() + start, n - start);
  const auto temperature = analysis::estimate_mean(t, analysis::ErrorMethod::blocking);
  e.temperature = temperature.mean;
  e.temperature_stderr = temperature.standard_error;

  // Eq. (5) needs a flow along +x; a run that has not started to flow (or a broken one)
  // has no viscosity, and says so by NaN rather than by an exception.
  if (velocity.mean > 0 && constants.density > 0 && constants.body_force > 0 && constants.length > 0) {
    const auto mu = analysis::viscosity_from_mean_velocity(constants.density, constants.body_force,
                                                           constants.length, velocity);
    e.viscosity = mu.value;
    e.viscosity_stderr = mu.standard_error;
    // Re = rho_s v_av L / mu_s = 12 v_av^2 / (g L) with mu_s from eq. (5): its relative
    // error is twice that of v_av.
    e.reynolds = constants.density * velocity.mean * constants.length / mu.value;
    e.reynolds_stderr = 2 * e.reynolds * velocity.standard_error / velocity.mean;
  }
  apply_flux_mode_floor(e, constants);
  return e;
}

ProfileEstimate estimate_from_profile(Estimates& estimates, const ProfileAccumulator& profile,
                                      const ChannelConstants& constants, double margin,
                                      double statistical_inefficiency) {
  ProfileEstimate out;
  const auto first = estimates.steady_start_sample < 0 ? std::int64_t{0} : estimates.steady_start_sample;
  out.profile = profile.steady(first);
  auto& p = out.profile;
  const auto bins = static_cast<std::size_t>(profile.bins());
  out.used.assign(bins, 0);

  // Per-bin standard errors of vx and temperature.
  if (p.blocks >= min_profile_blocks) {
    std::vector<double> column(static_cast<std::size_t>(p.blocks));
    for (std::size_t i = 0; i < bins; ++i) {
      bool finite = true;
      for (std::size_t b = 0; b < column.size(); ++b) {
        column[b] = p.block_vx[b * bins + i];
        finite = finite && std::isfinite(column[b]);
      }
      if (finite) p.vx_stderr[i] = analysis::estimate_mean(column).standard_error;
      finite = true;
      for (std::size_t b = 0; b < column.size(); ++b) {
        column[b] = p.block_temperature[b * bins + i];
        finite = finite && std::isfinite(column[b]);
      }
      if (finite) p.temperature_stderr[i] = analysis::estimate_mean(column).standard_error;
    }
  } else if (statistical_inefficiency > 0) {
    for (std::size_t i = 0; i < bins; ++i) {
      if (p.particle_samples[i] > 1 && std::isfinite(p.vx_variance[i])) {
        p.vx_stderr[i] = analysis::bin_standard_error(p.vx_variance[i], p.particle_samples[i],
                                                      statistical_inefficiency);
      }
    }
  }

  std::vector<double> y, vx, err;
  const double low = margin * constants.length, high = (1 - margin) * constants.length;
  for (std::size_t i = 0; i < bins; ++i) {
    if (p.y[i] < low || p.y[i] > high) continue;
    if (!std::isfinite(p.vx[i]) || !(p.vx_stderr[i] > 0)) continue;
    out.used[i] = 1;
    y.push_back(p.y[i]);
    vx.push_back(p.vx[i]);
    err.push_back(p.vx_stderr[i]);
  }
  if (y.size() >= 4 && constants.density > 0 && constants.body_force > 0) {
    out.fit = analysis::fit_quadratic_profile(y, vx, err, constants.density, constants.body_force);
    // A profile curved the wrong way (no flow yet, or noise only) has no viscosity.
    if (out.fit->coefficients[2] < 0) {
      estimates.viscosity_profile = out.fit->viscosity.value;
      estimates.viscosity_profile_stderr = out.fit->viscosity_stderr_scaled;
      // The slip length needs the profile to rise from both walls (its maximum inside the
      // channel); a noisy early profile whose vertex lies at or beyond a wall has none.
      if (out.fit->derivative(0.0) > 0 && out.fit->derivative(constants.length) < 0) {
        const auto slip = analysis::mean_slip_length(*out.fit, 0.0, constants.length);
        estimates.slip_length = slip.value;
        estimates.slip_length_stderr = slip.standard_error * std::max(1.0, std::sqrt(out.fit->reduced_chi_squared));
      }
    }
    estimates.profile_fit_chi2 = out.fit->reduced_chi_squared;
  }
  return out;
}

}  // namespace suspension::channel
