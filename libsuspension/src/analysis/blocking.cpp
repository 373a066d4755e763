// Flyvbjerg-Petersen blocking with Jonsson's automatic plateau test (blocking.hpp).
#include <suspension/analysis/blocking.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <suspension/analysis/distributions.hpp>
#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {
namespace {

// c0, gamma and the Flyvbjerg-Petersen error of one level, two-pass about its own mean.
BlockingLevel level_statistics(const std::vector<double>& blocks, std::size_t block_size) {
  const std::size_t n = blocks.size();
  const double nd = static_cast<double>(n);
  double sum = 0.0;
  for (double b : blocks) sum += b;
  const double mean = sum / nd;
  double squares = 0.0, neighbours = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = blocks[i] - mean;
    squares += d * d;
    if (i + 1 < n) neighbours += d * (blocks[i + 1] - mean);
  }
  BlockingLevel level;
  level.block_size = block_size;
  level.blocks = n;
  level.variance = squares / nd;
  level.lag1_autocovariance = neighbours / nd;
  level.standard_error = std::sqrt(level.variance / (nd - 1.0));
  level.standard_error_uncertainty = level.standard_error / std::sqrt(2.0 * (nd - 1.0));
  return level;
}

}  // namespace

BlockingResult blocking_analysis(std::span<const double> series, const BlockingOptions& options) {
  detail::check_series(series, 2, "blocking_analysis");
  const detail::MeanVariance moments = detail::mean_variance(series);
  std::vector<BlockingLevel> levels;
  std::vector<double> blocks(series.begin(), series.end());
  std::size_t block_size = 1;
  while (blocks.size() >= 2) {
    levels.push_back(level_statistics(blocks, block_size));
    // Blocking transformation: pair neighbours; an odd last element is dropped.
    const std::size_t half = blocks.size() / 2;
    for (std::size_t i = 0; i < half; ++i) blocks[i] = 0.5 * (blocks[2 * i] + blocks[2 * i + 1]);
    blocks.resize(half);
    block_size *= 2;
  }
  return blocking_from_levels(std::move(levels), moments.mean, moments.variance, series.size(),
                              options);
}

BlockingResult blocking_from_levels(std::vector<BlockingLevel> levels, double mean, double variance,
                                    std::size_t samples, const BlockingOptions& options) {
  detail::require(options.significance > 0.0 && options.significance < 1.0, "blocking analysis",
                  "significance must be in (0, 1), got " + std::to_string(options.significance));
  detail::require(!levels.empty(), "blocking analysis", "no blocking levels (fewer than 2 samples)");
  BlockingResult result;
  result.levels = std::move(levels);
  const std::size_t count = result.levels.size();

  // Jonsson's test statistic from the top: M_j = sum_{k >= j} n_k (r_k)^2, with r_k the
  // lag-1 autocorrelation of level k centred for the bias of its estimate under
  // independence (E[gamma/c0] = -1/n_k from subtracting the sample mean).  A level with
  // c0 = 0 (constant blocks) carries no evidence of correlation.
  std::vector<double> statistic(count + 1, 0.0);
  for (std::size_t k = count; k-- > 0;) {
    const BlockingLevel& level = result.levels[k];
    double term = 0.0;
    if (level.variance > 0.0) {
      const double nk = static_cast<double>(level.blocks);
      const double r = level.lag1_autocovariance / level.variance + 1.0 / nk;
      term = nk * r * r;
    }
    statistic[k] = statistic[k + 1] + term;
  }
  std::size_t jonsson = count - 1;
  for (std::size_t j = 0; j < count; ++j) {
    const double dof = static_cast<double>(count - j);
    if (statistic[j] < chi_squared_quantile(1.0 - options.significance, dof)) {
      jonsson = j;
      break;
    }
  }
  // Lee, Drummond & Needs: the bias of level k falls like tau/B, its noise grows like
  // sqrt(B/n); B^3 > 2 n (2 tau_B)^2 balances them, with 2 tau_B = (se_B/se_1)^2.
  std::size_t optimal = count - 1;
  const double se_raw = result.levels[0].standard_error;
  for (std::size_t k = 0; k < count; ++k) {
    const double b = static_cast<double>(result.levels[k].block_size);
    const double g = se_raw > 0.0 ? std::pow(result.levels[k].standard_error / se_raw, 2) : 1.0;
    if (b * b * b > 2.0 * static_cast<double>(samples) * g * g) {
      optimal = k;
      break;
    }
  }
  std::size_t chosen = jonsson;
  switch (options.rule) {
    case BlockingRule::jonsson:
      chosen = jonsson;
      break;
    case BlockingRule::optimal_block_size:
      chosen = optimal;
      break;
    case BlockingRule::conservative:
      chosen = std::max(jonsson, optimal);
      break;
  }
  result.chosen_level = chosen;

  const BlockingLevel& plateau = result.levels[chosen];
  MeanEstimate& e = result.estimate;
  e.mean = mean;
  e.variance = variance;
  e.samples = samples;
  e.standard_error = plateau.standard_error;
  e.standard_error_uncertainty = plateau.standard_error_uncertainty;
  const double n = static_cast<double>(samples);
  if (variance > 0.0 && plateau.standard_error > 0.0) {
    e.tau_int = 0.5 * n * plateau.standard_error * plateau.standard_error / variance;
    e.effective_samples = n / (2.0 * e.tau_int);
  } else {
    e.tau_int = 0.5;
    e.effective_samples = n;
  }
  e.reliable = plateau.blocks >= options.min_reliable_blocks;
  return result;
}

}  // namespace suspension::analysis
