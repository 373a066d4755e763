// `suspension demo [-o DIR]`: the main job on an embedded default.
//
// A list of stages, run in order, each writing its products into the output directory
// (default demo-output/) and adding them to the summary printed at the end. To extend the
// demo (PD campaign, frac1d), append a stage to stages() below.
//
// Stages now:
//   pd-campaign     a small PD campaign (embedded scene: src/campaign, demo_campaign_scene):
//                   mu_s/mu0 over c by particle dynamics, its fits, Fig. 3, its closure.
//   frac1d          frac1d's default run as a library call (frac1d::run_default): the embedded
//                   pad-then-slurry PKN treatment once per closure, with the shipped production
//                   closure (tables/production-closure.yaml) and the one just fitted by
//                   pd-campaign passed explicitly.
//   closure-fit     a SYNTHETIC mu_r(c) table (Maron-Pierce with the paper's c* = 0.77,
//                   c = 0 ... 0.6, 4 % Gaussian noise, fixed seed: a stand-in for the
//                   simulated table until the campaign produces one), fitted by all models,
//                   ranked; writes the table, the best closure file, the report and a PNG.
//   regularization  Maron-Pierce past its cap: our tangent continuation against the GEOS
//                   reset and the OpenFOAM min(mu, muMax) cap; a table and a PNG.
#include <suspension/campaign/campaign.hpp>
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/fit.hpp>
#include <suspension/frac1d/default_run.hpp>
#include <suspension/version.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"

