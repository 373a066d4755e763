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
//   c < 0, NaN or +-inf                  -> DomainError (always)
//   c >= c* (or past the table) and no regularisation -> DomainError
//   with Regularization{c_cap}: for c > c_cap (c_cap < c*) the law is continued by its
//   tangent line at c_cap, mu_r(c) = mu_r(c_cap) + mu_r'(c_cap) (c - c_cap): finite,
//   increasing and C1 for every c >= 0, with the slope bounded by mu_r'(c_cap).
// The C API (suspension/closure.h) is a thin layer over this one; fitting is in fit.hpp.
//
// Thread safety: a Closure is immutable after construction; evaluate() may be called
// from any number of threads at once.
#pragma once

#include <suspension/closure_export.h>
#include <suspension/common/error.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace suspension::closure {

enum class Dimension { two = 2, three = 3 };
// The Einstein coefficient of a dimension: 2 in 2D, 5/2 in 3D.
SUSPENSION_CLOSURE_API double einstein_coefficient(Dimension d);
// "2D" / "3D".
SUSPENSION_CLOSURE_API std::string to_string(Dimension d);

// Thrown by Closure::evaluate for a concentration outside the closure's domain (c < 0,
// not finite, or at/past c* without a regularisation). A fracture solver may catch it
// specifically (e.g. to cut its time step); it is a suspension::Error like all others.
class SUSPENSION_CLOSURE_API DomainError : public Error {
 public:
  using Error::Error;
};

struct Value {
  double relative_viscosity;  // mu_r = mu_s / mu0, dimensionless
  double derivative;          // d mu_r / dc, dimensionless
};

// Continuation of a law past c_cap < c* so that fracture solvers get a finite, C1 law.
struct Regularization {
  double c_cap;  // the law is exact on [0, c_cap]; continued by its tangent line past it
};

// A named parameter of a law, e.g. {"c_star", 0.77} (dimensionless).
struct Parameter {
  std::string name;
  double value;
};

class SUSPENSION_CLOSURE_API Closure {
 public:
  virtual ~Closure() = default;
  // mu_r and dmu_r/dc at c. Throws DomainError for c < 0, NaN, inf, or c outside the
  // domain when not regularised.
  Value evaluate(double c) const;
  double relative_viscosity(double c) const { return evaluate(c).relative_viscosity; }

  virtual std::string model() const = 0;              // "maron-pierce", ...
  virtual double critical_concentration() const = 0;  // c* (table: its last c), +inf for einstein
  // The intrinsic viscosity [mu] = dmu_r/dc at c = 0. For einstein, mooney,
  // krieger-dougherty and eilers this is their parameter A; maron-pierce has no A and
  // gives 2/c*; a table gives its interpolated initial slope.
  virtual double einstein_coefficient() const = 0;
  // The law's own parameters as written in a closure file: einstein {A}; maron-pierce
  // {c_star}; mooney, krieger-dougherty, eilers {c_star, A}; tabulated {} (see table()).
  virtual std::vector<Parameter> parameters() const = 0;
  const std::optional<Regularization>& regularization() const { return regularization_; }
  // Supremum of the domain evaluated without error: c* for the analytic laws (excluded),
  // the last tabulated c (included), +inf when regularised.
  double domain_end() const;

  // Copy with a regularisation above c_cap. c_cap must be finite, > 0 and inside the
  // law's domain (< c*, or <= the last tabulated c). Replaces an earlier regularisation.
  // Throws InputError (key "c_cap") on a bad cap.
  std::unique_ptr<Closure> regularized(double c_cap) const;
  virtual std::unique_ptr<Closure> clone() const = 0;

 protected:
  Closure() = default;
  Closure(const Closure&) = default;
  Closure& operator=(const Closure&) = default;
  // The law itself on its own domain: no edge handling needed here.
  virtual Value evaluate_law(double c) const = 0;
  // True when c (>= 0, finite) is inside the law's own domain.
  virtual bool in_law_domain(double c) const = 0;
  std::optional<Regularization> regularization_;

 private:
  Value cap_{1.0, 0.0};  // the law at c_cap, the start of the tangent continuation
};

// The names make() accepts, in the paper's order:
// einstein, mooney, maron-pierce, krieger-dougherty, eilers.
SUSPENSION_CLOSURE_API const std::vector<std::string>& analytic_models();

// Build a closure by model name: "einstein", "mooney", "maron-pierce",
// "krieger-dougherty", "eilers". c_star is ignored by einstein, A by maron-pierce.
// Throws suspension::InputError (key "model", "c_star" or "A") on bad arguments:
// c_star must be finite and > 0, A finite and > 0 where the law uses them.
SUSPENSION_CLOSURE_API std::unique_ptr<Closure> make(const std::string& model, double c_star,
                                                     double A);

// Tabulated closure: monotone cubic (PCHIP, Fritsch-Butland slopes) interpolation of
// log mu_r over c. At least 2 points; c strictly increasing, starting at exactly 0 with
// mu_r(0) = 1 (within 1e-12; the table is not rescaled, a mismatch is an error), mu_r
// finite and non-decreasing. The domain is [0, last c]; past it: DomainError, or the
// regularisation continues it. Throws InputError (key "table.c" / "table.mu_r").
SUSPENSION_CLOSURE_API std::unique_ptr<Closure> make_tabulated(std::vector<double> c,
                                                               std::vector<double> mu_r);
// The nodes of a tabulated closure (empty vectors for an analytic one).
struct Table {
  std::vector<double> c, mu_r;
};
SUSPENSION_CLOSURE_API Table table(const Closure& closure);

// Everything a closure file holds besides the law itself.
struct FitStatistics {
  double chi2 = 0, chi2_per_dof = 0, aic = 0, aicc = 0, bic = 0;
  int points = 0, dof = 0;
  std::vector<std::string> parameter_names;      // "c_star", "A"
  std::vector<double> parameter_values;
  std::vector<double> parameter_stderr;          // from the covariance (see fit.hpp)
  std::vector<double> ci_low, ci_high;           // bootstrap interval per parameter
  std::vector<double> covariance;                // row-major k x k (k = parameters)
  double confidence = 0.95;                      // of [ci_low, ci_high]
  int bootstrap_samples = 0;                     // successful bootstrap refits
  long long seed = 0;                            // of the bootstrap
  bool errors_scaled = false;                    // covariance scaled by chi2/dof
  std::string criterion;                         // "aicc", "aic" or "bic": how ranked
  int rank = 0;                                  // 1 = best of the models fitted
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
SUSPENSION_CLOSURE_API ClosureFile load(const std::filesystem::path& path);
// The same from YAML text; `name` stands for the file in error messages.
SUSPENSION_CLOSURE_API ClosureFile load_string(const std::string& yaml_text,
                                               const std::string& name);
// The YAML text save() writes (doubles with round-trip precision, units in comments).
SUSPENSION_CLOSURE_API std::string to_yaml(const ClosureFile& file);
// Write a closure file atomically (temporary file + rename).
SUSPENSION_CLOSURE_API void save(const ClosureFile& file, const std::filesystem::path& path);

}  // namespace suspension::closure
