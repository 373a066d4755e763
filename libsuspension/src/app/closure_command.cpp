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

void add_fit_options(CLI::App* cmd, FitArguments& a, bool table_required = true) {
  auto* table = cmd->add_option("TABLE", a.table,
                  "CSV (c, mu_r, sigma; header allowed) or HDF5 (<group>/c, mu_r, mu_r_stderr)");
  if (table_required) table->required();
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
  double to = std::numeric_limits<double>::quiet_NaN();
};

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// One item of `plot --models`: a law `NAME[:key=value]...` (e.g. eilers:c_star=0.6:A=2.5;
// unspecified parameters take their defaults), a closure file (*.yaml, *.yml) or a table
// (CSV or HDF5, `FILE@GROUP` for another HDF5 group).
struct PlotItem {
  std::unique_ptr<ClosureFile> closure;
  std::unique_ptr<FitData> table;
  std::string title;
};

PlotItem plot_item(const std::string& spec, const std::string& group) {
  PlotItem item;
  const std::string::size_type at = spec.rfind('@');
  const std::string path = at == std::string::npos ? spec : spec.substr(0, at);
  if (std::filesystem::exists(path) && !std::filesystem::is_directory(path)) {
    const std::string name = std::filesystem::path(path).filename().string();
    if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
      item.closure = std::make_unique<ClosureFile>(load(path));
      item.title = item.closure->closure->model() + " (" + name + ")";
    } else {
      const std::string table_group = at == std::string::npos ? group : spec.substr(at + 1);
      item.table = std::make_unique<FitData>(read_table(path, table_group));
      item.title = name + (at == std::string::npos ? "" : " " + table_group) + " (+- sigma)";
    }
    return item;
  }
  std::vector<std::string> fields;
  std::stringstream in(spec);
  for (std::string field; std::getline(in, field, ':');) fields.push_back(field);
  const std::string model = fields.empty() ? spec : fields.front();
  const std::vector<std::string>& models = analytic_models();
  if (std::find(models.begin(), models.end(), model) == models.end()) {
    std::string list;
    for (const auto& m : models) list += (list.empty() ? "" : " | ") + m;
    throw InputError("<command line>", "--models", spec,
                     "a closure file, a table, or a law NAME[:key=value]... with NAME one of " + list,
                     "is neither an existing file nor a model");
  }
  std::vector<Parameter> given;
  std::string label;
  Dimension dimension = model_dimension(model);
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const std::string::size_type eq = fields[i].find('=');
    if (eq != std::string::npos && fields[i].compare(0, eq, "label") == 0) {
      label = fields[i].substr(eq + 1);  // the curve's title, e.g. label=GEOS
      continue;
    }
    if (eq != std::string::npos && fields[i].compare(0, eq, "dimension") == 0) {
      dimension = parse_dimension(fields[i].substr(eq + 1));
      continue;
    }
    double value = std::numeric_limits<double>::quiet_NaN();
    if (eq != std::string::npos) {
      try {
        value = std::stod(fields[i].substr(eq + 1));
      } catch (const std::exception&) {
      }
    }
    if (std::isnan(value)) {
      throw InputError("<command line>", "--models", spec, "NAME:key=value with a number value",
                       "has a malformed parameter '" + fields[i] + "'");
    }
    given.push_back({fields[i].substr(0, eq), value});
  }
  item.closure = std::make_unique<ClosureFile>();
  item.closure->dimension = dimension;
  item.closure->closure = make(model, given, item.closure->dimension);
  item.title = label.empty() ? model : label + ": " + model;
  for (const Parameter& p : item.closure->closure->parameters()) {
    item.title += " " + std::string(p.name == "c_star" ? "c*" : p.name) + "=" + number(p.value, 4);
  }
  item.title += " (" + to_string(item.closure->dimension) + ")";
  return item;
}

