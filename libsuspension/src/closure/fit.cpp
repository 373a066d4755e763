// Weighted least-squares fits of the closures to a mu_r(c) table (see fit.hpp, README.md
// "Fitting").
//
// chi2(p) = sum_i r_i^2, r_i = (y_i - f(c_i; p))/sigma_i, minimised by Levenberg-Marquardt
// with Marquardt's diagonal scaling: (H + lambda diag H) delta = -g, H = J^T J, g = J^T r,
// J_ij = dr_i/dp_j = -(df/dp_j)(c_i)/sigma_i from the analytic derivatives of laws.cpp.
// A step is accepted only if it stays feasible (max c_i < c* <= c_star_max, 0 < A) and
// lowers chi2. The start is the best point of a scan of c* (geometric in c* - max c_i), so a
// fit does not depend on a user's initial guess.
#include <suspension/fit.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

#include "format.hpp"
#include "laws.hpp"

namespace suspension::closure {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kAMax = 1.0e3;  // search bound for A (physical values are 2 to 10)

// Normal deviates from a seeded 64-bit Mersenne Twister by Marsaglia's polar method:
// written out (instead of std::normal_distribution, whose algorithm is unspecified) so that
// a seed gives the same bootstrap on every standard library.
class NormalGenerator {
 public:
  explicit NormalGenerator(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }

