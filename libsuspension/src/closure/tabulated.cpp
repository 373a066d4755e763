// Tabulated closure: a measured mu_r(c) table used directly, by monotone cubic Hermite
// interpolation (PCHIP) of y = ln mu_r over c.
//
// Why ln mu_r: mu_r spans decades near c* while ln mu_r is close to linear in c for the
// laws of the paper, so a cubic in ln mu_r follows them with far smaller error than a cubic
// in mu_r, and mu_r = exp(y) stays positive. Why PCHIP: a non-decreasing table gives a
// non-decreasing, C1 closure (no overshoot between nodes, unlike a cubic spline).
//
// Slopes (Fritsch & Butland 1984, the form of Fritsch & Carlson 1980 used by MATLAB's and
// SciPy's pchip), with h_k = c_{k+1} - c_k and secants d_k = (y_{k+1} - y_k)/h_k:
//   interior: m_k = 0 if d_{k-1} d_k <= 0, else the weighted harmonic mean
//             (w1 + w2) / (w1/d_{k-1} + w2/d_k), w1 = 2h_k + h_{k-1}, w2 = h_k + 2h_{k-1};
//   ends:     the three-point one-sided formula, set to 0 if its sign differs from the
//             secant's and limited to 3 |secant| if the secants change sign;
//   two nodes: the secant (linear in ln mu_r).
// On [c_k, c_{k+1}], t = (c - c_k)/h_k: y = h00 y_k + h10 h m_k + h01 y_{k+1} + h11 h m_{k+1}
// and mu_r = exp(y), dmu_r/dc = mu_r dy/dc.
#include <suspension/closure.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "format.hpp"
#include "tabulated.hpp"

namespace suspension::closure {
namespace {


class TabulatedClosure final : public Closure {
 public:
  TabulatedClosure(std::vector<double> c, std::vector<double> mu_r, const std::string& file)
      : c_(std::move(c)), mu_r_(std::move(mu_r)) {
    validate(file);
    y_.resize(c_.size());
    for (std::size_t k = 0; k < c_.size(); ++k) y_[k] = std::log(mu_r_[k]);
    compute_slopes();
  }

  std::string model() const override { return "tabulated"; }
  double critical_concentration() const override { return c_.back(); }
  double einstein_coefficient() const override { return slope_[0]; }  // mu_r(0) = 1
  std::vector<Parameter> parameters() const override { return {}; }
  std::unique_ptr<Closure> clone() const override {
    return std::make_unique<TabulatedClosure>(*this);
  }
  const std::vector<double>& nodes() const { return c_; }
  const std::vector<double>& values() const { return mu_r_; }

 protected:
  bool in_law_domain(double c) const override { return c <= c_.back(); }

  Value evaluate_law(double c) const override {
    // Interval k with c_k <= c <= c_{k+1} (the last interval includes its right end).
    const auto upper = std::upper_bound(c_.begin(), c_.end(), c);
    std::size_t k = static_cast<std::size_t>(upper - c_.begin());
    k = std::min(k == 0 ? 0 : k - 1, c_.size() - 2);
    const double h = c_[k + 1] - c_[k];
    const double t = (c - c_[k]) / h;
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
    const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    const double y = h00 * y_[k] + h10 * h * slope_[k] + h01 * y_[k + 1] + h11 * h * slope_[k + 1];
    // dy/dc = (d/dt)/h
    const double dh00 = 6 * t2 - 6 * t, dh10 = 3 * t2 - 4 * t + 1;
    const double dh01 = -6 * t2 + 6 * t, dh11 = 3 * t2 - 2 * t;
    const double dy = (dh00 * y_[k] + dh01 * y_[k + 1]) / h + dh10 * slope_[k] + dh11 * slope_[k + 1];
    const double mu = std::exp(y);
    return {mu, mu * dy};
  }