// Overlay of any set of laws, closure files and tables on one PNG.
plot::Figure overlay_figure(const std::vector<PlotItem>& items, bool log_y, double to) {
  plot::Figure figure;
  figure.title = "Relative viscosity of the closures";
  figure.x_label = "c (solid area (2D) or volume (3D) fraction)";
  figure.y_label = "{/Symbol m}_s / {/Symbol m}_0";
  figure.log_y = log_y;
  double c_max = 0.0, y_max = 1.0;
  for (const PlotItem& item : items) {
    if (item.table) c_max = std::max(c_max, *std::max_element(item.table->c.begin(), item.table->c.end()));
  }
  const double top = std::isnan(to) ? (c_max > 0 ? std::min(1.0, c_max + 0.05) : 0.6) : to;
  const char* points[] = {"pt 7", "pt 5", "pt 9", "pt 11"};
  int tables = 0;
  for (const PlotItem& item : items) {
    if (!item.table) continue;
    plot::Series series;
    series.title = item.title;
    series.x = item.table->c;
    series.y = item.table->mu_r;
    series.y_error = item.table->sigma;
    series.style = "yerrorbars";
    series.extra = std::string(points[tables++ % 4]) + " ps 1.1 lc rgb 'black'";
    y_max = std::max(y_max, *std::max_element(series.y.begin(), series.y.end()));
    figure.series.push_back(std::move(series));
  }
  for (const PlotItem& item : items) {
    if (!item.closure) continue;
    const Closure& closure = *item.closure->closure;
    plot::Series curve;
    curve.title = item.title;
    curve.extra = "lw 2";
    const double end = std::min(top, closure.domain_end());
    for (int i = 0; i <= 400; ++i) {
      const double c = end * i / 400.0;
      if (c >= closure.domain_end() && closure.model() != "tabulated") break;
      try {
        curve.x.push_back(c);
        curve.y.push_back(closure.evaluate(c).relative_viscosity);
      } catch (const DomainError&) {  // mooney's overflow just below c*
        curve.x.pop_back();
        break;
      }
    }
    figure.series.push_back(std::move(curve));
  }
  if (tables == 0) y_max = 30.0;  // curves only: the range where the laws differ
  figure.y_range = log_y ? "[0.9:" + number(3 * y_max) + "]" : "[0:" + number(1.6 * y_max) + "]";
  figure.x_range = "[0:" + number(top) + "]";
  return figure;
}

void run_plot(const PlotCommand& a) {
  // Legacy form: a table, no closure files, --models only bare law names: fit them.
  bool bare_names = true;
  for (const std::string& m : a.fit.models) {
    const auto& models = analytic_models();
    bare_names = bare_names && std::find(models.begin(), models.end(), m) != models.end();
  }
  if (!a.fit.table.empty() && a.closures.empty() && bare_names) {
    const FitData data = read_table(a.fit.table, a.fit.group);
    FitOptions options = options_of(a.fit);
    options.bootstrap_samples = 0;  // curves only
    const std::vector<ModelFit> fits = fit_models(data, options, a.fit.models);
    std::vector<const Closure*> closures;
    std::vector<std::string> titles;
    for (const ModelFit& fit : fits) {
      closures.push_back(fit.closure.get());
      titles.push_back(fit_title(fit));
    }
    const std::string png = a.png.empty() ? stem_of(a.fit.table) + "-closures.png" : a.png;
    plot::to_png(fit_figure(data, closures, titles, a.log_y), png);
    std::cout << "wrote " << png << "\n";
    return;
  }
  std::vector<PlotItem> items;
  if (!a.fit.table.empty()) items.push_back(plot_item(a.fit.table, a.fit.group));
  for (const std::string& path : a.closures) items.push_back(plot_item(path, a.fit.group));
  for (const std::string& spec : a.fit.models) items.push_back(plot_item(spec, a.fit.group));
  if (items.empty()) {
    throw InputError("<command line>", "--models", "<absent>",
                     "a TABLE, closure files, or --models LAW[:key=value],FILE,...",
                     "nothing to plot");
  }
  const std::string png = a.png.empty() ? (a.fit.table.empty() ? std::string("closures.png")
                                                               : stem_of(a.fit.table) + "-closures.png")
                                        : a.png;
  plot::to_png(overlay_figure(items, a.log_y, a.to), png);
  std::cout << "wrote " << png << " (" << items.size() << " items)\n";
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
  add_fit_options(plot, plot_arguments->fit, false);
  plot->add_option("CLOSURES", plot_arguments->closures,
                   "closure files to draw (default: fit the models and draw the fits)");
  plot->get_option("--models")
      ->description("what to overlay: laws NAME[:key=value]... (e.g. eilers:c_star=0.6:A=2.5, "
                    "thomas, boyer:mu2=0.8; also label=TEXT, dimension=2D|3D), closure files (*.yaml), tables (CSV, HDF5[@GROUP]). "
                    "With a TABLE and only bare law names: fit those laws to it and draw the fits");
  plot->add_option("--to", plot_arguments->to, "largest c drawn (default: data + 0.05, or 0.6)");
  plot->add_option("-o,--output", plot_arguments->png, "PNG to write (default: <table stem>-closures.png)");
  plot->add_flag("--log-y", plot_arguments->log_y, "logarithmic mu_r axis");
  plot->callback([plot_arguments] { run_plot(*plot_arguments); });
});

}  // namespace
