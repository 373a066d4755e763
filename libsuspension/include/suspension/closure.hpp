// Viscosity closures of a fluid-proppant slurry: mu_s(c) = mu0 * mu_r(c).
//
// The relative viscosity mu_r and its derivative dmu_r/dc for the laws of the seed
// paper (Kuzkin, Krivtsov & Linkov, arXiv:1310.2720):
//   einstein            mu_r = 1 + A c                                  eq. (1)
//   mooney              mu_r = exp(A c / (1 - c/c*))                    eq. (2)
//   maron-pierce        mu_r = (1 - c/c*)^-2                            eq. (3)
//   krieger-dougherty   mu_r = (1 - c/c*)^(-A c*)                       eq. (4)
//   eilers              mu_r = (1 + (A/2) c / (1 - c/c*))^2             (GEOS, c* = 0.6)
//   tabulated           monotone interpolation of a measured mu_r(c) table
// A = 2 in 2D, 5/2 in 3D. c is the solid volume (area) fraction.
//
// Edges (see libsuspension/src/closure/README.md for the full contract):
//   c < 0 or NaN                         -> suspension::Error (always)
//   c >= c* (or past the table) and no regularisation -> suspension::Error
//   with Regularization{c_cap}: for c > c_cap (c_cap < c*) the law is continued by a
//   documented C1 extension, finite and smooth for every c >= 0.
// The C API (suspension/closure.h) is a thin layer over this one.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace suspension::closure {

enum class Dimension { two = 2, three = 3 };
// The Einstein coefficient of a dimension: 2 in 2D, 5/2 in 3D.
double einstein_coefficient(Dimension d);

struct Value {
  double relative_viscosity;  // mu_r = mu_s / mu0, dimensionless
  double derivative;          // d mu_r / dc, dimensionless
};

// Continuation of a law past c_cap < c* so that fracture solvers get a finite, C1 law.
struct Regularization {
  double c_cap;  // the law is exact on [0, c_cap]; continued past it
};

class Closure {
 public:
  virtual ~Closure() = default;
  // mu_r and dmu_r/dc at c. Throws suspension::Error for c < 0, NaN, or c outside the
  // domain when not regularised.
  Value evaluate(double c) const;
  double relative_viscosity(double c) const { return evaluate(c).relative_viscosity; }

  virtual std::string model() const = 0;         // "maron-pierce", ...
  virtual double critical_concentration() const = 0;  // c* (table: its last c), +inf for einstein
  virtual double einstein_coefficient() const = 0;    // A (table: its initial slope)
  const std::optional<Regularization>& regularization() const { return regularization_; }
  // Largest c evaluated without error (c* exclusive, or +inf when regularised).
  double domain_end() const;

  // Copy with a regularisation above c_cap (must be in (0, c*)). Throws on a bad cap.
  std::unique_ptr<Closure> regularized(double c_cap) const;
  virtual std::unique_ptr<Closure> clone() const = 0;

 protected:
  // The law itself on its own domain [0, c*): no edge handling needed here.
  virtual Value evaluate_law(double c) const = 0;
  std::optional<Regularization> regularization_;
};

// Build a closure by model name: "einstein", "mooney", "maron-pierce",
// "krieger-dougherty", "eilers". c_star is ignored by einstein. Throws
// suspension::InputError (key "model", "c_star" or "A") on bad arguments.
std::unique_ptr<Closure> make(const std::string& model, double c_star, double A);

// Tabulated closure: monotone cubic (PCHIP) interpolation of log mu_r over c.
// c strictly increasing, starting at 0 with mu_r(0) = 1 (within 1e-12, else rescaled is
// NOT done: it is an error), mu_r non-decreasing. Past the last c: error, or the
// regularisation continues it.
std::unique_ptr<Closure> make_tabulated(std::vector<double> c, std::vector<double> mu_r);

// Everything a closure file holds besides the law itself.
struct FitStatistics {
  double chi2 = 0, chi2_per_dof = 0, aic = 0, bic = 0;
  int points = 0, dof = 0;
  std::vector<std::string> parameter_names;      // "c_star", "A"
  std::vector<double> parameter_values;
  std::vector<double> parameter_stderr;
  std::vector<double> ci_low, ci_high;           // bootstrap 95% interval per parameter
};
struct Provenance {
  std::string table;   // the table it was fitted to (path or name)
  std::string commit;  // software commit
  std::string date;    // ISO 8601 UTC
  std::string notes;
};
struct ClosureFile {
  std::unique_ptr<Closure> closure;
  double mu0 = 1.0;                 // base fluid viscosity
  std::string mu0_units = "Pa s";   // units of mu0 as written in the file
  Dimension dimension = Dimension::two;
  std::optional<FitStatistics> fit;
  Provenance provenance;
};

// Read and validate a closure file (YAML). Errors name the file, key, value, range.
ClosureFile load(const std::filesystem::path& path);
// Write a closure file atomically.
void save(const ClosureFile& file, const std::filesystem::path& path);

}  // namespace suspension::closure
