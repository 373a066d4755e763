// Incomplete gamma, chi-squared and normal distribution functions (distributions.hpp).
#include <suspension/analysis/distributions.hpp>

#include <cassert>
#include <cmath>
#include <limits>

#include <suspension/core/error.hpp>

namespace suspension::analysis {
namespace {

constexpr double epsilon = 1e-15;
constexpr int max_iterations = 100000;

// P(a, x) by its power series x^a e^-x / Gamma(a+1) * sum_n x^n / ((a+1)...(a+n)),
// convergent for all x, fast for x < a + 1.
double gamma_p_series(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < max_iterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * epsilon) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) by the continued fraction of Gamma(a, x) (modified Lentz), fast for x > a + 1.
double gamma_q_continued_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < max_iterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < epsilon) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

void check_gamma_arguments(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0) || !std::isfinite(a))
    throw Error("regularized incomplete gamma: need a > 0 and x >= 0 (got a = " +
                std::to_string(a) + ", x = " + std::to_string(x) + ")");
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  check_gamma_arguments(a, x);
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  if (x < a + 1.0) return gamma_p_series(a, x);
  return 1.0 - gamma_q_continued_fraction(a, x);
}

double regularized_gamma_q(double a, double x) {
  check_gamma_arguments(a, x);
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  if (x < a + 1.0) return 1.0 - gamma_p_series(a, x);
  return gamma_q_continued_fraction(a, x);
}

double chi_squared_cdf(double x, double dof) {
  if (x <= 0.0) return 0.0;
  return regularized_gamma_p(0.5 * dof, 0.5 * x);
}

double chi_squared_survival(double x, double dof) {
  if (x <= 0.0) return 1.0;
  return regularized_gamma_q(0.5 * dof, 0.5 * x);
}

double chi_squared_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0))
    throw Error("chi_squared_quantile: need 0 < p < 1 and dof > 0 (got p = " +
                std::to_string(p) + ", dof = " + std::to_string(dof) + ")");
  // Bracket, then bisect: the CDF is monotonic, 200 halvings reach double precision.
  double lower = 0.0;
  double upper = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
  while (chi_squared_cdf(upper, dof) < p) upper *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (lower + upper);
    if (middle == lower || middle == upper) break;
    if (chi_squared_cdf(middle, dof) < p)
      lower = middle;
    else
      upper = middle;
  }
  return 0.5 * (lower + upper);
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace suspension::analysis
