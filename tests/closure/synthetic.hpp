// Synthetic tables for the fit tests: a law sampled at c_i plus Gaussian noise of known
// standard deviation sigma_i = relative * mu_r(c_i).
#pragma once

#include <suspension/closure.hpp>
#include <suspension/fit.hpp>

#include <random>

namespace suspension::closure::testing {

inline FitData synthetic(const Closure& law, const std::vector<double>& c, double relative,
                         std::mt19937_64& engine, double noise_factor = 1.0) {
  std::normal_distribution<double> normal(0.0, 1.0);
  FitData data;
  data.source = "synthetic " + law.model();
  for (double x : c) {
    const double mu = law.relative_viscosity(x);
    data.c.push_back(x);
    data.sigma.push_back(relative * mu);
    data.mu_r.push_back(mu + noise_factor * relative * mu * normal(engine));
  }
  return data;
}

inline std::vector<double> grid(double step, double end) {
  std::vector<double> c;
  for (int i = 1; step * i <= end + 1e-12; ++i) c.push_back(step * i);
  return c;
}

}  // namespace suspension::closure::testing
