// FFT autocovariance and Sokal's automatic windowing (autocorrelation.hpp).
#include <suspension/analysis/autocorrelation.hpp>

#include <algorithm>
#include <cmath>

#include <suspension/core/error.hpp>

#include "checks.hpp"
#include "fft.hpp"

namespace suspension::analysis {

std::vector<double> autocovariance(std::span<const double> series, std::size_t max_lag) {
  detail::check_series(series, 1, "autocovariance");
  const std::size_t n = series.size();
  max_lag = std::min(max_lag, n - 1);
  const double mean = detail::mean_variance(series).mean;
  std::vector<double> centred(n);
  for (std::size_t i = 0; i < n; ++i) centred[i] = series[i] - mean;
  std::vector<double> c = detail::lagged_products(centred, max_lag);
  for (double& v : c) v /= static_cast<double>(n);
  return c;
}

std::vector<double> autocorrelation(std::span<const double> series, std::size_t max_lag) {
  std::vector<double> c = autocovariance(series, max_lag);
  const double c0 = c[0];
  if (c0 > 0.0) {
    for (double& v : c) v /= c0;
  } else {
    std::fill(c.begin(), c.end(), 0.0);
    c[0] = 1.0;
  }
  return c;
}

AutocorrelationResult autocorrelation_analysis(std::span<const double> series,
                                               const AutocorrelationOptions& options) {
  detail::check_series(series, 2, "autocorrelation_analysis");
  detail::require(options.window_factor > 0.0, "autocorrelation_analysis",
                  "window_factor must be > 0, got " + std::to_string(options.window_factor));
  const std::size_t n = series.size();
  const double nd = static_cast<double>(n);
  const detail::MeanVariance moments = detail::mean_variance(series);
  const std::vector<double> rho = autocorrelation(series, n - 1);

  // Smallest window M >= 1 with M >= c tau_int(M); the sum beyond n/2 lags is pure noise,
  // so the search stops there and flags the result.
  const std::size_t max_window = std::max<std::size_t>(1, n / 2);
  double tau = 0.5;
  std::size_t window = 0;
  bool window_found = false;
  for (std::size_t m = 1; m <= max_window && m < n; ++m) {
    tau += rho[m];
    window = m;
    if (static_cast<double>(m) >= options.window_factor * tau) {
      window_found = true;
      break;
    }
  }
  // A strongly anticorrelated or very short series can give tau < 1/2 or even <= 0; the
  // variance of the mean cannot be negative, so tau is floored at a small positive value.
  const double tau_floor = 1.0 / (2.0 * nd);
  tau = std::max(tau, tau_floor);

  AutocorrelationResult result;
  result.window = window;
  result.tau_int_uncertainty = tau * std::sqrt(2.0 * (2.0 * static_cast<double>(window) + 1.0) / nd);
  result.autocorrelation.assign(rho.begin(), rho.begin() + static_cast<std::ptrdiff_t>(window) + 1);

  MeanEstimate& e = result.estimate;
  e.mean = moments.mean;
  e.variance = moments.variance;
  e.samples = n;
  e.tau_int = tau;
  e.effective_samples = nd / (2.0 * tau);
  e.standard_error = std::sqrt(2.0 * tau * moments.variance / nd);
  // se ~ sqrt(tau): relative error half that of tau.
  e.standard_error_uncertainty = 0.5 * e.standard_error * result.tau_int_uncertainty / tau;
  e.reliable = window_found && nd >= options.min_length_in_tau * tau;
  return result;
}

}  // namespace suspension::analysis
