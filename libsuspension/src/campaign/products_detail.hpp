// Small pieces the campaign's product writers share (products.cpp, figure3.cpp); internal.
#pragma once

#include <suspension/closure.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace suspension::campaign::detail {

// A fitted law on the grid c = end * i / intervals, i = 0 ... intervals, ending early where
// the law cannot be evaluated in double precision (Mooney's exp(A c / (1 - c/c*)) overflows
// a little below c*; plots and the curve datasets must survive that).
inline void sample_curve(const closure::Closure& law, double end, int intervals, std::vector<double>& cs,
                  std::vector<double>& mus) {
  for (int i = 0; i <= intervals; ++i) {
    const double c = end * i / intervals;
    double mu = 0;
    try {
      mu = law.relative_viscosity(c);
    } catch (const closure::DomainError&) {
      return;
    }
    cs.push_back(c);
    mus.push_back(mu);
  }
}

inline std::string g(double v, int precision = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
  return buffer;
}

}  // namespace suspension::campaign::detail
