#include "front_history.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace suspension::frac1d {

void FrontHistory::append(double t, double l) {
  if (!time_.empty() && (t <= time_.back() || l <= length_.back())) return;
  time_.push_back(t);
  length_.push_back(l);
}

namespace {

// The piecewise-linear path x -> tau through the recorded points plus the trial point.
struct Path {
  const std::vector<double>& x;
  const std::vector<double>& tau;
  double trial_x, trial_tau;
  bool with_trial;
  std::size_t size() const { return x.size() + (with_trial ? 1 : 0); }
  double xk(std::size_t k) const { return k < x.size() ? x[k] : trial_x; }
  double tk(std::size_t k) const { return k < x.size() ? tau[k] : trial_tau; }
};

}  // namespace

void FrontHistory::leakoff_integrals(const std::vector<double>& faces, double t, double l,
                                     std::vector<double>& out) const {
  assert(!time_.empty());
  const std::size_t cells = faces.size() - 1;
  out.assign(cells, 0.0);
  // The trial segment closes the path at (l, t); time is kept past the last point so the
  // segment has a positive slope even for a degenerate trial state.
  const bool with_trial = l > length_.back();
  const double trial_t = std::max(t, time_.back() + 1e-14 * std::max(1.0, std::abs(t)));
  const Path path{length_, time_, l, trial_t, with_trial};
  const double t_eval = with_trial ? trial_t : t;
  const auto root = [&](double tau) { return std::sqrt(std::max(t_eval - tau, 0.0)); };
  std::size_t k = 0;  // path segment [k, k+1] containing the current x
  const std::size_t last = path.size() - 1;
  const auto tau_at = [&](double xv) {
    while (k < last && path.xk(k + 1) < xv) ++k;
    if (k >= last) return path.tk(last);  // beyond the path: the front is there now
    const double x0 = path.xk(k), x1 = path.xk(k + 1);
    const double u = (xv - x0) / (x1 - x0);
    return path.tk(k) + std::clamp(u, 0.0, 1.0) * (path.tk(k + 1) - path.tk(k));
  };
  for (std::size_t i = 0; i < cells; ++i) {
    double a = faces[i];
    const double b = faces[i + 1];
    double ra = root(tau_at(a));
    double sum = 0.0;
    // break the cell at every path node inside it
    while (true) {
      const double next = (k < last) ? path.xk(k + 1) : b;
      const double end = std::min(next, b);
      const double re = root(tau_at(end));
      if (end > a && ra + re > 0.0) sum += 2.0 * (end - a) / (ra + re);
      a = end;
      ra = re;
      if (end >= b) break;
      if (k < last && path.xk(k + 1) <= end) ++k;
    }
    out[i] = sum;
  }
}

double FrontHistory::leaked_volume_integral(double t, double l) const {
  // int_0^l 2 sqrt(t - tau) dx, exact on each linear piece of tau:
  //   int sqrt(t - tau) dx = (2/3) dx (A + sqrt(A B) + B) / (sqrt(A) + sqrt(B)),
  // A, B = t - tau at the two ends (the cancellation-free form of (2/3)(A^1.5 - B^1.5)/s).
  const bool with_trial = l > length_.back();
  const Path path{length_, time_, l, t, with_trial};
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double x0 = path.xk(k), x1 = std::min(path.xk(k + 1), l);
    if (x1 <= x0) break;
    const double t1 = path.tk(k) + (x1 - x0) / (path.xk(k + 1) - x0) * (path.tk(k + 1) - path.tk(k));
    const double a = std::max(t - path.tk(k), 0.0), b = std::max(t - t1, 0.0);
    const double ra = std::sqrt(a), rb = std::sqrt(b);
    if (ra + rb > 0.0) total += 2.0 * (2.0 / 3.0) * (x1 - x0) * (a + ra * rb + b) / (ra + rb);
  }
  return total;
}

}  // namespace suspension::frac1d
