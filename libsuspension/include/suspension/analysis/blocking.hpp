// Flyvbjerg-Petersen block averaging with Jonsson's automatic plateau rule.
//
// H. Flyvbjerg & H. G. Petersen, J. Chem. Phys. 91, 461 (1989): the blocking
// transformation x'_i = (x_{2i-1} + x_{2i}) / 2 keeps the mean and the variance of the
// mean; after enough transformations the block means are uncorrelated and
//     var(xbar) ~ c0_k / (n_k - 1),   c0_k = (1/n_k) sum_i (x'_i - xbar_k)^2,
// with the one-sigma uncertainty  var(xbar) * sqrt(2 / (n_k - 1)).
// An odd element at the end of a level is dropped before pairing (at most one sample per
// level), so any length works.
//
// M. Jonsson, Phys. Rev. E 98, 043304 (2018): the plateau is the first level j at which
//     M_j = sum_{k>=j} n_k (gamma_k / c0_k)^2,   gamma_k = (1/n_k) sum_i (x'_i - xbar_k)(x'_{i+1} - xbar_k),
// (the lag-1 autocovariance at level k) is below the (1 - alpha) quantile of chi^2 with
// (number of levels from j on) degrees of freedom: from level j on the block means show no
// significant lag-1 correlation.  Default alpha = 0.01 as in the paper.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <suspension/analysis/estimate.hpp>

namespace suspension::analysis {

struct BlockingLevel {
  std::size_t block_size = 1;               // samples per block, 2^k
  std::size_t blocks = 0;                   // n_k
  double variance = 0.0;                    // c0_k, 1/n_k normalisation
  double lag1_autocovariance = 0.0;         // gamma_k, 1/n_k normalisation
  double standard_error = 0.0;              // sqrt(c0_k / (n_k - 1))
  double standard_error_uncertainty = 0.0;  // standard_error / sqrt(2 (n_k - 1))
};

enum class BlockingRule {
  jonsson,             // first level passing Jonsson's lag-1 test
  optimal_block_size,  // Lee, Drummond & Needs 2011: smallest B with B^3 > 2 n (se_B / se_1)^4
  conservative,        // the higher of the two levels
};

struct BlockingOptions {
  BlockingRule rule = BlockingRule::conservative;
  double significance = 0.01;  // alpha of Jonsson's test, in (0, 1)
  // The estimate is flagged unreliable when the chosen level has fewer blocks than this
  // (the error of the error is then above 1/sqrt(2*15) ~ 18%).
  std::size_t min_reliable_blocks = 16;
};

struct BlockingResult {
  MeanEstimate estimate;              // from the chosen level
  std::vector<BlockingLevel> levels;  // k = 0 (raw data) .. last level with >= 2 blocks
  std::size_t chosen_level = 0;       // index into levels
};

// Blocking analysis of a series (n >= 2, finite).  Throws suspension::Error otherwise.
BlockingResult blocking_analysis(std::span<const double> series,
                                 const BlockingOptions& options = {});

// The plateau rule on given levels (used by blocking_analysis and by the online
// LogBlockingAccumulator): fills estimate from levels, mean, variance and n.
BlockingResult blocking_from_levels(std::vector<BlockingLevel> levels, double mean,
                                    double variance, std::size_t samples,
                                    const BlockingOptions& options = {});

}  // namespace suspension::analysis
