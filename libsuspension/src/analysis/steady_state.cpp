// Steady-state detection (Chodera 2016 or MSER-m) and the exponential relaxation fit
// (steady_state.hpp).
#include <suspension/analysis/steady_state.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <suspension/analysis/autocorrelation.hpp>
#include <suspension/core/error.hpp>

#include "checks.hpp"

namespace suspension::analysis {
namespace {

constexpr const char* who = "detect_steady_state";

// Means of consecutive blocks of `block` samples (a trailing partial block is dropped).
std::vector<double> block_means(std::span<const double> x, std::size_t block) {
  const std::size_t m = x.size() / block;
  std::vector<double> z(m);
  for (std::size_t j = 0; j < m; ++j) {
    double sum = 0.0;
    for (std::size_t i = 0; i < block; ++i) sum += x[j * block + i];
    z[j] = sum / static_cast<double>(block);
  }
  return z;
}

std::size_t ceil_div(std::size_t a, std::size_t b) { return (a + b - 1) / b; }

// Chodera: t0 maximising N_eff(t0) = (m - t0) / g(t0) on block means of the series.
void search_max_effective_samples(std::span<const double> x, const SteadyStateOptions& o,
                                  SteadyStateResult& r) {
  const std::size_t block = ceil_div(x.size(), o.max_points);
  const std::vector<double> z = block_means(x, block);
  const std::size_t m = z.size();
  const auto last = static_cast<std::size_t>(o.max_discard_fraction * static_cast<double>(m));
  const std::size_t count = std::min(o.candidates, last + 1);
  double best = -1.0;
  std::size_t best_t0 = 0;
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t t0 =
        count == 1 ? 0 : static_cast<std::size_t>(std::llround(static_cast<double>(i) *
                                                               static_cast<double>(last) /
                                                               static_cast<double>(count - 1)));
    if (t0 == previous) continue;
    previous = t0;
    const std::span<const double> tail(z.data() + t0, m - t0);
    // g >= 1 as in Chodera's pymbar: an apparent anticorrelation from noise must not make
    // a short tail look better than a long one.
    const double g = std::max(1.0, 2.0 * autocorrelation_analysis(tail).estimate.tau_int);
    const double effective = static_cast<double>(m - t0) / g;
    r.candidate_start.push_back(static_cast<double>(t0 * block));
    r.candidate_objective.push_back(effective);
    if (effective > best) {
      best = effective;
      best_t0 = t0;
    }
  }
  r.start_index = best_t0 * block;
  r.reliable = best_t0 < last || last == 0;
}

// MSER-m: d minimising sum_{j>=d} (z_j - zbar_d)^2 / (nb - d)^2 on batch means of m samples.
void search_mser(std::span<const double> x, const SteadyStateOptions& o, SteadyStateResult& r) {
  const std::vector<double> z = block_means(x, o.mser_batch);
  const std::size_t nb = z.size();
  const auto last = static_cast<std::size_t>(o.max_discard_fraction * static_cast<double>(nb));
  // Suffix sums of the shifted batch means (shift = last batch: no cancellation).
  const double shift = z.back();
  double s1 = 0.0, s2 = 0.0;
  std::vector<double> statistic(nb);
  for (std::size_t j = nb; j-- > 0;) {
    const double y = z[j] - shift;
    s1 += y;
    s2 += y * y;
    const double k = static_cast<double>(nb - j);
    statistic[j] = std::max(0.0, s2 - s1 * s1 / k) / (k * k);
  }
  std::size_t best_d = 0;
  for (std::size_t d = 0; d <= last && d < nb; ++d) {
    r.candidate_start.push_back(static_cast<double>(d * o.mser_batch));
    r.candidate_objective.push_back(statistic[d]);
    if (statistic[d] < statistic[best_d]) best_d = d;
  }
  r.start_index = best_d * o.mser_batch;
  r.reliable = best_d < last || last == 0;
}

// Least squares of z = c + A f for given basis f: returns the residual sum of squares and
// (c, A); infinite when f is (numerically) constant.
struct LinearFit {
  double ssr = std::numeric_limits<double>::infinity();
  double offset = 0.0;
  double amplitude = 0.0;
};
LinearFit fit_offset_amplitude(const std::vector<double>& t, const std::vector<double>& z,
                               double tau) {
  const double n = static_cast<double>(t.size());
  double sf = 0.0, sff = 0.0, sz = 0.0, sfz = 0.0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    const double f = std::exp(-t[j] / tau);
    sf += f;
    sff += f * f;
    sz += z[j];
    sfz += f * z[j];
  }
  const double variance_f = sff - sf * sf / n;
  LinearFit fit;
  if (!(variance_f > 1e-14 * std::max(sff, 1e-300))) return fit;
  fit.amplitude = (sfz - sf * sz / n) / variance_f;
  fit.offset = (sz - fit.amplitude * sf) / n;
  double ssr = 0.0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    const double residual = z[j] - fit.offset - fit.amplitude * std::exp(-t[j] / tau);
    ssr += residual * residual;
  }
  fit.ssr = ssr;
  return fit;
}

