// Internal: argument checks shared by the estimators (the messages name the function).
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace suspension::analysis::detail {

// Throws suspension::Error unless the series has >= min_length samples, all finite.
void check_series(std::span<const double> series, std::size_t min_length, const char* who);

// Throws suspension::Error unless condition holds; message "who: what".
void require(bool condition, const char* who, const std::string& what);

// Mean and sample variance (1/(n-1); 0 for n = 1), two-pass.
struct MeanVariance {
  double mean = 0.0;
  double variance = 0.0;
};
MeanVariance mean_variance(std::span<const double> series);

}  // namespace suspension::analysis::detail
