// Integrated autocorrelation time with Sokal's automatic windowing.
//
// A. D. Sokal, "Monte Carlo methods in statistical mechanics: foundations and new
// algorithms", in Functional Integration (Cargese 1996), Plenum 1997, §3:
//     tau_int(M) = 1/2 + sum_{t=1}^{M} rho(t),
// with the window M the smallest integer with M >= c tau_int(M) (c = 5 by default;
// Sokal recommends 4..10).  The variance of the estimate (Madras & Sokal 1988, eq. 2.23)
//     var(tau_int) ~ 2 (2M + 1) / n * tau_int^2,
// so the relative error of the standard error of the mean is half that of tau_int.
// The autocovariance is computed with a zero-padded FFT, O(n log n).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <suspension/analysis/estimate.hpp>

namespace suspension::analysis {

// Autocovariance C(t) = (1/n) sum_{i=0}^{n-1-t} (x_i - xbar)(x_{i+t} - xbar) for
// t = 0..max_lag (max_lag clipped to n - 1).  Throws suspension::Error for n < 1.
std::vector<double> autocovariance(std::span<const double> series, std::size_t max_lag);

// C(t) / C(0) for t = 0..max_lag (all zero but rho(0) = 1 for a constant series).
std::vector<double> autocorrelation(std::span<const double> series, std::size_t max_lag);

struct AutocorrelationOptions {
  double window_factor = 5.0;  // c in M >= c tau_int(M), > 0
  // The estimate is flagged unreliable when n < min_length_in_tau * tau_int
  // (Sokal: the windowed estimator is trustworthy for n >~ 1000 tau; emcee uses 50).
  double min_length_in_tau = 50.0;
};

struct AutocorrelationResult {
  MeanEstimate estimate;
  std::size_t window = 0;             // M
  double tau_int_uncertainty = 0.0;   // one sigma, samples
  std::vector<double> autocorrelation;  // rho(0..M)
};

// Sokal's estimator on a series (n >= 2, finite).  Throws suspension::Error otherwise.
AutocorrelationResult autocorrelation_analysis(std::span<const double> series,
                                               const AutocorrelationOptions& options = {});

}  // namespace suspension::analysis