void fit_relaxation(std::span<const double> x, const SteadyStateOptions& o, SteadyStateResult& r) {
  constexpr std::size_t max_fit_points = 2048;
  const std::size_t block = ceil_div(x.size(), max_fit_points);
  const std::vector<double> z = block_means(x, block);
  std::vector<double> t(z.size());
  for (std::size_t j = 0; j < z.size(); ++j)
    t[j] = (static_cast<double>(j * block) + 0.5 * static_cast<double>(block - 1)) *
           o.sample_interval;
  const double tau_min = o.sample_interval;
  const double tau_max = 4.0 * static_cast<double>(x.size()) * o.sample_interval;
  constexpr int grid = 96;
  const double log_min = std::log(tau_min), log_max = std::log(tau_max);
  auto log_tau_at = [&](int i) { return log_min + (log_max - log_min) * i / (grid - 1); };
  int best = 0;
  double best_ssr = std::numeric_limits<double>::infinity();
  for (int i = 0; i < grid; ++i) {
    const double ssr = fit_offset_amplitude(t, z, std::exp(log_tau_at(i))).ssr;
    if (ssr < best_ssr) {
      best_ssr = ssr;
      best = i;
    }
  }
  double log_tau = log_tau_at(best);
  const bool interior = best > 0 && best < grid - 1 && std::isfinite(best_ssr);
  if (interior) {
    // Golden-section refinement between the grid neighbours.
    double a = log_tau_at(best - 1), b = log_tau_at(best + 1);
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = fit_offset_amplitude(t, z, std::exp(c)).ssr;
    double fd = fit_offset_amplitude(t, z, std::exp(d)).ssr;
    for (int it = 0; it < 60; ++it) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - ratio * (b - a);
        fc = fit_offset_amplitude(t, z, std::exp(c)).ssr;
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + ratio * (b - a);
        fd = fit_offset_amplitude(t, z, std::exp(d)).ssr;
      }
    }
    log_tau = 0.5 * (a + b);
  }
  const double tau = std::exp(log_tau);
  const LinearFit fit = fit_offset_amplitude(t, z, tau);
  r.relaxation_time = tau;
  r.relaxation_amplitude = fit.amplitude;
  r.steady_value = fit.offset;
  // Error of A at fixed tau: residual variance inflated by the residuals' own statistical
  // inefficiency (the fitted points are block means, correlated when blocks < tau_int).
  std::vector<double> residuals(z.size());
  double sf = 0.0, sff = 0.0;
  for (std::size_t j = 0; j < z.size(); ++j) {
    const double f = std::exp(-t[j] / tau);
    residuals[j] = z[j] - fit.offset - fit.amplitude * f;
    sf += f;
    sff += f * f;
  }
  const double points = static_cast<double>(z.size());
  const double variance_f = sff - sf * sf / points;
  double squares = 0.0;
  for (double e : residuals) squares += e * e;
  const double residual_variance = squares / std::max(1.0, points - 3.0);
  const double g =
      residuals.size() >= 2 && residual_variance > 0.0
          ? std::max(1.0, 2.0 * autocorrelation_analysis(residuals).estimate.tau_int)
          : 1.0;
  r.relaxation_amplitude_stderr = variance_f > 0.0
                                      ? std::sqrt(residual_variance * g / variance_f)
                                      : std::numeric_limits<double>::infinity();
  r.relaxation_fit_valid = interior && std::isfinite(fit.ssr) &&
                           std::abs(fit.amplitude) > 4.0 * r.relaxation_amplitude_stderr;
  // Error of tau from the curvature of chi^2(log tau) = SSR / (residual variance * g):
  // var(log tau) = 2 / (d^2 chi^2 / d (log tau)^2), central difference with step 0.01.
  r.relaxation_time_stderr = std::numeric_limits<double>::infinity();
  if (interior && residual_variance > 0.0) {
    constexpr double h = 0.01;
    const double curvature = (fit_offset_amplitude(t, z, std::exp(log_tau + h)).ssr -
                              2.0 * fit.ssr + fit_offset_amplitude(t, z, std::exp(log_tau - h)).ssr) /
                             (h * h);
    if (curvature > 0.0 && std::isfinite(curvature))
      r.relaxation_time_stderr = tau * std::sqrt(2.0 * residual_variance * g / curvature);
  }
}

