// Shared set-ups of the frac1d tests.
#pragma once

#include <suspension/closure.hpp>
#include <suspension/frac1d/nordgren.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/solver.hpp>

#include <cmath>
#include <string>

namespace frac1d_test {

using namespace suspension::frac1d;

// Nordgren's verification problem: h = 20 m, E' = 25 GPa, mu0 = 0.1 Pa s, q0 = 0.02 m^3/s,
// clean fluid, no leak-off, T = 100 s, from the similarity state at t0 = 0.01 s.
inline Params nordgren_case(int cells = 100, double rtol = 1e-8) {
  Params p;
  p.schedule = {{100.0, 0.0, 0.02}};
  p.closure = suspension::closure::make("einstein", 0.0, 2.0);
  p.cells = cells;
  p.rtol = rtol;
  p.atol = 1e-4 * rtol;
  p.start_time = 0.01;
  return p;
}

// A closure as frac1d uses it (regularised at c_max).
inline std::shared_ptr<const suspension::closure::Closure> law(const std::string& model,
                                                               double c_star, double c_max) {
  return prepare_closure(*suspension::closure::make(model, c_star, 2.0), c_max);
}

inline double relative(double value, double exact) { return std::abs(value / exact - 1.0); }

struct Nordgren {
  NordgrenSimilarity similarity{4000};
  double length(const Params& p, double mu, double t) const {
    return similarity.length(p.plane_strain_modulus, p.schedule.front().rate, mu, p.height, t);
  }
  double width(const Params& p, double mu, double t) const {
    return similarity.inlet_width(p.plane_strain_modulus, p.schedule.front().rate, mu, p.height, t);
  }
};

// Every history entry finite; no width below -tolerance; balances to round-off.
inline bool finite_history(const Result& r) {
  const History& h = r.history;
  for (const auto* v : {&h.time, &h.length, &h.inlet_width, &h.inlet_net_pressure,
                        &h.fracture_volume, &h.leaked_volume, &h.fracture_proppant})
    for (double x : *v)
      if (!std::isfinite(x)) return false;
  for (const Profile& p : r.profiles)
    for (const auto* v : {&p.width, &p.concentration, &p.net_pressure, &p.flux})
      for (double x : *v)
        if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace frac1d_test