 private:
  double uniform() {  // [0, 1) with 53 random bits
    return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The fitted model: which parameters are free, and the data.
struct Problem {
  const detail::Law* law = nullptr;
  bool free_c_star = false, free_A = false;
  double fixed_c_star = kInf, fixed_A = 0.0;
  double c_lower = 0.0;  // c* must exceed the largest c
  double c_star_max = 1e3;
  std::vector<double> c, y, sigma;

  int parameters() const { return (free_c_star ? 1 : 0) + (free_A ? 1 : 0); }
  double c_star(const Eigen::VectorXd& p) const { return free_c_star ? p[0] : fixed_c_star; }
  double A(const Eigen::VectorXd& p) const {
    return free_A ? p[free_c_star ? 1 : 0] : fixed_A;
  }
  bool feasible(const Eigen::VectorXd& p) const {
    if (!p.allFinite()) return false;
    if (free_c_star && !(p[0] > c_lower && p[0] <= c_star_max)) return false;
    if (free_A && !(A(p) > 0.0 && A(p) <= kAMax)) return false;
    return true;
  }
  // chi2 of p (requires feasible p), with residuals and Jacobian when asked.
  double chi2(const Eigen::VectorXd& p, const std::vector<double>& data, Eigen::VectorXd* r,
              Eigen::MatrixXd* J) const {
    const std::size_t n = c.size();
    const double cs = c_star(p), a = A(p);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const LawDerivatives d = law->evaluate(c[i], cs, a, law->default_shape());
      const double residual = (data[i] - d.value) / sigma[i];
      sum += residual * residual;
      const auto row = static_cast<Eigen::Index>(i);
      if (r) (*r)[row] = residual;
      if (J) {
        Eigen::Index col = 0;
        if (free_c_star) (*J)(row, col++) = -d.d_c_star / sigma[i];
        if (free_A) (*J)(row, col) = -d.d_A / sigma[i];
      }
    }
    return sum;
  }
};

struct Solution {
  Eigen::VectorXd p;
  double chi2 = kInf;
  bool converged = false;
  int iterations = 0;
};

// Levenberg-Marquardt from p0 (feasible) on the data `data`.
Solution levenberg_marquardt(const Problem& problem, const std::vector<double>& data,
                             Eigen::VectorXd p0, int max_iterations) {
  const int k = problem.parameters();
  const auto n = static_cast<Eigen::Index>(problem.c.size());
  Solution s;
  s.p = std::move(p0);
  if (k == 0) {
    s.chi2 = problem.chi2(s.p, data, nullptr, nullptr);
    s.converged = true;
    return s;
  }
  Eigen::VectorXd r(n);
  Eigen::MatrixXd J(n, k);
  double lambda = 1e-3;
  s.chi2 = problem.chi2(s.p, data, &r, &J);
  for (s.iterations = 0; s.iterations < max_iterations; ++s.iterations) {
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool accepted = false;
    Eigen::VectorXd step;
    while (lambda <= 1e16) {
      Eigen::MatrixXd A = H;
      for (int j = 0; j < k; ++j) A(j, j) += lambda * std::max(H(j, j), 1e-300);
      step = A.ldlt().solve(-g);
      const Eigen::VectorXd trial = s.p + step;
      if (problem.feasible(trial)) {
        Eigen::VectorXd r_trial(n);
        Eigen::MatrixXd J_trial(n, k);
        const double chi2_trial = problem.chi2(trial, data, &r_trial, &J_trial);
        if (chi2_trial <= s.chi2) {
          const double decrease = s.chi2 - chi2_trial;
          s.p = trial;
          s.chi2 = chi2_trial;
          r = std::move(r_trial);
          J = std::move(J_trial);
          lambda = std::max(lambda * 0.1, 1e-12);
          accepted = true;
          double relative_step = 0.0;
          for (int j = 0; j < k; ++j) {
            relative_step = std::max(relative_step, std::fabs(step[j]) / (std::fabs(s.p[j]) + 1e-12));
          }
          if (relative_step < 1e-10 || decrease <= 1e-15 * (1.0 + s.chi2)) {
            s.converged = true;
            return s;
          }
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!accepted) {
      // No step lowers chi2 even when tiny: p is a minimum to working precision, provided
      // the gradient is negligible against the curvature (not stuck on a constraint).
      const Eigen::VectorXd gn = H.ldlt().solve(g);
      s.converged = std::fabs(g.dot(gn)) <= 1e-8 * (1.0 + s.chi2);
      return s;
    }
  }
  return s;
}

// The scan start: best c* on a geometric grid of c* - c_lower, A at its starting value.
Eigen::VectorXd scan_start(const Problem& problem, const std::vector<double>& data, double A0) {
  const int k = problem.parameters();
  Eigen::VectorXd p(k);
  if (problem.free_A) p[problem.free_c_star ? 1 : 0] = A0;
  if (!problem.free_c_star) return p;
  const double low = 1e-4 * std::max(problem.c_lower, 1e-2);
  const double high = problem.c_star_max - problem.c_lower;
  const int points = 80;
  double best = kInf, best_c_star = problem.c_lower + 1.0;
  for (int i = 0; i < points; ++i) {
    const double gap = low * std::pow(high / low, static_cast<double>(i) / (points - 1));
    p[0] = std::min(problem.c_lower + gap, problem.c_star_max);
    if (!problem.feasible(p)) continue;
    const double value = problem.chi2(p, data, nullptr, nullptr);
    if (value < best) {
      best = value;
      best_c_star = p[0];
    }
  }
  p[0] = best_c_star;
  return p;
}

Solution solve(const Problem& problem, const std::vector<double>& data, double A0,
               int max_iterations) {
  return levenberg_marquardt(problem, data, scan_start(problem, data, A0), max_iterations);
}

// Quantile of sorted values (linear interpolation between order statistics).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

[[noreturn]] void bad_data(const FitData& data, const std::string& key, std::size_t i,
                           double value, const std::string& allowed, const std::string& problem) {
  throw InputError(data.source.empty() ? "<data>" : data.source,
                   key + "[" + std::to_string(i) + "]", detail::format_number(value), allowed,
                   problem);
}

Problem make_problem(const std::string& model, const FitData& data, const FitOptions& options) {
  Problem problem;
  problem.law = &detail::law_of(model);
  const std::string source = data.source.empty() ? "<data>" : data.source;
  if (data.c.size() != data.mu_r.size() || data.c.size() != data.sigma.size()) {
    throw InputError(source, "mu_r/sigma",
                     std::to_string(data.mu_r.size()) + "/" + std::to_string(data.sigma.size()) +
                         " values",
                     std::to_string(data.c.size()) + " values each (one per c)",
                     "do not match the number of concentrations");
  }
  for (std::size_t i = 0; i < data.c.size(); ++i) {
    const double c = data.c[i], y = data.mu_r[i], sigma = data.sigma[i];
    if (!std::isfinite(c) || c < 0.0 || c >= 1.0) bad_data(data, "c", i, c, "[0, 1)", "is not a concentration");
    if (!std::isfinite(y) || y <= 0.0) bad_data(data, "mu_r", i, y, "(0, inf)", "is not a relative viscosity");
    if (c == 0.0 && y == 1.0 && sigma == 0.0) continue;  // the normalisation point: no information
    if (!std::isfinite(sigma) || sigma <= 0.0) {
      bad_data(data, "sigma", i, sigma, "(0, inf)",
               "is not a positive standard error (only the point c = 0, mu_r = 1 may have 0)");
    }
    problem.c.push_back(c);
    problem.y.push_back(y);
    problem.sigma.push_back(sigma);
  }
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw InputError("<options>", "confidence", detail::format_number(options.confidence), "(0, 1)");
  }
  if (options.bootstrap_samples < 0) {
    throw InputError("<options>", "bootstrap_samples", std::to_string(options.bootstrap_samples),
                     ">= 0");
  }
  if (!(options.A >= 0.0) || !std::isfinite(options.A)) {
    throw InputError("<options>", "A", detail::format_number(options.A),
                     "0 (use the dimension's value) or a positive number");
  }
  problem.c_lower = problem.c.empty() ? 0.0 : *std::max_element(problem.c.begin(), problem.c.end());
  problem.c_star_max = options.c_star_max;
  if (!(problem.c_star_max > problem.c_lower)) {
    throw InputError("<options>", "c_star_max", detail::format_number(options.c_star_max),
                     "> the largest c of the data (" + detail::format_number(problem.c_lower) + ")");
  }
  problem.free_c_star = problem.law->uses_c_star;
  problem.free_A = problem.law->uses_A && options.fit_A;
  problem.fixed_A = options.A > 0.0 ? options.A : einstein_coefficient(options.dimension);
  const std::size_t needed = static_cast<std::size_t>(problem.parameters()) + 1;
  if (problem.c.size() < needed) {
    throw InputError(source, "points", std::to_string(problem.c.size()),
                     "at least " + std::to_string(needed) + " points with sigma > 0 for model " +
                         model,
                     "are too few to fit");
  }
  return problem;
}

}  // namespace

std::string to_string(Criterion criterion) {
  switch (criterion) {
    case Criterion::aic: return "aic";
    case Criterion::bic: return "bic";
    case Criterion::aicc: break;
  }
  return "aicc";
}

Criterion criterion_from_string(const std::string& name) {
  if (name == "aicc") return Criterion::aicc;
  if (name == "aic") return Criterion::aic;
  if (name == "bic") return Criterion::bic;
  throw InputError("<options>", "criterion", name, "aicc | aic | bic", "is not a known criterion");
}

double criterion_value(const FitStatistics& statistics, Criterion criterion) {
  switch (criterion) {
    case Criterion::aic: return statistics.aic;
    case Criterion::bic: return statistics.bic;
    case Criterion::aicc: break;
  }
  return statistics.aicc;
}

ModelFit fit_model(const std::string& model, const FitData& data, const FitOptions& options) {
  const Problem problem = make_problem(model, data, options);
  const int k = problem.parameters();
  const auto n = static_cast<int>(problem.c.size());
  const Solution best = solve(problem, problem.y, problem.fixed_A, options.max_iterations);

  ModelFit result;
  result.converged = best.converged;
  result.iterations = best.iterations;
  result.at_bound = problem.free_c_star && best.p[0] >= 0.999 * problem.c_star_max;
  const double c_star = problem.c_star(best.p), A = problem.A(best.p);
  result.closure = make(model, problem.law->uses_c_star ? c_star : kNaN, A);

  FitStatistics& s = result.statistics;
  s.points = n;
  s.dof = n - k;
  s.chi2 = best.chi2;
  s.chi2_per_dof = best.chi2 / s.dof;
  s.aic = best.chi2 + 2.0 * k;
  s.aicc = n - k - 1 > 0 ? s.aic + 2.0 * k * (k + 1) / (n - k - 1) : kInf;
  s.bic = best.chi2 + k * std::log(static_cast<double>(n));
  s.confidence = options.confidence;
  s.seed = static_cast<long long>(options.seed);
  s.errors_scaled = options.scale_errors;
  s.criterion = to_string(options.criterion);
  if (problem.free_c_star) s.parameter_names.emplace_back("c_star");
  if (problem.free_A) s.parameter_names.emplace_back("A");
  for (int j = 0; j < k; ++j) s.parameter_values.push_back(best.p[j]);
  if (k == 0) return result;

  // Covariance C = (J^T J)^-1 (J already carries the weights 1/sigma).
  Eigen::VectorXd r(n);
  Eigen::MatrixXd J(n, k);
  problem.chi2(best.p, problem.y, &r, &J);
  const Eigen::MatrixXd H = J.transpose() * J;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
  Eigen::MatrixXd C = Eigen::MatrixXd::Constant(k, k, kNaN);
  if (lu.isInvertible()) C = lu.inverse();
  const double scale = options.scale_errors ? s.chi2_per_dof : 1.0;
  C *= scale;
  for (int i = 0; i < k; ++i) {
    s.parameter_stderr.push_back(std::sqrt(C(i, i)));
    for (int j = 0; j < k; ++j) s.covariance.push_back(C(i, j));
  }

  // Parametric bootstrap: synthetic tables y* = f(c; p_hat) + sqrt(scale) sigma z, refitted
  // from p_hat; the interval is the percentile interval of the refitted parameters.
  s.ci_low.assign(static_cast<std::size_t>(k), kNaN);
  s.ci_high.assign(static_cast<std::size_t>(k), kNaN);
  if (options.bootstrap_samples == 0) return result;
  std::vector<double> model_values(problem.c.size());
  for (std::size_t i = 0; i < problem.c.size(); ++i) {
    model_values[i] = problem.law->evaluate(problem.c[i], c_star, A, problem.law->default_shape()).value;
  }
  NormalGenerator normal(options.seed);
  const double noise = std::sqrt(scale);
  std::vector<std::vector<double>> samples(static_cast<std::size_t>(k));
  std::vector<double> synthetic(problem.c.size());
  for (int b = 0; b < options.bootstrap_samples; ++b) {
    for (std::size_t i = 0; i < synthetic.size(); ++i) {
      synthetic[i] = model_values[i] + noise * problem.sigma[i] * normal();
    }
    bool positive = true;
    for (double v : synthetic) positive = positive && v > 0.0;
    Solution refit;
    if (positive) refit = levenberg_marquardt(problem, synthetic, best.p, options.max_iterations);
    if (positive && !refit.converged) {
      refit = solve(problem, synthetic, problem.fixed_A, options.max_iterations);
    }
    if (!positive || !refit.converged) {
      ++result.bootstrap_failures;
      continue;
    }
    for (int j = 0; j < k; ++j) samples[static_cast<std::size_t>(j)].push_back(refit.p[j]);
  }
  s.bootstrap_samples = static_cast<int>(samples[0].size());
  const double tail = 0.5 * (1.0 - options.confidence);
  for (std::size_t j = 0; j < samples.size(); ++j) {
    std::sort(samples[j].begin(), samples[j].end());
    s.ci_low[j] = quantile(samples[j], tail);
    s.ci_high[j] = quantile(samples[j], 1.0 - tail);
  }
  return result;
}

std::vector<ModelFit> fit_models(const FitData& data, const FitOptions& options,
                                 std::vector<std::string> models) {
  if (models.empty()) models = default_fit_models();
  std::vector<ModelFit> fits;
  fits.reserve(models.size());
  for (const std::string& model : models) fits.push_back(fit_model(model, data, options));
  std::stable_sort(fits.begin(), fits.end(), [&](const ModelFit& a, const ModelFit& b) {
    return criterion_value(a.statistics, options.criterion) <
           criterion_value(b.statistics, options.criterion);
  });
  for (std::size_t i = 0; i < fits.size(); ++i) fits[i].statistics.rank = static_cast<int>(i + 1);
  return fits;
}

std::string fit_report(const std::vector<ModelFit>& fits, const FitData& data,
                       const FitOptions& options) {
  std::ostringstream out;
  const auto number = [](double v, int precision) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    return std::string(buffer);
  };
  out << "Closure fits to " << (data.source.empty() ? "<data>" : data.source) << ": "
      << (fits.empty() ? 0 : fits.front().statistics.points) << " points, A "
      << (options.fit_A ? "fitted" : "fixed at " + number(options.A > 0 ? options.A
                                                           : einstein_coefficient(options.dimension), 6) +
                                         " (" + to_string(options.dimension) + ")")
      << ", ranked by " << to_string(options.criterion) << "\n";
  out << "sigma " << (options.scale_errors ? "scaled by sqrt(chi2/dof)" : "taken as absolute")
      << "; " << number(100.0 * options.confidence, 3) << "% parametric-bootstrap percentile interval, "
      << options.bootstrap_samples << " samples, seed " << options.seed << "\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-4s %-18s %10s %10s %10s %10s %10s  %s\n", "rank", "model",
                "chi2/dof", "AIC", "AICc", "BIC", "dAICc", "parameters (value +- stderr [interval])");
  out << line;
  const double best = fits.empty() ? 0.0 : criterion_value(fits.front().statistics, options.criterion);
  for (const ModelFit& fit : fits) {
    const FitStatistics& s = fit.statistics;
    std::string parameters;
    for (std::size_t j = 0; j < s.parameter_names.size(); ++j) {
      parameters += (j ? "; " : "") + s.parameter_names[j] + " = " + number(s.parameter_values[j], 5) +
                    " +- " + number(s.parameter_stderr[j], 2);
      if (j < s.ci_low.size() && std::isfinite(s.ci_low[j])) {
        parameters += " [" + number(s.ci_low[j], 5) + ", " + number(s.ci_high[j], 5) + "]";
      }
    }
    if (parameters.empty()) parameters = "(none fitted)";
    std::snprintf(line, sizeof line, "%-4d %-18s %10.4g %10.4g %10.4g %10.4g %10.4g  %s\n", s.rank,
                  fit.model().c_str(), s.chi2_per_dof, s.aic, s.aicc, s.bic,
                  criterion_value(s, options.criterion) - best, parameters.c_str());
    out << line;
  }
  bool notes = false;
  for (const ModelFit& fit : fits) {
    std::string note;
    if (!fit.converged) note += " did not converge in " + std::to_string(fit.iterations) + " iterations;";
    if (fit.at_bound) note += " c* ran to the search bound (the data do not bound it; errors meaningless);";
    if (fit.bootstrap_failures > 0) {
      note += " " + std::to_string(fit.bootstrap_failures) + " bootstrap refits failed and were dropped;";
    }
    if (!note.empty()) {
      if (!notes) out << "\nnotes:\n";
      notes = true;
      out << "  " << fit.model() << ":" << note << "\n";
    }
  }
  return out.str();
}