 private:
  void validate(const std::string& file) const {
    const auto bad_table = [&file](const std::string& key, std::size_t index, double value,
                                   const std::string& allowed, const std::string& problem) {
      throw InputError(file, key + "[" + std::to_string(index) + "]",
                       detail::format_number(value), allowed, problem);
    };
    if (c_.size() != mu_r_.size()) {
      throw InputError(file, "table.mu_r", std::to_string(mu_r_.size()) + " values",
                       std::to_string(c_.size()) + " values (one per c)",
                       "does not match the length of table.c");
    }
    if (c_.size() < 2) {
      throw InputError(file, "table.c", std::to_string(c_.size()) + " values",
                       "at least 2 points", "is too short");
    }
    if (c_[0] != 0.0) bad_table("table.c", 0, c_[0], "exactly 0", "must start the table at 0");
    for (std::size_t k = 0; k < c_.size(); ++k) {
      if (!std::isfinite(c_[k]) || c_[k] >= 1.0) {
        bad_table("table.c", k, c_[k], "[0, 1)", "is not a concentration");
      }
      if (k > 0 && !(c_[k] > c_[k - 1])) {
        bad_table("table.c", k, c_[k], "> " + detail::format_number(c_[k - 1]),
                  "is not strictly increasing");
      }
      if (!std::isfinite(mu_r_[k]) || mu_r_[k] <= 0.0) {
        bad_table("table.mu_r", k, mu_r_[k], "(0, inf)", "is not a positive viscosity");
      }
      if (k > 0 && mu_r_[k] < mu_r_[k - 1]) {
        bad_table("table.mu_r", k, mu_r_[k], ">= " + detail::format_number(mu_r_[k - 1]),
                  "decreases (a tabulated closure must be non-decreasing; fit a model to "
                  "noisy data instead)");
      }
    }
    if (std::fabs(mu_r_[0] - 1.0) > 1e-12) {
      bad_table("table.mu_r", 0, mu_r_[0], "1 (within 1e-12)",
                "is not 1 (mu_r = mu_s/mu0 is 1 for the pure fluid; divide the table by it)");
    }
  }

  void compute_slopes() {
    const std::size_t n = c_.size();
    std::vector<double> h(n - 1), secant(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      h[k] = c_[k + 1] - c_[k];
      secant[k] = (y_[k + 1] - y_[k]) / h[k];
    }
    slope_.assign(n, 0.0);
    if (n == 2) {
      slope_[0] = slope_[1] = secant[0];
      return;
    }
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (secant[k - 1] * secant[k] <= 0.0) continue;  // flat or extremum: slope 0
      const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
      slope_[k] = (w1 + w2) / (w1 / secant[k - 1] + w2 / secant[k]);
    }
    slope_[0] = end_slope(h[0], h[1], secant[0], secant[1]);
    slope_[n - 1] = end_slope(h[n - 2], h[n - 3], secant[n - 2], secant[n - 3]);
  }

  // One-sided three-point slope at an end, made shape preserving.
  static double end_slope(double h0, double h1, double d0, double d1) {
    double m = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (m * d0 <= 0.0) return 0.0;
    if (d0 * d1 <= 0.0 && std::fabs(m) > 3 * std::fabs(d0)) m = 3 * d0;
    return m;
  }

  std::vector<double> c_, mu_r_, y_, slope_;
};

}  // namespace

std::unique_ptr<Closure> make_tabulated(std::vector<double> c, std::vector<double> mu_r) {
  return detail::make_tabulated(std::move(c), std::move(mu_r), "<arguments>");
}

namespace detail {
std::unique_ptr<Closure> make_tabulated(std::vector<double> c, std::vector<double> mu_r,
                                        const std::string& file) {
  return std::make_unique<TabulatedClosure>(std::move(c), std::move(mu_r), file);
}
}  // namespace detail

Table table(const Closure& closure) {
  if (const auto* tabulated = dynamic_cast<const TabulatedClosure*>(&closure)) {
    return {tabulated->nodes(), tabulated->values()};
  }
  return {};
}

}  // namespace suspension::closure
