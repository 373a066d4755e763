// The one-call mean-and-error entry point and the shared argument checks.
#include <suspension/analysis/estimate.hpp>

#include <cmath>
#include <string>

#include <suspension/analysis/autocorrelation.hpp>
#include <suspension/analysis/blocking.hpp>
#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {
namespace detail {

void check_series(std::span<const double> series, std::size_t min_length, const char* who) {
  if (series.size() < min_length)
    throw Error(std::string(who) + ": the series has " + std::to_string(series.size()) +
                " samples; at least " + std::to_string(min_length) + " are needed");
  for (std::size_t i = 0; i < series.size(); ++i)
    if (!std::isfinite(series[i]))
      throw Error(std::string(who) + ": sample " + std::to_string(i) + " is not finite (" +
                  std::to_string(series[i]) + ")");
}

void require(bool condition, const char* who, const std::string& what) {
  if (!condition) throw Error(std::string(who) + ": " + what);
}

MeanVariance mean_variance(std::span<const double> series) {
  MeanVariance result;
  if (series.empty()) return result;
  double sum = 0.0;
  for (double x : series) sum += x;
  result.mean = sum / static_cast<double>(series.size());
  if (series.size() < 2) return result;
  // Second pass about the mean, with the compensation term of the corrected two-pass
  // algorithm (Chan, Golub & LeVeque 1983) that removes the rounding error of the mean.
  double squares = 0.0, deviations = 0.0;
  for (double x : series) {
    const double d = x - result.mean;
    squares += d * d;
    deviations += d;
  }
  const double n = static_cast<double>(series.size());
  result.variance = (squares - deviations * deviations / n) / (n - 1.0);
  return result;
}

}  // namespace detail

MeanEstimate estimate_mean(std::span<const double> series, ErrorMethod method) {
  switch (method) {
    case ErrorMethod::blocking:
      return blocking_analysis(series).estimate;
    case ErrorMethod::autocorrelation:
      return autocorrelation_analysis(series).estimate;
  }
  throw Error("estimate_mean: unknown error method");
}

const char* to_string(ErrorMethod method) {
  switch (method) {
    case ErrorMethod::blocking:
      return "blocking";
    case ErrorMethod::autocorrelation:
      return "autocorrelation";
  }
  return "unknown";
}

ErrorMethod error_method_from_string(std::string_view name) {
  if (name == "blocking") return ErrorMethod::blocking;
  if (name == "autocorrelation") return ErrorMethod::autocorrelation;
  throw Error(std::string("error method '") + std::string(name) +
              "' is not known; allowed: blocking, autocorrelation");
}

}  // namespace suspension::analysis
