// Eq. (6): constants of the spline pair force (its closed-form potential is inline in the header).
#include <suspension/core/error.hpp>
#include <suspension/interactions/spline_pair.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace suspension::interactions {

SplinePair::Params SplinePair::make(double distance, double force, double cutoff_ratio) {
  const double b_ratio = std::pow(13.0 / 7.0, 1.0 / 6.0);
  if (!(distance > 0) || !(force > 0) || !(cutoff_ratio > b_ratio)) {
    throw Error("spline pair (6): need a > 0, f > 0 and a_cut/a > (13/7)^(1/6) = 1.109 (got a = " +
                std::to_string(distance) + ", f = " + std::to_string(force) +
                ", a_cut/a = " + std::to_string(cutoff_ratio) + ")");
  }
  Params p;
  p.distance = distance;
  p.force = force;
  p.cutoff_ratio = cutoff_ratio;
  p.a2 = distance * distance;
  p.b2 = b_ratio * b_ratio * p.a2;
  p.cutoff2 = cutoff_ratio * cutoff_ratio * p.a2;
  p.inv_spline_width = 1.0 / (p.cutoff2 - p.b2);
  p.f_over_a = force / distance;
  p.tau_b = b_ratio * b_ratio;
  p.tau_c = cutoff_ratio * cutoff_ratio;
  // k(tau) = 1 - 2 u^2 + u^4, u = (tau - beta)/D, expanded in powers of tau.
  const double beta = p.tau_b, d2 = (p.tau_c - p.tau_b) * (p.tau_c - p.tau_b), d4 = d2 * d2;
  p.kappa[0] = 1.0 - 2.0 * beta * beta / d2 + beta * beta * beta * beta / d4;
  p.kappa[1] = 4.0 * beta / d2 - 4.0 * beta * beta * beta / d4;
  p.kappa[2] = -2.0 / d2 + 6.0 * beta * beta / d4;
  p.kappa[3] = -4.0 * beta / d4;
  p.kappa[4] = 1.0 / d4;
  // P(tau) = sum_n kappa_n (tau^(n-6)/(n-6) - tau^(n-3)/(n-3)), the n = 3 term of the second
  // sum ln tau: with s = 1/tau, a polynomial in s plus c_tau tau + c_ln ln tau.
  const double* k = p.kappa;
  p.power[6] = -k[0] / 6.0;
  p.power[5] = -k[1] / 5.0;
  p.power[4] = -k[2] / 4.0;
  p.power[3] = (k[0] - k[3]) / 3.0;
  p.power[2] = (k[1] - k[4]) / 2.0;
  p.power[1] = k[2];
  p.tau_coefficient = -k[4];
  p.log_coefficient = -k[3];
  p.fa = force * distance;
  p.half_fa = 0.5 * p.fa;
  p.b3 = 1.0 / (p.tau_b * p.tau_b * p.tau_b);
  p.b6 = p.b3 * p.b3;
  // P(tau_c) and U(b) once here, from r^2 as energy() computes s and tau (so U(a_cut) = 0
  // up to rounding of the same numbers).
  auto primitive_at = [&](double r2) { return SplinePair::primitive(p, p.a2 / r2, r2 / p.a2); };
  p.primitive_at_cutoff = primitive_at(p.cutoff2);
  p.energy_at_b = 0.5 * (p.primitive_at_cutoff - primitive_at(p.b2));
  // energy() takes the spline branch where fl(r^2 / a^2) >= tau_b, a rounded quotient that
  // grows monotonically with r^2: the branch is r^2 >= the least such double, found by
  // stepping from b^2 (within an ulp or two of it).
  double t = p.b2;
  while (!(t / p.a2 >= p.tau_b)) t = std::nextafter(t, std::numeric_limits<double>::infinity());
  while (std::nextafter(t, 0.0) / p.a2 >= p.tau_b) t = std::nextafter(t, 0.0);
  p.spline_branch2 = t;
  return p;
}

RepulsivePair::Params RepulsivePair::make(double distance, double force) {
  if (!(distance > 0) || !(force > 0)) {
    throw Error("repulsive pair: need a > 0 and f > 0");
  }
  Params p;
  p.distance = distance;
  p.force = force;
  p.a2 = distance * distance;
  p.f_over_a = force / distance;
  p.fa = force * distance;
  return p;
}

}  // namespace suspension::interactions
