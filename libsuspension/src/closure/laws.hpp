// The analytic viscosity laws, each written once: value, d/dc, d/dc*, d/dA.
//
// A law is a row of one table (laws()), used by the closures (closure.cpp), the fit's
// Jacobian (fit.cpp) and law_derivatives(). With x = c/c*, s = 1 - x, r = c/(c* - c):
//   einstein           mu = 1 + A c                               paper eq. (1)
//   mooney             mu = exp(A c / s)                          paper eq. (2)
//   maron-pierce       mu = s^-2                                  paper eq. (3)
//   krieger-dougherty  mu = s^(-A c*)                             paper eq. (4)
//   eilers             mu = (1 + (A/2) c / s)^2                   GEOS ProppantSlurryFluid
//   thomas             mu = 1 + 2.5 c + 10.05 c^2 + 0.00273 e^(16.6 c)   Thomas (1965), OpenFOAM
//   zarraga            mu = e^(-2.34 c) s^-3                      Zarraga, Hill & Leighton (2000)
//   boyer              mu = 1 + (5/2) c* r + mu_c r^2,  mu_c = mu1 + (mu2 - mu1)/(1 + I0 r^2)
//                                                                 Boyer, Guazzelli & Pouliquen (2011)
// (boyer's r^2 = 1/J with J = (c*/c - 1)^2, and c* r = c/s: the published form.)
// Internal to libsuspension_closure (hidden symbols).
#pragma once

#include <suspension/closure.hpp>

#include <array>
#include <string>
#include <vector>

namespace suspension::closure::detail {

// Fixed constants of a law that a closure file may set (boyer's mu1, mu2, I0); they are
// never fitted. At most three per law.
struct ShapeParameter {
  const char* name;
  double default_value;
  const char* comment;  // meaning and units, written into closure files
};
using ShapeValues = std::array<double, 3>;

struct Law {
  const char* name;
  bool uses_c_star;       // c* is a parameter (diverges at c = c*)
  bool uses_A;            // A is a parameter
  double default_c_star;  // NaN: c* must be given (the paper's laws, eilers)
  Dimension dimension;    // the dimension its constants belong to (a made-by-name closure's)
  std::vector<ShapeParameter> shape;
  // The law at 0 <= c < c* (callers check the domain); `shape` holds shape.size() values.
  LawDerivatives (*evaluate)(double c, double c_star, double A, const ShapeValues& shape);
  ShapeValues default_shape() const {
    ShapeValues values{};
    for (std::size_t i = 0; i < shape.size(); ++i) values[i] = shape[i].default_value;
    return values;
  }
};

// All analytic laws: the paper's order, then eilers and the laws of other codes.
const std::vector<Law>& laws();
// The law of a name; nullptr when unknown.
const Law* find_law(const std::string& name);
// Throws InputError(key "model") for an unknown name.
const Law& law_of(const std::string& name, const std::string& file = "<arguments>");

}  // namespace suspension::closure::detail
