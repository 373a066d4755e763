// The front's path l(t), kept so that Carter's leak-off rate 2 h C_L / sqrt(t - tau(x))
// knows tau(x), the time the front passed x (issue 4). l(t) is recorded at every accepted
// CVODE step; tau is the piecewise-linear inverse through those points, and within the
// step being taken the segment from the last accepted point (t_n, l_n) to the trial state
// (t, l) closes it (so tau(l) = t exactly at the moving tip).
//
// The leak-off integral of a cell is exact for a piecewise-linear tau:
//   int_a^b dx / sqrt(t - tau(x)) = 2 (b - a) / (sqrt(t - tau(a)) + sqrt(t - tau(b)))
// on each linear piece (no cancellation even when tau is flat), and integrable at the tip
// where t - tau -> 0.
#pragma once

#include <vector>

namespace suspension::frac1d {

class FrontHistory {
 public:
  // Record an accepted point; ignored unless both t and l advance.
  void append(double t, double l);
  bool empty() const { return time_.empty(); }
  double last_time() const { return time_.back(); }
  double last_length() const { return length_.back(); }

  // For cells with faces x[0] < x[1] < ... < x[n] (x[n] <= l), fill out[i] with
  // int_{x[i]}^{x[i+1]} dx / sqrt(t - tau(x)) [m/s^(1/2)], the trial point being (t, l).
  void leakoff_integrals(const std::vector<double>& faces, double t, double l,
                         std::vector<double>& out) const;
  // Closed form of the leaked volume per unit 2 h C_L:  int_0^l 2 sqrt(t - tau(x)) dx
  // (exact for the recorded path; a check on the integrated leaked volume).
  double leaked_volume_integral(double t, double l) const;

 private:
  std::vector<double> time_, length_;
};

}  // namespace suspension::frac1d
