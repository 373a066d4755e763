// Online estimates for the run driver: the running mean and an approximate running error
// of v_av(t), cheap enough to update every sample, for the progress line and for the
// adaptive stop (`target_error`).
//
// RunningSeries (what the driver uses): keeps the whole series (8 bytes a sample: 10^6
// samples are 8 MB) and redoes the full offline analysis -- steady-state detection
// (steady_state.hpp), then estimate_mean on the steady part -- when the series has grown
// by max(recompute_interval, recompute_growth * size) samples since the last analysis.
// The cost of one analysis is O(n) plus the bounded steady-state search; with geometric
// growth the total over a run is O(n log n).  Between analyses the estimate is the last
// one (its `samples` says how old it is); running_mean() is always current.  Because the
// series is kept, a resumed run rebuilds the accumulator exactly by add()-ing the stored
// series, and the final analysis is the offline one.
//
// LogBlockingAccumulator: O(log n) memory and O(1) amortised per sample.  It keeps, for
// every blocking level k, the sums of the (shifted) block means, of their squares and of
// products of neighbours, plus the pending half-block; result() applies the same
// Jonsson plateau rule as blocking_analysis and gives the same numbers (to rounding) on
// the same data.  It does no steady-state detection: feed it the steady part, or use it
// when memory matters more than the transient.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <suspension/analysis/blocking.hpp>
#include <suspension/analysis/estimate.hpp>
#include <suspension/analysis/steady_state.hpp>

namespace suspension::analysis {

class LogBlockingAccumulator {
 public:
  void add(double x);
  std::size_t count() const { return count_; }
  double mean() const;
  // Blocking analysis of everything added so far (count() >= 2).
  BlockingResult result(const BlockingOptions& options = {}) const;

 private:
  struct Level {
    std::size_t blocks = 0;
    double sum = 0.0, sum_squares = 0.0, sum_neighbour_products = 0.0;
    double first = 0.0, last = 0.0;
    bool has_pending = false;
    double pending = 0.0;
  };
  void add_to_level(std::size_t k, double shifted_value);
  std::vector<Level> levels_;
  std::size_t count_ = 0;
  double shift_ = 0.0;  // first sample: sums of x - shift keep full precision
};

struct RunningOptions {
  std::size_t recompute_interval = 1000;  // samples, >= 1
  double recompute_growth = 0.1;          // fraction of the current size, >= 0
  bool detect_steady_state = true;        // false: the whole series is steady
  SteadyStateOptions steady_state;
  ErrorMethod error_method = ErrorMethod::blocking;
};

struct RunningEstimate {
  std::size_t samples = 0;       // series length at the time of the analysis
  std::size_t steady_start = 0;  // index of the first steady sample
  bool steady_found = false;     // steady-state detection judged reliable
  MeanEstimate steady;           // mean and error of x[steady_start:samples)
  double relative_error = 0.0;   // steady.standard_error / |steady.mean| (inf for mean 0)
  bool valid() const { return samples > 0; }
};

class RunningSeries {
 public:
  explicit RunningSeries(RunningOptions options = {});
  void add(double x);
  void reserve(std::size_t n) { series_.reserve(n); }
  std::size_t size() const { return series_.size(); }
  std::span<const double> series() const { return series_; }
  double running_mean() const { return mean_; }  // of all samples (Welford), O(1)

  // True when add() has brought enough new samples for a new analysis (>= 32 samples).
  bool analysis_due() const;
  // The current estimate: re-analysed if due, else the cached one.
  const RunningEstimate& estimate();
  // The last analysis without triggering a new one (invalid before the first).
  const RunningEstimate& last_estimate() const { return last_; }
  // A fresh analysis of the whole series now (does not touch the cache).
  RunningEstimate analyse() const;
  // Adaptive stop: estimate() has a steady state found, a reliable error, and
  // relative_error <= target (> 0).
  bool reached_relative_error(double target);

 private:
  RunningOptions options_;
  std::vector<double> series_;
  double mean_ = 0.0;
  RunningEstimate last_;
};

}  // namespace suspension::analysis
