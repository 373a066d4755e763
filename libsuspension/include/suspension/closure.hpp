// Viscosity closures of a fluid-proppant slurry: mu_s(c) = mu0 * mu_r(c).
//
// The relative viscosity mu_r and its derivative dmu_r/dc for the laws of the seed
// paper (Kuzkin, Krivtsov & Linkov, arXiv:1310.2720):
//   einstein            mu_r = 1 + A c                                  eq. (1)
//   mooney              mu_r = exp(A c / (1 - c/c*))                    eq. (2)
//   maron-pierce        mu_r = (1 - c/c*)^-2                            eq. (3)
//   krieger-dougherty   mu_r = (1 - c/c*)^(-A c*)                       eq. (4)
//   eilers              mu_r = (1 + (A/2) c / (1 - c/c*))^2             (GEOS, c* = 0.6)
//   thomas              mu_r = 1 + 2.5c + 10.05c^2 + 0.00273 e^(16.6c)  (Thomas 1965; OpenFOAM)
//   zarraga             mu_r = e^(-2.34c) (1 - c/c*)^-3                 (Zarraga et al. 2000, c* 0.62)
//   boyer               mu_r = 1 + (5/2)c/(1 - c/c*) + mu_c (c/(c* - c))^2,
//                       mu_c = mu1 + (mu2 - mu1)/(1 + I0/J), J = (c*/c - 1)^2
//                                                  (Boyer et al. 2011, c* 0.585; Dontsov-Peirce)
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
#include <suspension/core/error.hpp>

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

// A law and its derivatives at one c: the value, d/dc, and the sensitivities to its
// parameters d/dc* and d/dA (0 for a parameter the law does not have). Used by the fit's
// Jacobian, and by anyone propagating the uncertainty of c* into mu_r.
struct LawDerivatives {
  double value;    // mu_r
  double d_c;      // d mu_r / dc
  double d_c_star; // d mu_r / dc*
  double d_A;      // d mu_r / dA
};
// Throws like make() for a bad model or parameters and DomainError for c outside [0, c*).
// boyer is evaluated at its published mu1, mu2, I0 (those are never fitted).
SUSPENSION_CLOSURE_API LawDerivatives law_derivatives(const std::string& model, double c,
                                                      double c_star, double A);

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

// The names make() accepts: the paper's order (einstein, mooney, maron-pierce,
// krieger-dougherty), then eilers (GEOS) and the laws of other codes (thomas, zarraga, boyer).
SUSPENSION_CLOSURE_API const std::vector<std::string>& analytic_models();
// The models fit_models() fits when none are named: einstein, mooney, maron-pierce,
// krieger-dougherty, eilers (the laws with a free c* or A fitted to 2D tables so far; the
// 3D laws of other codes are fitted only when named).
SUSPENSION_CLOSURE_API const std::vector<std::string>& default_fit_models();

// Build a closure by model name (analytic_models()). c_star is ignored by einstein and
// thomas, A by all but einstein, mooney, krieger-dougherty and eilers; boyer's mu1, mu2, I0
// take their published values. Throws suspension::InputError (key "model", "c_star" or "A")
// on bad arguments: c_star must be finite and > 0, A finite and > 0 where the law uses them.
SUSPENSION_CLOSURE_API std::unique_ptr<Closure> make(const std::string& model, double c_star,
                                                     double A);
// The same with named parameters ({"c_star", 0.6}, {"A", 2.5}, {"mu1", 0.3}, ...). A parameter
// not given takes its default (parameter_defaults); one without a default (c_star of the
// paper's laws and eilers) is required. Unknown names are InputErrors listing the allowed.
SUSPENSION_CLOSURE_API std::unique_ptr<Closure> make(const std::string& model,
                                                     const std::vector<Parameter>& parameters,
                                                     Dimension dimension = Dimension::two);
// The parameters of a model, in closure-file order, with their defaults (NaN: required):
// c_star (zarraga 0.62, boyer 0.585), A (einstein_coefficient(dimension)), boyer's mu1 0.32,
// mu2 0.7, I0 0.005. Throws InputError for an unknown model.
SUSPENSION_CLOSURE_API std::vector<Parameter> parameter_defaults(const std::string& model,
                                                                 Dimension dimension = Dimension::two);
// The dimension a model's constants belong to: 3D for thomas, zarraga and boyer (measured on
// spheres), 2D for the others (the paper's; their A states the dimension). Also the dimension
// of a closure made by name through the C API.
SUSPENSION_CLOSURE_API Dimension model_dimension(const std::string& model);

// Where a closure holds: [lo, hi] of c. A closure made by name holds on its law's domain
// [0, c*) (hi = c*, excluded; +inf for einstein and thomas, which have no c*: the library
// claims no bound it does not know); a table on [0, last c]. A closure file may state a
// narrower range (the span of the data it was fitted to): ClosureFile::valid_range.
struct ValidRange {
  double lo = 0.0, hi = 0.0;
  bool contains(double c) const { return c >= lo && c <= hi; }
};
SUSPENSION_CLOSURE_API ValidRange valid_range(const Closure& closure);

// Which concentration a closure's c is: the nominal (placed) solid fraction, or the
// effective one (the hydrodynamic size of the particles; see tables/README.md).
enum class ConcentrationAxis { nominal, effective };
SUSPENSION_CLOSURE_API std::string to_string(ConcentrationAxis axis);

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
  std::vector<double> parameter_systematic;      // systematic error per parameter (NaN: unknown)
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
  ConcentrationAxis concentration_axis = ConcentrationAxis::nominal;
  std::optional<ValidRange> valid_range;  // absent: the law's domain (valid_range(Closure))
  std::optional<FitStatistics> fit;
  Provenance provenance;
};
// The file's valid range, or the closure's own when the file states none.
SUSPENSION_CLOSURE_API ValidRange valid_range(const ClosureFile& file);

// Statistics of a fit that disagree with each other beyond what writing them with 12
// significant digits explains (chi2_per_dof vs chi2/dof, aic vs chi2 + 2k, aicc, bic,
// stderr vs sqrt of the covariance diagonal), one message per disagreement; empty when
// consistent. load() already rejects disagreements beyond 1 % (they cannot be rounding);
// `suspension closure eval` prints these, smaller ones (a hand-rounded file).
SUSPENSION_CLOSURE_API std::vector<std::string> fit_inconsistencies(const FitStatistics& fit);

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
