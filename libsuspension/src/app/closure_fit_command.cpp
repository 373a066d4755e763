// `suspension closure fit|plot`: fit the closures to a mu_r(c) table, rank them, write the
// best; draw closure curves, closure files and tables over each other.
//
//   suspension closure fit table.csv -o closure.yaml                  fit, rank, write best
//   suspension closure plot table.csv [closure.yaml ...] -o fit.png   curves over the data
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

namespace {

using namespace suspension;
using namespace suspension::closure;
using suspension::app::closure_cli::number;
using suspension::app::closure_cli::parse_dimension;

std::string utc_now() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return stamp;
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

}  // namespace

void suspension::app::closure_cli::add_fit_commands(CLI::App* closure) {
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
}
