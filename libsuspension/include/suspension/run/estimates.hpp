// What a channel run measures (issue 3, "What a run produces"): eq. (5) after automatic
// steady-state detection, with an autocorrelation-aware standard error; the second,
// independent estimate from the curvature of the steady profile; density, temperature and
// the Reynolds number. Units: the paper's model units (m = 0.09, a = 0.3, f = 0.3 at
// N0 = 4e4), written "model" in the result file; 2D dynamic viscosity has units mass/time.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace suspension::channel {

struct Estimates {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  bool steady = false;               // steady state detected in the v_av series (reliably:
                                     // the start lies inside the searched first half)
  bool error_reliable = false;       // the blocking plateau has enough blocks (>= 16)
  double steady_start_time = nan;    // simulation time at which the steady window starts:
                                     // the later of the starts detected in v_av and in T
  double steady_start_time_v_av = nan, steady_start_time_temperature = nan;
  double steady_start_wall = nan;    // wall seconds of computing up to that time
  std::int64_t steady_start_sample = -1;
  std::int64_t steady_samples = 0;   // samples in the steady window
  double relaxation_time = nan;      // tau of the fit v_av = v_inf + A exp(-t/tau) (model time)
  bool relaxation_fit_valid = false; // tau inside the searched range and A above the noise
  double correlation_time = nan;     // integrated autocorrelation time of v_av (model time):
                                     // max(blocking estimate, flux-mode floor)
  double correlation_time_estimate = nan;  // the blocking estimate alone (model time)
  double correlation_time_floor = nan;     // rho_s L^2 / (12 mu_s) (model time; NaN: no floor)
  double error_scale = 1;            // sqrt(floor / estimate) where the floor set the errors, else 1
  double effective_samples = nan;    // steady_samples / statistical inefficiency
  double v_av = nan, v_av_stderr = nan;             // mean over the steady window
  double density = nan;                             // rho_s, eq. (5)
  double viscosity = nan, viscosity_stderr = nan;   // eq. (5): rho_s g L^2 / (12 v_av)
  double viscosity_profile = nan, viscosity_profile_stderr = nan;  // -rho_s g / v_x''
  double slip_length = nan, slip_length_stderr = nan;  // Navier b of the fitted parabola, mean of the walls (model length)
  double temperature = nan, temperature_stderr = nan;  // mean T of §3 over the window
  double reynolds = nan, reynolds_stderr = nan;      // rho_s v_av L / mu_s
  double profile_fit_chi2 = nan;                      // chi^2 per degree of freedom of the parabola

  double relative_error() const {
    return steady && viscosity > 0 ? viscosity_stderr / viscosity : nan;
  }
};

}  // namespace suspension::channel
