// `suspension closure eval|fit|plot`: the closure library from the command line.
//
//   suspension closure eval maron-pierce --c-star 0.77 -c 0.3          value and derivative
//   suspension closure eval tables/x-closure.yaml --from 0 --to 0.6   a closure file
//   suspension closure fit table.csv -o closure.yaml                  fit, rank, write best
//   suspension closure plot table.csv [closure.yaml ...] -o fit.png   curves over the data
// See libsuspension/src/closure/README.md.
#include <suspension/closure.hpp>
#include <suspension/common/atomic_file.hpp>
#include <suspension/common/error.hpp>
#include <suspension/common/plot.hpp>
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

#include "command.hpp"

namespace {

using namespace suspension;
using namespace suspension::closure;

std::string utc_now() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return stamp;
}

std::string number(double value, int precision = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}

Dimension parse_dimension(const std::string& text) {
  if (text == "2D" || text == "2d" || text == "2") return Dimension::two;
  if (text == "3D" || text == "3d" || text == "3") return Dimension::three;
  throw InputError("<command line>", "--dimension", text, "2D | 3D");
}

// ---- eval -------------------------------------------------------------------------

struct EvalArguments {
  std::string closure;  // a closure file or a model name
  double c_star = std::numeric_limits<double>::quiet_NaN();
  double A = 0.0;
  std::string dimension = "2D";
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
    const Dimension dimension = parse_dimension(a.dimension);
    const double A = a.A > 0 ? a.A : einstein_coefficient(dimension);
    if (a.closure != "einstein" && std::isnan(a.c_star)) {
      throw InputError("<command line>", "--c-star", "<absent>", "a number in (0, inf)",
                       "is required for model " + a.closure);
    }
    loaded.file.closure = make(a.closure, a.c_star, A);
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

// ---- fit and plot ---------------------------------------------------------------

struct FitArguments {
  std::string table;
  std::string group = "/table";
  std::vector<std::string> models;
  std::string dimension = "2D";
  double A = 0.0;
  bool fit_A = false;
  bool scale_errors = false;
  int bootstrap = 1000;
  long long seed = 20131010;
  std::string criterion = "aicc";
};

void add_fit_options(CLI::App* cmd, FitArguments& a) {
  cmd->add_option("TABLE", a.table,
                  "CSV (c, mu_r, sigma; header allowed) or HDF5 (<group>/c, mu_r, mu_r_stderr)")
      ->required();
  cmd->add_option("--group", a.group, "HDF5 group holding c, mu_r, mu_r_stderr")
      ->capture_default_str();
  cmd->add_option("--models", a.models,
                  "models to fit (default: einstein mooney maron-pierce krieger-dougherty eilers)")
      ->delimiter(',');
  cmd->add_option("--dimension", a.dimension, "2D or 3D: the Einstein coefficient A = 2 or 5/2")
      ->capture_default_str();
  cmd->add_option("-A,--einstein-coefficient", a.A, "fixed A instead of the dimension's value");
  cmd->add_flag("--fit-A", a.fit_A, "also fit A (einstein, mooney, krieger-dougherty, eilers)");
  cmd->add_flag("--scale-errors", a.scale_errors,
                "scale the parameter errors by sqrt(chi2/dof) (sigma known only up to a factor)");
  cmd->add_option("--bootstrap", a.bootstrap, "parametric bootstrap samples (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", a.seed, "bootstrap seed")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--criterion", a.criterion, "ranking: aicc, aic or bic")
      ->capture_default_str()
      ->check(CLI::IsMember({"aicc", "aic", "bic"}));
}

FitOptions options_of(const FitArguments& a) {
  FitOptions options;
  options.dimension = parse_dimension(a.dimension);
  options.A = a.A;
  options.fit_A = a.fit_A;
  options.scale_errors = a.scale_errors;
  options.bootstrap_samples = a.bootstrap;
  options.seed = static_cast<std::uint64_t>(a.seed);
  options.criterion = criterion_from_string(a.criterion);
  return options;
}

std::string stem_of(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

plot::Figure fit_figure(const FitData& data, const std::vector<const Closure*>& closures,
                        const std::vector<std::string>& titles, bool log_y) {
  plot::Figure figure;
  figure.title = "Relative viscosity: " + std::filesystem::path(data.source).filename().string();
  figure.x_label = "c (solid volume fraction)";
  figure.y_label = "{/Symbol m}_s / {/Symbol m}_0";
  figure.log_y = log_y;
  plot::Series points;
  points.title = "data (+- sigma)";
  points.x = data.c;
  points.y = data.mu_r;
  points.y_error = data.sigma;
  points.style = "yerrorbars";
  points.extra = "pt 7 ps 1.2 lc rgb 'black'";
  figure.series.push_back(points);
  const double c_max = *std::max_element(data.c.begin(), data.c.end());
  const double top = std::min(1.0, c_max + 0.05);
  for (std::size_t m = 0; m < closures.size(); ++m) {
    plot::Series curve;
    curve.title = titles[m];
    curve.extra = "lw 2";
    const Closure& closure = *closures[m];
    const double end = std::min(top, closure.domain_end());
    for (int i = 0; i <= 300; ++i) {
      const double c = end * i / 300.0;
      if (c >= closure.domain_end() && closure.model() != "tabulated") break;
      curve.x.push_back(c);
      curve.y.push_back(closure.evaluate(c).relative_viscosity);
    }
    figure.series.push_back(std::move(curve));
  }
  // Keep the axis on the data: the curves may shoot up where a law diverges just past them.
  const double y_max = *std::max_element(data.mu_r.begin(), data.mu_r.end());
  figure.y_range = log_y ? "[0.9:" + number(3 * y_max) + "]" : "[0:" + number(1.6 * y_max) + "]";
  figure.x_range = "[0:" + number(top) + "]";
  return figure;
}

std::string fit_title(const ModelFit& fit) {
  std::string title = fit.model();
  const FitStatistics& s = fit.statistics;
  for (std::size_t j = 0; j < s.parameter_names.size(); ++j) {
    title += (j ? ", " : " ") + std::string(s.parameter_names[j] == "c_star" ? "c*" : "A") + " = " +
             number(s.parameter_values[j], 3);
  }
  return title + " ({/Symbol c}^2/dof " + number(s.chi2_per_dof, 3) + ")";
}

struct FitCommand {
  FitArguments fit;
  std::string output, report, png;
  double mu0 = 1.0;
  std::string mu0_units = "Pa s";
  double cap = std::numeric_limits<double>::quiet_NaN();
};

void run_fit(const FitCommand& a) {
  const FitData data = read_table(a.fit.table, a.fit.group);
  const FitOptions options = options_of(a.fit);
  std::vector<ModelFit> fits = fit_models(data, options, a.fit.models);
  const std::string report = fit_report(fits, data, options);
  std::cout << report;

  ClosureFile file;
  ModelFit& best = fits.front();
  file.closure = best.closure->clone();
  if (!std::isnan(a.cap)) file.closure = file.closure->regularized(a.cap);
  file.mu0 = a.mu0;
  file.mu0_units = a.mu0_units;
  file.dimension = options.dimension;
  file.fit = best.statistics;
  file.provenance.table = data.source;
  file.provenance.commit = suspension::git_commit;
  file.provenance.date = utc_now();
  file.provenance.notes = "best of " + std::to_string(fits.size()) + " models by " +
                          to_string(options.criterion) + "; written by suspension closure fit";
  const std::string output = a.output.empty() ? stem_of(a.fit.table) + "-closure.yaml" : a.output;
  const std::string report_path = a.report.empty() ? stem_of(output) + "-fit.txt" : a.report;
  save(file, output);
  write_text_atomically(report_path, report);
  std::cout << "\nbest: " << best.model() << "\nwrote " << output << " (closure), " << report_path
            << " (report)";
  if (!a.png.empty()) {
    std::vector<const Closure*> closures;
    std::vector<std::string> titles;
    for (const ModelFit& fit : fits) {
      closures.push_back(fit.closure.get());
      titles.push_back(fit_title(fit));
    }
    plot::to_png(fit_figure(data, closures, titles, false), a.png);
    std::cout << ", " << a.png << " (plot)";
  }
  std::cout << "\n";
}

struct PlotCommand {
  FitArguments fit;
  std::vector<std::string> closures;
  std::string png;
  bool log_y = false;
};

void run_plot(const PlotCommand& a) {
  const FitData data = read_table(a.fit.table, a.fit.group);
  std::vector<ClosureFile> files;
  std::vector<ModelFit> fits;
  std::vector<const Closure*> closures;
  std::vector<std::string> titles;
  if (a.closures.empty()) {
    FitOptions options = options_of(a.fit);
    options.bootstrap_samples = 0;  // curves only
    fits = fit_models(data, options, a.fit.models);
    for (const ModelFit& fit : fits) {
      closures.push_back(fit.closure.get());
      titles.push_back(fit_title(fit));
    }
  } else {
    for (const std::string& path : a.closures) {
      files.push_back(load(path));
      closures.push_back(files.back().closure.get());
      titles.push_back(files.back().closure->model() + " (" +
                       std::filesystem::path(path).filename().string() + ")");
    }
  }
  const std::string png = a.png.empty() ? stem_of(a.fit.table) + "-closures.png" : a.png;
  plot::to_png(fit_figure(data, closures, titles, a.log_y), png);
  std::cout << "wrote " << png << "\n";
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
                   "krieger-dougherty, eilers")
      ->required();
  eval->add_option("--c-star", eval_arguments->c_star, "critical concentration c* (for a model)");
  eval->add_option("-A,--einstein-coefficient", eval_arguments->A,
                   "Einstein coefficient A (default: 2 in 2D, 2.5 in 3D)");
  eval->add_option("--dimension", eval_arguments->dimension, "2D or 3D (for a model)")
      ->capture_default_str();
  eval->add_option("--cap", eval_arguments->cap,
                   "regularise: continue the law by its tangent above c_cap < c*");
  eval->add_option("-c,--concentration", eval_arguments->c, "concentrations (comma separated)")
      ->delimiter(',');
  eval->add_option("--from", eval_arguments->from, "first c of a range")->capture_default_str();
  eval->add_option("--to", eval_arguments->to, "last c of a range (default 0.6, inside the domain)");
  eval->add_option("--step", eval_arguments->step, "step of the range")->capture_default_str();
  eval->add_option("-o,--output", eval_arguments->output, "write the CSV table here instead of stdout");
  eval->callback([eval_arguments] { run_eval(*eval_arguments); });

  auto fit_arguments = std::make_shared<FitCommand>();
  auto* fit = closure->add_subcommand(
      "fit", "Fit the closures to a mu_r(c) table, rank them, write the best as a closure file");
  add_fit_options(fit, fit_arguments->fit);
  fit->add_option("-o,--output", fit_arguments->output,
                  "closure file to write (default: <table stem>-closure.yaml)");
  fit->add_option("--report", fit_arguments->report,
                  "fit report to write (default: <output stem>-fit.txt)");
  fit->add_option("--plot", fit_arguments->png, "also draw the fitted curves over the data (PNG)");
  fit->add_option("--mu0", fit_arguments->mu0, "base-fluid viscosity written into the closure file")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  fit->add_option("--mu0-units", fit_arguments->mu0_units, "units of --mu0")->capture_default_str();
  fit->add_option("--cap", fit_arguments->cap,
                  "write the closure regularised above c_cap (tangent continuation)");
  fit->callback([fit_arguments] { run_fit(*fit_arguments); });

  auto plot_arguments = std::make_shared<PlotCommand>();
  auto* plot = closure->add_subcommand(
      "plot", "PNG of closure curves over a table: given closure files, or fits of all models");
  add_fit_options(plot, plot_arguments->fit);
  plot->add_option("CLOSURES", plot_arguments->closures,
                   "closure files to draw (default: fit the models and draw the fits)");
  plot->add_option("-o,--output", plot_arguments->png, "PNG to write (default: <table stem>-closures.png)");
  plot->add_flag("--log-y", plot_arguments->log_y, "logarithmic mu_r axis");
  plot->callback([plot_arguments] { run_plot(*plot_arguments); });
});

}  // namespace
