// The error of the mean of a correlated time series: the result type shared by the
// estimators (blocking.hpp, autocorrelation.hpp) and a one-call entry point.
//
// For a stationary series x_1..x_n with variance sigma^2 and normalised autocorrelation
// rho(t), the variance of the sample mean is (Sokal 1997, eq. 3.11 for large n)
//     var(xbar) = 2 tau_int sigma^2 / n,   tau_int = 1/2 + sum_{t>=1} rho(t),
// so that white noise has tau_int = 1/2, the statistical inefficiency is g = 2 tau_int
// and the effective number of independent samples is n_eff = n / g.
// Every estimator here reports all of these, with tau_int measured in samples.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace suspension::analysis {

struct MeanEstimate {
  double mean = 0.0;                        // sample mean
  double standard_error = 0.0;              // estimated sqrt(var(xbar)), autocorrelation-aware
  double standard_error_uncertainty = 0.0;  // one-sigma statistical uncertainty of standard_error
  double effective_samples = 0.0;           // n_eff = n / (2 tau_int)
  double tau_int = 0.5;                     // integrated autocorrelation time [samples]
  double variance = 0.0;                    // sample variance of x, 1/(n-1) normalisation
  std::size_t samples = 0;                  // n
  // false when the estimator could not converge on the data it was given (no blocking
  // plateau with enough blocks, or no self-consistent Sokal window, or n < 50 tau_int):
  // the numbers are then a lower bound on the error, typically; the series is too short.
  bool reliable = false;
};

enum class ErrorMethod {
  blocking,         // Flyvbjerg & Petersen 1989 with Jonsson's 2018 automatic plateau
  autocorrelation,  // Sokal 1997 automatic windowing of the integrated autocorrelation
};

// The mean and its autocorrelation-aware error by the chosen method.
// Throws suspension::Error for n < 2 or non-finite samples.
MeanEstimate estimate_mean(std::span<const double> series,
                           ErrorMethod method = ErrorMethod::blocking);

// "blocking" / "autocorrelation" and back (for scenes and output attributes);
// the parser throws suspension::Error naming the allowed values.
const char* to_string(ErrorMethod method);
ErrorMethod error_method_from_string(std::string_view name);

}  // namespace suspension::analysis