namespace {

using namespace suspension;
namespace fs = std::filesystem;

struct DemoContext {
  fs::path output;                                           // the output directory
  std::vector<std::pair<std::string, fs::path>> products;    // what was made, for the summary
  fs::path fresh_closure;                                    // written by pd-campaign, used by frac1d
  void made(const std::string& what, const fs::path& path) { products.emplace_back(what, path); }
};

struct DemoStage {
  std::string name;
  std::string summary;
  std::function<void(DemoContext&)> run;
};

std::string number(double value, int precision = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  return buffer;
}

// ---- stage closure-fit ------------------------------------------------------------

constexpr double kPaperCStar = 0.77;     // seed paper: the Maron-Pierce fit to PD + SPH
constexpr double kRelativeNoise = 0.04;  // sigma / mu_r of the synthetic table
constexpr unsigned kSeed = 20131010;     // the arXiv month of the paper

closure::FitData synthetic_table() {
  closure::FitData data;
  data.source = "synthetic: maron-pierce c*=0.77 + 4% noise, seed 20131010";
  const auto law = closure::make("maron-pierce", kPaperCStar, 2.0);
  std::mt19937_64 engine(kSeed);
  std::normal_distribution<double> normal(0.0, 1.0);
  data.c.push_back(0.0);  // the normalisation point mu_r(0) = 1 exactly
  data.mu_r.push_back(1.0);
  data.sigma.push_back(0.0);
  for (int i = 1; i <= 12; ++i) {
    const double c = 0.05 * i;
    const double mu = law->relative_viscosity(c);
    const double sigma = kRelativeNoise * mu;
    data.c.push_back(c);
    data.mu_r.push_back(mu + sigma * normal(engine));
    data.sigma.push_back(sigma);
  }
  return data;
}

void closure_fit_stage(DemoContext& context) {
  const closure::FitData data = synthetic_table();
  std::ostringstream csv;
  csv << "# SYNTHETIC table (not simulation results): mu_r = (1 - c/0.77)^-2 times (1 + 4% "
         "Gaussian noise), seed "
      << kSeed << "\nc,mu_r,sigma\n";
  for (std::size_t i = 0; i < data.c.size(); ++i) {
    csv << number(data.c[i], 10) << "," << number(data.mu_r[i], 10) << ","
        << number(data.sigma[i], 10) << "\n";
  }
  const fs::path table_path = context.output / "synthetic-table.csv";
  write_text_atomically(table_path, csv.str());
  context.made("synthetic mu_r(c) table (Maron-Pierce c*=0.77 + noise)", table_path);

  closure::FitOptions options;  // 2D, A = 2 fixed, 1000 bootstrap samples, ranked by AICc
  const std::vector<closure::ModelFit> fits = closure::fit_models(data, options);
  const std::string report = closure::fit_report(fits, data, options);
  std::cout << report;
  const fs::path report_path = context.output / "fit-report.txt";
  write_text_atomically(report_path, report);
  context.made("fit report: all models ranked by AICc", report_path);

  closure::ClosureFile file;
  file.closure = fits.front().closure->clone();
  file.mu0 = 1.0e-3;
  file.mu0_units = "Pa s";
  file.dimension = closure::Dimension::two;
  file.fit = fits.front().statistics;
  file.provenance.table = table_path.filename().string() + " (synthetic)";
  file.provenance.commit = suspension::git_commit;
  file.provenance.date = suspension::build_date;
  file.provenance.notes = "suspension demo: fit to a synthetic table, not a simulation result";
  const fs::path closure_path = context.output / "closure.yaml";
  closure::save(file, closure_path);
  context.made("best closure (" + fits.front().model() + ")", closure_path);

  const auto& s = fits.front().statistics;
  if (fits.front().model() == "maron-pierce") {
    std::cout << "\nMaron-Pierce recovers c* = " << number(s.parameter_values[0], 4) << " +- "
              << number(s.parameter_stderr[0], 2) << " (95% bootstrap interval ["
              << number(s.ci_low[0], 4) << ", " << number(s.ci_high[0], 4)
              << "]); the table was made with c* = 0.77\n";
  }

  if (plot::available()) {
    plot::Figure figure;
    figure.title = "Synthetic table (Maron-Pierce c* = 0.77 + 4% noise) and the fitted closures";
    figure.x_label = "c (solid area fraction)";
    figure.y_label = "{/Symbol m}_s / {/Symbol m}_0";
    figure.x_range = "[0:0.65]";
    figure.y_range = "[0:35]";
    plot::Series points{"synthetic data (+- sigma)", data.c, data.mu_r, data.sigma, "yerrorbars",
                        "pt 7 ps 1.2 lc rgb 'black'"};
    figure.series.push_back(points);
    for (const closure::ModelFit& fit : fits) {
      plot::Series curve;
      curve.title = fit.model() + (fit.statistics.parameter_values.empty()
                                       ? std::string(" (A = 2)")
                                       : " c* = " + number(fit.statistics.parameter_values[0], 3));
      curve.extra = "lw 2";
      for (int i = 0; i <= 260; ++i) {
        const double c = 0.65 * i / 260.0;
        if (c >= fit.closure->domain_end()) break;
        curve.x.push_back(c);
        curve.y.push_back(fit.closure->relative_viscosity(c));
      }
      figure.series.push_back(curve);
    }
    const fs::path png = context.output / "closure-fit.png";
    plot::to_png(figure, png);
    context.made("fitted curves over the synthetic data", png);
  } else {
    std::cout << "(gnuplot with pngcairo not found: no PNG)\n";
  }
}

// ---- stage regularization ---------------------------------------------------------

void regularization_stage(DemoContext& context) {
  const double c_star = kPaperCStar, c_cap = 0.95 * c_star;
  const auto exact = closure::make("maron-pierce", c_star, 2.0);
  const auto ours = exact->regularized(c_cap);
  const double mu_cap = exact->relative_viscosity(c_cap);
  // GEOS ProppantSlurryFluid: above 0.95 c_max it sets c to 0 (mu back to mu_f), slope 0.
  const auto geos = [&](double c) { return c > c_cap ? 1.0 : exact->relative_viscosity(c); };
  // OpenFOAM Quemada (q = 2 is Maron-Pierce): min(mu, muMax), with muMax = mu(c_cap).
  const auto openfoam = [&](double c) {
    return c >= c_cap ? mu_cap : std::min(exact->relative_viscosity(c), mu_cap);
  };
  std::printf("\nMaron-Pierce c* = %.2f regularised above c_cap = %.4f (0.95 c*):\n", c_star, c_cap);
  std::printf("%8s %14s %14s %14s %14s\n", "c", "exact", "tangent (ours)", "GEOS reset",
              "OpenFOAM min");
  for (double c : {0.70, 0.73, c_cap, 0.74, 0.76, 0.77, 0.8, 0.9}) {
    const std::string e = c < c_star ? number(exact->relative_viscosity(c), 6) : "inf";
    std::printf("%8.4f %14s %14s %14s %14s\n", c, e.c_str(),
                number(ours->relative_viscosity(c), 6).c_str(), number(geos(c), 6).c_str(),
                number(openfoam(c), 6).c_str());
  }
  std::printf("slope past the cap: ours %.6g (= the law's at c_cap), GEOS 0 (and a jump to mu_f), "
              "OpenFOAM 0 (a kink)\n", ours->evaluate(0.8).derivative);
  if (!plot::available()) return;
  plot::Figure figure;
  figure.title = "Maron-Pierce (c* = 0.77) past the cap c_{cap} = 0.95 c*";
  figure.x_label = "c";
  figure.y_label = "{/Symbol m}_s / {/Symbol m}_0";
  figure.log_y = true;
  figure.x_range = "[0.5:0.95]";
  figure.y_range = "[0.8:2e4]";
  plot::Series s_exact{"exact (diverges at c*)", {}, {}, {}, "lines", "lw 2 lc rgb 'black'"};
  plot::Series s_ours{"tangent continuation (this library, C1)", {}, {}, {}, "lines", "lw 3 lc rgb '#1f77b4'"};
  plot::Series s_geos{"GEOS: reset to {/Symbol m}_f (discontinuous)", {}, {}, {}, "lines", "lw 2 dt 2 lc rgb '#d62728'"};
  plot::Series s_foam{"OpenFOAM: min(mu, muMax) (C0)", {}, {}, {}, "lines", "lw 2 dt 3 lc rgb '#2ca02c'"};
  for (int i = 0; i <= 900; ++i) {
    const double c = 0.5 + 0.45 * i / 900.0;
    if (c < c_star * (1 - 1e-3)) {
      s_exact.x.push_back(c);
      s_exact.y.push_back(exact->relative_viscosity(c));
    }
    s_ours.x.push_back(c);
    s_ours.y.push_back(ours->relative_viscosity(c));
    s_geos.x.push_back(c);
    s_geos.y.push_back(geos(c));
    s_foam.x.push_back(c);
    s_foam.y.push_back(openfoam(c));
  }
  figure.series = {s_exact, s_ours, s_geos, s_foam};
  const fs::path png = context.output / "regularization.png";
  plot::to_png(figure, png);
  context.made("regularisation past c*: ours vs GEOS vs OpenFOAM", png);
}

// The demo, in order. Append stages here.
// ---- stage pd-campaign -------------------------------------------------------------

void pd_campaign_stage(DemoContext& context) {
  campaign::CampaignControl control;
  control.progress = campaign::stderr_campaign_progress("demo-campaign");
  const campaign::CampaignOutcome outcome = campaign::run_demo_campaign(context.output, control);
  std::printf("%s\n", outcome.report.c_str());
  std::printf("%s\n", campaign::summary(outcome).c_str());
  for (const auto& [what, path] : outcome.made) context.made(what, path);
  if (!outcome.products.closure.empty() && fs::exists(outcome.products.closure)) {
    context.fresh_closure = outcome.products.closure;
  }
}

// ---- stage frac1d -----------------------------------------------------------------

// The shipped production closure, named: tables/production-closure.yaml of the source tree
// this binary was built from, or of the installed share/suspension/tables. Empty when
// neither exists.
fs::path shipped_closure() {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  for (const fs::path& dir : {fs::path(SUSPENSION_SOURCE_TABLES),
                              self.parent_path().parent_path() / "share/suspension/tables"}) {
    std::error_code error;
    const fs::path file = dir / "production-closure.yaml";
    if (fs::is_regular_file(file, error)) return file;
  }
  return {};
}

// frac1d's default run (frac1d::run_default), called as a library with its closure files
// passed explicitly: the shipped production closure and the one pd-campaign just fitted.
void frac1d_stage(DemoContext& context) {
  std::vector<fs::path> closures;
  if (const fs::path shipped = shipped_closure(); !shipped.empty()) closures.push_back(shipped);
  if (!context.fresh_closure.empty()) closures.push_back(fs::absolute(context.fresh_closure));
  if (closures.empty()) std::printf("(no fitted closure found: frac1d runs its built-in laws only)\n");
  for (const fs::path& file : closures) std::printf("frac1d closure file: %s\n", file.c_str());
  std::fflush(stdout);
  frac1d::RunOptions options;
  options.output = context.output / "frac1d-demo.h5";
  const frac1d::RunOutcome outcome = frac1d::run_default({}, closures, options);
  std::fflush(stdout);
  if (outcome.status != 0) {
    throw Error("frac1d: a run of the default scene failed (status " + std::to_string(outcome.status) +
                "; what was computed is in " + options.output.string() + ")");
  }
  for (const fs::path& file : outcome.written) {
    context.made(file.extension() == ".png" ? "frac1d plot" : "frac1d result (all closures)", file);
  }
}

const std::vector<DemoStage>& stages() {
  static const std::vector<DemoStage> list{
      {"pd-campaign", "a small PD campaign: mu_s/mu0(c), fits, Fig. 3, closure", pd_campaign_stage},
      {"frac1d", "PKN treatment with the built-in, the shipped and the fresh closures", frac1d_stage},
      {"closure-fit", "fit all closures to a synthetic Maron-Pierce table, rank, write the best",
       closure_fit_stage},
      {"regularization", "the C1 continuation past c* against GEOS and OpenFOAM",
       regularization_stage},
  };
  return list;
}

struct DemoArguments {
  std::string output = "demo-output";
  std::vector<std::string> only;
  bool list = false;
};

void run_demo(const DemoArguments& a) {
  if (a.list) {
    for (const DemoStage& stage : stages()) std::printf("%-16s %s\n", stage.name.c_str(), stage.summary.c_str());
    return;
  }
  for (const std::string& name : a.only) {
    bool known = false;
    for (const DemoStage& stage : stages()) known = known || stage.name == name;
    if (!known) {
      std::string names;
      for (const DemoStage& stage : stages()) names += (names.empty() ? "" : " | ") + stage.name;
      throw InputError("<command line>", "--only", name, names, "is not a demo stage");
    }
  }
  DemoContext context;
  context.output = a.output;
  std::error_code error;
  fs::create_directories(context.output, error);
  if (error) throw Error("cannot create the output directory " + a.output + ": " + error.message());
  const auto start = std::chrono::steady_clock::now();
  std::size_t index = 0;
  for (const DemoStage& stage : stages()) {
    ++index;
    if (!a.only.empty() && std::find(a.only.begin(), a.only.end(), stage.name) == a.only.end()) continue;
    std::printf("\n== demo %zu/%zu: %s — %s\n", index, stages().size(), stage.name.c_str(),
                stage.summary.c_str());
    std::fflush(stdout);
    stage.run(context);
    std::fflush(stdout);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("\n== demo done in %.1f s; products in %s/:\n", seconds, a.output.c_str());
  for (const auto& [what, path] : context.products) {
    std::printf("  %-28s %s\n", path.filename().string().c_str(), what.c_str());
  }
}

[[maybe_unused]] const bool registered = suspension::app::register_command(10, [](CLI::App& app) {
  auto arguments = std::make_shared<DemoArguments>();
  auto* demo = app.add_subcommand("demo", "The main job on an embedded default (no input needed)");
  demo->add_option("-o,--output", arguments->output, "output directory")->capture_default_str();
  demo->add_option("--only", arguments->only, "run only these stages (comma separated)")->delimiter(',');
  demo->add_flag("--list", arguments->list, "list the stages and exit");
  demo->callback([arguments] { run_demo(*arguments); });
});

}  // namespace
