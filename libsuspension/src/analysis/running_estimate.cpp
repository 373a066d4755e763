// Online accumulators for the run driver (running_estimate.hpp).
#include <suspension/analysis/running_estimate.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {

// --- LogBlockingAccumulator --------------------------------------------------------

void LogBlockingAccumulator::add_to_level(std::size_t k, double y) {
  // Iterative, not recursive: a completed pair moves one level up.
  for (;;) {
    if (k == levels_.size()) levels_.emplace_back();
    Level& level = levels_[k];
    if (level.blocks == 0) level.first = y;
    if (level.blocks > 0) level.sum_neighbour_products += level.last * y;
    level.last = y;
    level.sum += y;
    level.sum_squares += y * y;
    ++level.blocks;
    if (!level.has_pending) {
      level.has_pending = true;
      level.pending = y;
      return;
    }
    level.has_pending = false;
    y = 0.5 * (level.pending + y);
    ++k;
  }
}

void LogBlockingAccumulator::add(double x) {
  if (!std::isfinite(x))
    throw Error("LogBlockingAccumulator: sample " + std::to_string(count_) + " is not finite");
  if (count_ == 0) shift_ = x;
  ++count_;
  add_to_level(0, x - shift_);
}

double LogBlockingAccumulator::mean() const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return shift_ + levels_[0].sum / static_cast<double>(count_);
}

BlockingResult LogBlockingAccumulator::result(const BlockingOptions& options) const {
  detail::require(count_ >= 2, "LogBlockingAccumulator", "need at least 2 samples");
  std::vector<BlockingLevel> out;
  std::size_t block_size = 1;
  for (const Level& level : levels_) {
    if (level.blocks < 2) break;
    const double n = static_cast<double>(level.blocks);
    const double mean = level.sum / n;
    BlockingLevel b;
    b.block_size = block_size;
    b.blocks = level.blocks;
    b.variance = std::max(0.0, level.sum_squares / n - mean * mean);
    // sum_{i<n-1} (y_i - m)(y_{i+1} - m) = P - m (S - last) - m (S - first) + (n-1) m^2.
    b.lag1_autocovariance = (level.sum_neighbour_products - mean * (level.sum - level.last) -
                             mean * (level.sum - level.first) + (n - 1.0) * mean * mean) /
                            n;
    b.standard_error = std::sqrt(b.variance / (n - 1.0));
    b.standard_error_uncertainty = b.standard_error / std::sqrt(2.0 * (n - 1.0));
    out.push_back(b);
    block_size *= 2;
  }
  const Level& raw = levels_[0];
  const double n = static_cast<double>(count_);
  const double shifted_mean = raw.sum / n;
  const double variance = std::max(0.0, (raw.sum_squares - n * shifted_mean * shifted_mean) / (n - 1.0));
  return blocking_from_levels(std::move(out), mean(), variance, count_, options);
}

// --- RunningSeries -------------------------------------------------------------------

RunningSeries::RunningSeries(RunningOptions options) : options_(options) {
  detail::require(options_.recompute_interval >= 1, "RunningSeries",
                  "recompute_interval must be >= 1");
  detail::require(options_.recompute_growth >= 0.0, "RunningSeries",
                  "recompute_growth must be >= 0");
}

void RunningSeries::add(double x) {
  if (!std::isfinite(x))
    throw Error("RunningSeries: sample " + std::to_string(series_.size()) + " is not finite (" +
                std::to_string(x) + ")");
  series_.push_back(x);
  mean_ += (x - mean_) / static_cast<double>(series_.size());
}

bool RunningSeries::analysis_due() const {
  constexpr std::size_t minimum = 32;
  if (series_.size() < minimum) return false;
  if (!last_.valid()) return true;
  const auto growth = static_cast<std::size_t>(options_.recompute_growth *
                                               static_cast<double>(last_.samples));
  return series_.size() >= last_.samples + std::max(options_.recompute_interval, growth);
}

const RunningEstimate& RunningSeries::estimate() {
  if (analysis_due()) last_ = analyse();
  return last_;
}

RunningEstimate RunningSeries::analyse() const {
  RunningEstimate e;
  e.samples = series_.size();
  if (series_.size() < 32) {
    // Too short for a steady-state search: the plain estimate of what there is.
    if (series_.size() >= 2) e.steady = estimate_mean(series_, options_.error_method);
    e.relative_error = std::numeric_limits<double>::infinity();
    return e;
  }
  if (options_.detect_steady_state) {
    const SteadyStateResult s = detect_steady_state(series_, options_.steady_state);
    e.steady_start = s.start_index;
    e.steady_found = s.reliable;
  } else {
    e.steady_found = true;
  }
  e.steady = estimate_mean(std::span<const double>(series_).subspan(e.steady_start),
                           options_.error_method);
  e.relative_error = e.steady.mean != 0.0 ? e.steady.standard_error / std::abs(e.steady.mean)
                                          : std::numeric_limits<double>::infinity();
  return e;
}

bool RunningSeries::reached_relative_error(double target) {
  detail::require(target > 0.0, "RunningSeries::reached_relative_error", "target must be > 0");
  const RunningEstimate& e = estimate();
  return e.valid() && e.steady_found && e.steady.reliable && e.relative_error <= target;
}

}  // namespace suspension::analysis