double propagated_stderr(const Closure& closure, const FitStatistics& statistics, double c) {
  const detail::Law& law = detail::law_of(closure.model());
  const std::size_t k = statistics.parameter_names.size();
  if (statistics.covariance.size() != k * k) {
    throw Error("propagated_stderr: the fit statistics carry no covariance of the " +
                std::to_string(k) + " parameters");
  }
  double c_star = closure.critical_concentration(), A = 0.0;
  detail::ShapeValues shape = law.default_shape();
  for (const Parameter& p : closure.parameters()) {
    if (p.name == "A") A = p.value;
    for (std::size_t i = 0; i < law.shape.size(); ++i) {
      if (p.name == law.shape[i].name) shape[i] = p.value;
    }
  }
  const auto& regularization = closure.regularization();
  const bool past_cap = regularization && c > regularization->c_cap;
  const double at = past_cap ? regularization->c_cap : c;
  if (!std::isfinite(c) || c < 0.0 || (!past_cap && law.uses_c_star && c >= c_star)) {
    closure.evaluate(c);  // throws the domain error with its message
  }
  std::vector<double> gradient(k, 0.0);
  for (std::size_t j = 0; j < k; ++j) {
    const bool is_c_star = statistics.parameter_names[j] == "c_star";
    const LawDerivatives d = law.evaluate(at, c_star, A, shape);
    gradient[j] = is_c_star ? d.d_c_star : d.d_A;
    if (past_cap) {
      // Tangent continuation mu(cap) + mu'(cap) (c - cap): the slope's sensitivity by a
      // central difference in the parameter (relative step 1e-6: error ~1e-12 relative).
      const double h = 1e-6 * (is_c_star ? c_star : A);
      const auto slope = [&](double shift) {
        return is_c_star ? law.evaluate(at, c_star + shift, A, shape).d_c
                         : law.evaluate(at, c_star, A + shift, shape).d_c;
      };
      gradient[j] += (slope(h) - slope(-h)) / (2.0 * h) * (c - at);
    }
  }
  double variance = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) variance += gradient[i] * statistics.covariance[i * k + j] * gradient[j];
  }
  return std::sqrt(std::max(variance, 0.0));
}

}  // namespace suspension::closure
