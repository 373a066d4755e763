// `suspension closure eval|info|fit|plot`: the closure library from the command line.
// This file: eval, info and the registration of the `closure` command; fit and plot are in
// closure_fit_command.cpp.
//
//   suspension closure eval maron-pierce --c-star 0.77 -c 0.3          value and derivative
//   suspension closure eval tables/x-closure.yaml --from 0 --to 0.6   a closure file
//   suspension closure info tables/x-closure.yaml                     what a closure file says
// See libsuspension/src/closure/README.md.
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/fit.hpp>
#include <suspension/version.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "closure_command.hpp"
#include "command.hpp"

namespace suspension::app::closure_cli {

using namespace suspension::closure;

std::string number(double value, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}

Dimension parse_dimension(const std::string& text) {
  if (text == "2D" || text == "2d" || text == "2") return Dimension::two;
  if (text == "3D" || text == "3d" || text == "3") return Dimension::three;
  throw InputError("<command line>", "--dimension", text, "2D | 3D");
}

}  // namespace suspension::app::closure_cli

namespace {

using namespace suspension;
using namespace suspension::closure;
using suspension::app::closure_cli::number;
using suspension::app::closure_cli::parse_dimension;

// ---- eval -------------------------------------------------------------------------

struct EvalArguments {
  std::string closure;  // a closure file or a model name
  double c_star = std::numeric_limits<double>::quiet_NaN();
  double A = 0.0;
  std::string dimension;  // empty: the model's (model_dimension)
  double cap = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> c;
  double from = 0.0, to = std::numeric_limits<double>::quiet_NaN(), step = 0.05;
  std::string output;
};

struct LoadedClosure {
  ClosureFile file;
  bool from_file = false;
};

LoadedClosure closure_of(const EvalArguments& a) {
  LoadedClosure loaded;
  const std::vector<std::string>& models = analytic_models();
  if (std::find(models.begin(), models.end(), a.closure) != models.end()) {
    const Dimension dimension =
        a.dimension.empty() ? model_dimension(a.closure) : parse_dimension(a.dimension);
    std::vector<Parameter> given;
    for (const Parameter& p : parameter_defaults(a.closure, dimension)) {
      if (p.name == "c_star") {
        if (!std::isnan(a.c_star)) {
          given.push_back({"c_star", a.c_star});
        } else if (std::isnan(p.value)) {
          throw InputError("<command line>", "--c-star", "<absent>", "a number in (0, inf)",
                           "is required for model " + a.closure);
        }
      }
      if (p.name == "A" && a.A > 0) given.push_back({"A", a.A});
    }
    loaded.file.closure = make(a.closure, given, dimension);
    loaded.file.dimension = dimension;
  } else if (std::filesystem::exists(a.closure)) {
    loaded.file = load(a.closure);
    loaded.from_file = true;
  } else {
    std::string list;
    for (const auto& m : models) list += (list.empty() ? "" : " | ") + m;
    throw InputError("<command line>", "CLOSURE", a.closure,
                     "an existing closure file or a model: " + list,
                     "is neither a file nor a model name");
  }
  if (!std::isnan(a.cap)) loaded.file.closure = loaded.file.closure->regularized(a.cap);
  return loaded;
}

std::vector<double> concentrations_of(const EvalArguments& a, const Closure& closure) {
  if (!a.c.empty()) return a.c;
  if (!(a.step > 0)) throw InputError("<command line>", "--step", number(a.step), "(0, inf)");
  // Default range: 0 to 0.6 (the paper's range), kept inside the domain.
  double to = std::isnan(a.to) ? 0.6 : a.to;
  const double end = closure.domain_end();
  const bool table = closure.model() == "tabulated";
  std::vector<double> c;
  for (int i = 0;; ++i) {
    const double value = a.from + i * a.step;
    if (value > to + 1e-12 * std::max(1.0, std::fabs(to))) break;
    if (std::isnan(a.to) && (table ? value > end : value >= end)) break;
    c.push_back(value);
  }
  return c;
}

void run_eval(const EvalArguments& a) {
  const LoadedClosure loaded = closure_of(a);
  const Closure& closure = *loaded.file.closure;
  const std::vector<double> c = concentrations_of(a, closure);
  const bool propagate = loaded.from_file && loaded.file.fit &&
                         !loaded.file.fit->covariance.empty() && closure.model() != "tabulated";
  std::ostringstream out;
  out << "# closure " << closure.model();
  for (const Parameter& p : closure.parameters()) out << ", " << p.name << " = " << number(p.value, 10);
  if (closure.regularization()) {
    out << ", regularised above c_cap = " << number(closure.regularization()->c_cap, 10);
  }
  if (loaded.from_file) out << " (" << a.closure << ")";
  out << "\n# c: solid volume fraction; mu_r = mu_s/mu0; dmu_r_dc: its derivative";
  if (loaded.from_file) {
    out << "; mu_s = mu0 mu_r with mu0 = " << number(loaded.file.mu0) << " " << loaded.file.mu0_units;
  }
  if (propagate) out << "; mu_r_stderr: from the fit covariance (delta method)";
  out << "\nc,mu_r,dmu_r_dc";
  if (loaded.from_file) out << ",mu_s[" << loaded.file.mu0_units << "]";
  if (propagate) out << ",mu_r_stderr";
  out << "\n";
  // Where the closure holds, and what its fit block says about itself: said, not enforced
  // (outside the valid range the law is still the law).
  const ValidRange range = valid_range(loaded.file);
  std::vector<double> outside;
  for (double value : c) {
    if (!range.contains(value) || (value >= range.hi && range.hi == closure.critical_concentration())) {
      outside.push_back(value);
    }
  }
  if (!outside.empty()) {
    std::cerr << "note: " << outside.size() << " of " << c.size()
              << " concentrations lie outside the closure's valid range [" << number(range.lo, 10)
              << ", " << number(range.hi, 10)
              << (loaded.file.valid_range ? "] (the span of the data it was fitted to)"
                                          : ") (its domain; the file states no valid_range)")
              << ": c = " << number(outside.front(), 10)
              << (outside.size() > 1 ? " ... " + number(outside.back(), 10) : std::string())
              << "; evaluated anyway (the law, not a measurement)\n";
  }
  if (loaded.file.fit) {
    for (const std::string& problem : fit_inconsistencies(*loaded.file.fit)) {
      std::cerr << "note: " << a.closure << ": fit statistics are inconsistent: " << problem << "\n";
    }
  }
  for (double value : c) {
    const Value v = closure.evaluate(value);
    out << number(value, 10) << "," << number(v.relative_viscosity, 10) << ","
        << number(v.derivative, 10);
    if (loaded.from_file) out << "," << number(loaded.file.mu0 * v.relative_viscosity, 10);
    if (propagate) out << "," << number(propagated_stderr(closure, *loaded.file.fit, value), 6);
    out << "\n";
  }
  if (a.output.empty()) {
    std::cout << out.str();
  } else {
    write_text_atomically(a.output, out.str());
    std::cout << "wrote " << a.output << " (" << c.size() << " concentrations)\n";
  }
}

// ---- info ---------------------------------------------------------------------

void run_info(const std::string& path) {
  const ClosureFile file = load(path);
  const Closure& closure = *file.closure;
  std::ostringstream out;
  out << "closure file: " << path << "\n";
  out << "model: " << closure.model() << "\n";
  const FitStatistics* fit = file.fit ? &*file.fit : nullptr;
  out << "parameters:";
  if (closure.parameters().empty()) out << " none" << (closure.model() == "tabulated" ? " (a table)" : "");
  out << "\n";
  for (const Parameter& p : closure.parameters()) {
    out << "  " << p.name << " = " << number(p.value, 10);
    for (std::size_t j = 0; fit && j < fit->parameter_names.size(); ++j) {
      if (fit->parameter_names[j] != p.name) continue;
      const auto known = [](const std::vector<double>& v, std::size_t i) {
        return i < v.size() && !std::isnan(v[i]);
      };
      if (known(fit->parameter_stderr, j)) out << " +- " << number(fit->parameter_stderr[j], 3) << " (stat)";
      if (known(fit->parameter_systematic, j)) {
        out << " +- " << number(fit->parameter_systematic[j], 3) << " (syst)";
      }
      if (known(fit->ci_low, j) && known(fit->ci_high, j)) {
        out << ", " << number(100 * fit->confidence, 3) << " % bootstrap interval ["
            << number(fit->ci_low[j], 6) << ", " << number(fit->ci_high[j], 6) << "]";
      }
    }
    if (!fit || std::find(fit->parameter_names.begin(), fit->parameter_names.end(), p.name) ==
                    fit->parameter_names.end()) {
      out << " (fixed)";
    }
    out << "\n";
  }
  if (closure.model() == "tabulated") out << "  table: " << table(closure).c.size() << " points\n";
  out << "dimension: " << to_string(file.dimension)
      << (file.dimension == Dimension::two ? " (c is an area fraction of discs)"
                                           : " (c is a volume fraction of spheres)")
      << "\n";
  out << "concentration axis: " << to_string(file.concentration_axis) << "\n";
  const ValidRange range = valid_range(file);
  out << "valid range: [" << number(range.lo, 10) << ", " << number(range.hi, 10) << "]"
      << (file.valid_range ? " (from the file)" : " (not stated: the law's domain [0, c*))") << "\n";
  out << "domain: [0, " << number(closure.critical_concentration(), 10)
      << (closure.model() == "tabulated" ? "]" : ")");
  if (closure.regularization()) {
    out << "; regularised above c_cap = " << number(closure.regularization()->c_cap, 10)
        << " (tangent line)";
  }
  out << "\n";
  out << "mu0: " << number(file.mu0, 10) << " " << file.mu0_units << "\n";
  if (fit) {
    out << "fit: " << fit->points << " points, dof " << fit->dof << ", chi2/dof "
        << number(fit->chi2_per_dof, 4) << ", AICc " << number(fit->aicc, 6) << ", rank "
        << fit->rank << " by " << (fit->criterion.empty() ? "aicc" : fit->criterion)
        << (fit->errors_scaled ? ", errors scaled by chi2/dof" : "") << "\n";
    for (const std::string& problem : fit_inconsistencies(*fit)) {
      out << "  note: inconsistent: " << problem << "\n";
    }
  } else {
    out << "fit: none recorded\n";
  }
  out << "provenance: table " << (file.provenance.table.empty() ? "-" : file.provenance.table)
      << ", commit " << (file.provenance.commit.empty() ? "-" : file.provenance.commit) << ", date "
      << (file.provenance.date.empty() ? "-" : file.provenance.date) << "\n";
  if (!file.provenance.notes.empty()) out << "  notes: " << file.provenance.notes << "\n";
  std::cout << out.str();
}

[[maybe_unused]] const bool registered = suspension::app::register_command(30, [](CLI::App& app) {
  auto* closure = app.add_subcommand(
      "closure", "Viscosity closures mu_r(c): evaluate, fit a table, plot fits over data");
  closure->require_subcommand(1);

  auto eval_arguments = std::make_shared<EvalArguments>();
  auto* eval = closure->add_subcommand(
      "eval", "Print mu_r and dmu_r/dc of a closure file or a model at concentrations c");
  eval->add_option("CLOSURE", eval_arguments->closure,
                   "a closure file (YAML) or a model: einstein, mooney, maron-pierce, "
                   "krieger-dougherty, eilers, thomas, zarraga, boyer")
      ->required();
  eval->add_option("--c-star", eval_arguments->c_star, "critical concentration c* (for a model)");
  eval->add_option("-A,--einstein-coefficient", eval_arguments->A,
                   "Einstein coefficient A (default: 2 in 2D, 2.5 in 3D)");
  eval->add_option("--dimension", eval_arguments->dimension,
                   "2D or 3D (for a model; default: 3D for thomas, zarraga, boyer, else 2D)");
  eval->add_option("--cap", eval_arguments->cap,
                   "regularise: continue the law by its tangent above c_cap < c*");
  eval->add_option("-c,--concentration", eval_arguments->c, "concentrations (comma separated)")
      ->delimiter(',');
  eval->add_option("--from", eval_arguments->from, "first c of a range")->capture_default_str();
  eval->add_option("--to", eval_arguments->to, "last c of a range (default 0.6, inside the domain)");
  eval->add_option("--step", eval_arguments->step, "step of the range")->capture_default_str();
  eval->add_option("-o,--output", eval_arguments->output, "write the CSV table here instead of stdout");
  eval->callback([eval_arguments] { run_eval(*eval_arguments); });

  auto info_path = std::make_shared<std::string>();
  auto* info = closure->add_subcommand(
      "info", "Print a closure file: model, parameters with errors, dimension, valid range, provenance");
  info->add_option("FILE", *info_path, "a closure file (YAML)")->required();
  info->callback([info_path] { run_info(*info_path); });
  suspension::app::closure_cli::add_fit_commands(closure);
});

}  // namespace