// Bias of the mean of x[s:n) left by the fitted transient A exp(-t/tau), samples at
// t = i dt: A (q^s - q^n) / ((1 - q)(n - s)), q = exp(-dt/tau).
double transient_bias(const SteadyStateResult& r, double dt, std::size_t n, std::size_t s) {
  const double q = std::exp(-dt / r.relaxation_time);
  const double one_minus_q = -std::expm1(-dt / r.relaxation_time);
  const double qs = std::pow(q, static_cast<double>(s));
  const double qn = std::pow(q, static_cast<double>(n));
  return r.relaxation_amplitude * (qs - qn) / (one_minus_q * static_cast<double>(n - s));
}

// Moves the start later until the fitted transient biases the steady mean by at most
// bias_tolerance standard errors (the standard error of x[s:) taken as that of the
// detector's steady part scaled by sqrt((n - s0)/(n - s))).
void apply_bias_guard(std::span<const double> x, const SteadyStateOptions& o, SteadyStateResult& r) {
  const std::size_t n = x.size();
  const std::size_t s0 = r.start_index;
  const auto upper = std::max(
      s0, static_cast<std::size_t>(o.max_discard_fraction * static_cast<double>(n)));
  const std::span<const double> steady = x.subspan(s0);
  const MeanEstimate e = autocorrelation_analysis(steady).estimate;
  const double scale = e.standard_error * std::sqrt(static_cast<double>(n - s0));
  auto excess = [&](std::size_t s) {
    const double se = scale / std::sqrt(static_cast<double>(n - s));
    return std::abs(transient_bias(r, o.sample_interval, n, s)) - o.bias_tolerance * se;
  };
  if (excess(s0) <= 0.0) return;
  if (excess(upper) > 0.0) {
    r.start_index = upper;
    r.reliable = false;
    return;
  }
  std::size_t low = s0, high = upper;  // excess(low) > 0 >= excess(high)
  while (high - low > 1) {
    const std::size_t middle = low + (high - low) / 2;
    if (excess(middle) > 0.0)
      low = middle;
    else
      high = middle;
  }
  r.start_index = high;
}

}  // namespace

SteadyStateResult detect_steady_state(std::span<const double> series,
                                      const SteadyStateOptions& options) {
  detail::check_series(series, 16, who);
  detail::require(options.sample_interval > 0.0 && std::isfinite(options.sample_interval), who,
                  "sample_interval must be > 0, got " + std::to_string(options.sample_interval));
  detail::require(options.max_discard_fraction > 0.0 && options.max_discard_fraction < 1.0, who,
                  "max_discard_fraction must be in (0, 1), got " +
                      std::to_string(options.max_discard_fraction));
  detail::require(options.candidates >= 2, who, "candidates must be >= 2");
  detail::require(options.max_points >= 16, who, "max_points must be >= 16");
  detail::require(options.method != SteadyStateMethod::mser ||
                      (options.mser_batch >= 1 && series.size() / options.mser_batch >= 4),
                  who, "mser_batch must be >= 1 and leave at least 4 batches");

  SteadyStateResult result;
  switch (options.method) {
    case SteadyStateMethod::max_effective_samples:
      search_max_effective_samples(series, options, result);
      break;
    case SteadyStateMethod::mser:
      search_mser(series, options, result);
      break;
  }
  result.detected_start_index = result.start_index;
  fit_relaxation(series, options, result);
  if (options.bias_tolerance > 0.0 && result.relaxation_fit_valid)
    apply_bias_guard(series, options, result);
  result.start_time = static_cast<double>(result.start_index) * options.sample_interval;

  // The steady part at full resolution: its own g and N_eff.
  const std::span<const double> steady = series.subspan(result.start_index);
  const double tau = autocorrelation_analysis(steady).estimate.tau_int;
  result.statistical_inefficiency = std::max(1.0, 2.0 * tau);
  result.effective_samples =
      static_cast<double>(steady.size()) / result.statistical_inefficiency;
  return result;
}

const char* to_string(SteadyStateMethod method) {
  switch (method) {
    case SteadyStateMethod::max_effective_samples:
      return "max_effective_samples";
    case SteadyStateMethod::mser:
      return "mser";
  }
  return "unknown";
}

SteadyStateMethod steady_state_method_from_string(std::string_view name) {
  if (name == "max_effective_samples")
    return SteadyStateMethod::max_effective_samples;
  if (name == "mser") return SteadyStateMethod::mser;
  throw Error(std::string("steady-state method '") + std::string(name) +
              "' is not known; allowed: max_effective_samples, mser");
}

}  // namespace suspension::analysis
