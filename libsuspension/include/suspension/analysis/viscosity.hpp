// Eq. (5) of Kuzkin, Krivtsov & Linkov (arXiv:1310.2720): in a channel of width L
// driven by a body force g per unit mass, the steady Poiseuille flow has the mean
// velocity v_av = rho_s g L^2 / (12 mu_s), hence
//     mu_s = rho_s g L^2 / (12 v_av),   rho_s = (m N_f + m_p N_p) / L^2.
// (In the paper's units: 2D, mass per area, viscosity per unit depth.)
//
// Errors: the delta method, se(mu) = mu * se(v) / v.  The estimator 1/vbar of 1/v is
// biased: to second order E[1/vbar] = (1/v)(1 + (se/v)^2), so mu is overestimated by
// bias = mu (se/v)^2.  Reported, not subtracted: it is 1e-4 of mu at a 1% error.
// The same holds for any ratio of means, such as the relative viscosity.
#pragma once

#include <cstddef>
#include <limits>

#include <suspension/analysis/estimate.hpp>

namespace suspension::analysis {

struct ValueWithError {
  double value = 0.0;
  double standard_error = 0.0;  // one sigma, delta method
  double bias = 0.0;            // second-order estimate of E[estimator] - true value
};

// rho_s of eq. (5): (m N_f + m_p N_p) / L^2 (mass per area).
double mixture_density(double fluid_mass, std::size_t fluid_particles, double proppant_mass,
                       std::size_t proppant_particles, double width);

// Eq. (5) from v_av and its standard error (all in one consistent unit system; v_av > 0,
// density > 0, body_force > 0, width > 0, velocity_stderr >= 0; throws suspension::Error
// otherwise).
ValueWithError viscosity_from_mean_velocity(double density, double body_force, double width,
                                            double mean_velocity, double velocity_stderr);
ValueWithError viscosity_from_mean_velocity(double density, double body_force, double width,
                                            const MeanEstimate& mean_velocity);

// a / b for independent estimates: value a/b, se = |a/b| sqrt((se_a/a)^2 + (se_b/b)^2),
// bias = (a/b) (bias_a/a - bias_b/b + (se_b/b)^2).  b != 0.
ValueWithError ratio(const ValueWithError& numerator, const ValueWithError& denominator);

// mu_s / mu_0 from two independent runs (the suspension and the pure fluid at the same
// resolution): ratio(suspension, fluid).  With rho_s g renormalised as in the paper this
// is v_av(0) / v_av(c).
ValueWithError relative_viscosity(const ValueWithError& suspension, const ValueWithError& fluid);

// The floor of the integrated autocorrelation time of v_av in a channel between no-slip
// walls (src/run/README.md, "The error of v_av"): the flux mode decays no faster than
// rho_s L^2 / (12 mu_s), so a shorter blocking estimate is replaced by it and the errors of
// the mean grow as sqrt(tau_int) (stderr^2 = 2 tau_int var / T). One function for the run's
// own analysis (channel::apply_flux_mode_floor) and the campaign's reading of result files
// that predate it (campaign::apply_hydrodynamic_floor).
struct CorrelationFloor {
  double floor = std::numeric_limits<double>::quiet_NaN();  // rho_s L^2 / (12 mu_s); NaN: not computable
  double time = std::numeric_limits<double>::quiet_NaN();   // the tau_int to use: max(estimate, floor)
  double error_scale = 1;  // sqrt(floor / estimate) where the floor is used, else 1
};
// density rho_s, width L, viscosity mu_s and the blocking estimate, all in one unit system.
// Without a computable floor (a non-finite or non-positive input), or without a finite
// positive estimate (no error to scale; such a run's error is not reliable), the estimate
// stays: time = estimate, error_scale = 1.
CorrelationFloor flux_mode_correlation_floor(double density, double width, double viscosity, double estimate);

}  // namespace suspension::analysis
