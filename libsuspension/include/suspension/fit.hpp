// Fitting viscosity closures to a measured mu_r(c) table, and ranking them.
//
// Weighted least squares: for a model f(c; p), p = (c*) or (c*, A) (einstein: () or (A)),
// minimise chi2(p) = sum_i ((mu_r_i - f(c_i; p)) / sigma_i)^2 by Levenberg-Marquardt with
// the analytic Jacobian df/dp, under c* > max_i c_i (the law must be finite at the data).
// Reported per model (see libsuspension/src/closure/README.md for the reasoning):
//   - standard errors sqrt(diag C), C = (J^T W J)^-1, W = diag(1/sigma^2): sigma is taken
//     as the absolute 1-sigma error of each point; with `scale_errors` C is multiplied by
//     chi2/dof (for tables whose sigma is known only up to a factor);
//   - a parametric-bootstrap percentile interval (fixed seed, portable generator);
//   - chi2/dof, AIC = chi2 + 2k, AICc = AIC + 2k(k+1)/(n-k-1), BIC = chi2 + k ln n
//     (-2 ln L up to the model-independent constant sum ln(2 pi sigma_i^2)).
// Models are ranked by AICc unless asked otherwise.
#pragma once

#include <suspension/closure.hpp>
#include <suspension/closure_export.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace suspension::closure {

// LawDerivatives and law_derivatives() (the Jacobian rows of every fit) are declared in
// closure.hpp: they belong to the law, not to the fit.

// The data to fit: mu_r_i +- sigma_i at c_i (sigma: absolute 1-sigma error, > 0).
// A point c = 0, mu_r = 1, sigma = 0 (the normalisation point of a table) is allowed and
// skipped: every law passes through it.
struct FitData {
  std::vector<double> c, mu_r, sigma;
  std::string source;  // where the data came from, for provenance ("table.csv")
};

// Read a table: CSV (columns c, mu_r, sigma in that order, or named by a header line with
// c, mu_r and sigma | mu_r_stderr | stderr; '#' comments; ',' ';' or blanks between
// values) or HDF5 (datasets <group>/c, <group>/mu_r, <group>/mu_r_stderr, group "/table"
// by default), chosen by the file's signature. Throws InputError naming file, line/column
// or dataset.
SUSPENSION_CLOSURE_API FitData read_table(const std::filesystem::path& path,
                                          const std::string& hdf5_group = "/table");

enum class Criterion { aicc, aic, bic };
SUSPENSION_CLOSURE_API std::string to_string(Criterion criterion);
// "aicc" | "aic" | "bic"; throws InputError otherwise.
SUSPENSION_CLOSURE_API Criterion criterion_from_string(const std::string& name);

struct FitOptions {
  Dimension dimension = Dimension::two;  // A = einstein_coefficient(dimension) when fixed
  double A = 0;                          // > 0: fixed A instead of the dimension's value
  bool fit_A = false;                    // also fit A (einstein, mooney, KD, eilers)
  bool scale_errors = false;             // C *= chi2/dof, bootstrap noise *= sqrt(chi2/dof)
  int bootstrap_samples = 1000;          // 0: no bootstrap interval
  std::uint64_t seed = 20131010;         // bootstrap seed
  double confidence = 0.95;              // of the bootstrap interval
  int max_iterations = 200;              // Levenberg-Marquardt iterations
  double c_star_max = 1.0e3;             // search bound for c* (mooney may run far)
  Criterion criterion = Criterion::aicc; // ranking
};

struct ModelFit {
  std::unique_ptr<Closure> closure;  // the fitted law
  FitStatistics statistics;
  bool converged = false;            // LM met its tolerance
  bool at_bound = false;             // c* ended at the search bound: errors meaningless
  int iterations = 0;
  int bootstrap_failures = 0;        // bootstrap refits that did not converge (dropped)
  std::string model() const { return closure ? closure->model() : std::string(); }
};

// Fit one model. Throws InputError for bad data (fewer points than parameters + 1,
// sigma <= 0, c outside [0, 1), mu_r <= 0) or options.
SUSPENSION_CLOSURE_API ModelFit fit_model(const std::string& model, const FitData& data,
                                          const FitOptions& options = {});
// Fit several models (default: all analytic ones) and rank them by options.criterion,
// best first; statistics.rank and statistics.criterion are set.
SUSPENSION_CLOSURE_API std::vector<ModelFit> fit_models(const FitData& data,
                                                        const FitOptions& options = {},
                                                        std::vector<std::string> models = {});
// The value of the ranking criterion of a fit.
SUSPENSION_CLOSURE_API double criterion_value(const FitStatistics& statistics,
                                              Criterion criterion);

// A plain-text report of ranked fits: one row per model (rank, chi2/dof, AIC, AICc, BIC,
// parameters +- stderr, bootstrap interval), then notes (at-bound, failures).
SUSPENSION_CLOSURE_API std::string fit_report(const std::vector<ModelFit>& fits,
                                              const FitData& data, const FitOptions& options);

// mu_r's standard error at c propagated from the fit covariance (delta method):
// sqrt(g^T C g), g = (d mu_r/dp). Requires the closure's model to be analytic and the
// statistics' parameters to be its fitted ones.
SUSPENSION_CLOSURE_API double propagated_stderr(const Closure& closure,
                                                const FitStatistics& statistics, double c);

}  // namespace suspension::closure
