// The few distribution functions the estimators need (chi-squared quantiles for
// Jonsson's blocking test and for goodness-of-fit p-values, the normal CDF for
// coverage checks).  Double precision, relative accuracy ~1e-12.
#pragma once

namespace suspension::analysis {

// Regularised lower incomplete gamma P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0
// (series for x < a + 1, Lentz continued fraction for Q = 1 - P otherwise).
double regularized_gamma_p(double a, double x);
// Q(a, x) = 1 - P(a, x), computed without cancellation for large x.
double regularized_gamma_q(double a, double x);

// Chi-squared with `dof` > 0 degrees of freedom: CDF, survival function (p-value of a
// goodness-of-fit statistic) and quantile (p in (0, 1), by bisection to full precision).
double chi_squared_cdf(double x, double dof);
double chi_squared_survival(double x, double dof);
double chi_squared_quantile(double p, double dof);

// Standard normal CDF.
double normal_cdf(double x);

}  // namespace suspension::analysis
