// The analytic viscosity laws, each written once: value, d/dc, d/dc*, d/dA.
//
// A law is a row of one table (laws()), used by the closures (analytic_closure.cpp),
// the fit's Jacobian (fit.cpp) and law_derivatives(). With x = c/c* and s = 1 - x:
//   einstein           mu = 1 + A c                               paper eq. (1)
//   mooney             mu = exp(A c / s)                          paper eq. (2)
//   maron-pierce       mu = s^-2                                  paper eq. (3)
//   krieger-dougherty  mu = s^(-A c*)                             paper eq. (4)
//   eilers             mu = (1 + (A/2) c / s)^2                   GEOS ProppantSlurryFluid
// Internal to libsuspension_closure (hidden symbols).
#pragma once

#include <suspension/fit.hpp>

#include <string>
#include <vector>

namespace suspension::closure::detail {

struct Law {
  const char* name;
  bool uses_c_star;  // c* is a parameter (diverges at c = c*)
  bool uses_A;       // A is a parameter
  // The law at 0 <= c < c* (callers check the domain).
  LawDerivatives (*evaluate)(double c, double c_star, double A);
};

// All analytic laws, in the paper's order.
const std::vector<Law>& laws();
// The law of a name; nullptr when unknown.
const Law* find_law(const std::string& name);
// Throws InputError(key "model") for an unknown name.
const Law& law_of(const std::string& name, const std::string& file = "<arguments>");

}  // namespace suspension::closure::detail
