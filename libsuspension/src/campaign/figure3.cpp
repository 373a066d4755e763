// Fig. 3 of the seed paper from a campaign's table (table.hpp: plot_figure3).
#include <suspension/campaign/table.hpp>
#include <suspension/io/plot.hpp>

#include <algorithm>
#include <cmath>

#include "products_detail.hpp"

namespace suspension::campaign {
using detail::g;
using detail::sample_curve;

namespace {
// A method's name in figure legends: "PD", "SPH" (other names as they are).
std::string method_label(const std::string& method) {
  return method == "pd" ? "PD" : method == "sph" ? "SPH" : method;
}
}  // namespace

void plot_figure3(const CampaignScene& scene, const CampaignTable& table, const std::filesystem::path& png) {
  plot::Figure fig;
  std::string methods;
  for (const auto& m : scene.methods) methods += (methods.empty() ? "" : " + ") + m;
  fig.title = "Relative viscosity: " + scene.name + " (" + methods + ", N = " + std::to_string(scene.fluid_particles) +
              ", " + std::to_string(scene.realizations) + (scene.realizations == 1 ? " realization" : " realizations") +
              ", bars: mean +- std" +
              (table.runs_finished + table.runs_failed < table.runs_planned
                   ? "; incomplete: " + std::to_string(table.runs_finished) + " of " + std::to_string(table.runs_planned) +
                         " runs"
                   : std::string()) +
              ")";
  fig.x_label = "proppant concentration c";
  fig.y_label = "mu_s / mu_s(0)";
  fig.x_range = "[-0.01:0.63]";
  const char* styles[] = {"pt 7 ps 1.3 lc rgb '#1f4e9a'", "pt 5 ps 1.3 lc rgb '#b2182b'"};
  int k = 0;
  double top = 1, bottom = 1;
  for (const auto& mt : table.methods) {
    plot::Series s;
    s.title = method_label(mt.method);
    s.style = "yerrorbars";
    s.extra = styles[k++ % 2];
    for (const auto& r : mt.rows) {
      if (!std::isfinite(r.mu_r)) continue;
      s.x.push_back(r.concentration + (k == 2 ? 0.004 : 0.0));  // SPH a little to the right
      s.y.push_back(r.mu_r);
      s.y_error.push_back(std::isfinite(r.mu_r_std) ? r.mu_r_std : r.mu_r_stderr);
      top = std::max(top, r.mu_r + (std::isfinite(r.mu_r_std) ? r.mu_r_std : 0.0));
      bottom = std::min(bottom, r.mu_r - (std::isfinite(r.mu_r_std) ? r.mu_r_std : 0.0));
    }
    if (!s.x.empty()) fig.series.push_back(s);
  }
  plot::Series einstein;
  einstein.title = "Einstein 2D, 1 + 2c (eq. 1)";
  einstein.extra = "lw 2 lc rgb 'black'";
  for (int i = 0; i <= 60; ++i) {
    einstein.x.push_back(i / 100.0);
    einstein.y.push_back(1 + 2 * i / 100.0);
  }
  fig.series.push_back(einstein);
  {
    // The paper's result (its Fig. 3: Maron-Pierce with c* = 0.77), to compare against.
    const auto paper = closure::make("maron-pierce", 0.77, 2.0);
    plot::Series s;
    s.title = "the paper: Maron-Pierce, c* = 0.77";
    s.extra = "lw 1 dt 3 lc rgb '#707070'";
    sample_curve(*paper, 0.62, 124, s.x, s.y);
    fig.series.push_back(s);
  }
  if (const FitSet* set = table.best_set()) {
    const std::string fitted = set->name == "all" ? std::string() : " to " + method_label(set->name);
    const struct {
      const char* model;
      const char* name;
      const char* style;
    } curves[] = {{"mooney", "Mooney (eq. 2)", "lw 2 dt 2 lc rgb '#4dac26'"},
                  {"maron-pierce", "Maron-Pierce (eq. 3)", "lw 2 dt 1 lc rgb '#d01c8b'"},
                  {"krieger-dougherty", "Krieger-Dougherty (eq. 4)", "lw 2 dt 4 lc rgb '#e66101'"}};
    for (const auto& curve : curves) {
      for (const auto& fit : set->fits) {
        if (fit.model() != curve.model || !fit.converged || fit.at_bound) continue;
        plot::Series s;
        s.title = std::string(curve.name) + fitted + ", c* = " + g(fit.closure->critical_concentration(), 3);
        s.extra = curve.style;
        sample_curve(*fit.closure, std::min(0.62, 0.985 * fit.closure->critical_concentration()), 124, s.x, s.y);
        fig.series.push_back(s);
      }
    }
  }
  if (top > 30.0) {
    // Jammed points (mu_r ~ 100, e.g. a lattice with single-layer gaps at modest N) would
    // flatten every other point on a linear axis: log axis, from 0.8.
    fig.log_y = true;
    fig.y_range = "[0.8:" + g(1.5 * top, 3) + "]";
  } else {
    fig.y_range = "[" + g(std::min(0.8, bottom - 0.1), 3) + ":" + g(std::max(3.0, 1.15 * top), 3) + "]";
  }
  plot::to_png(fig, png);
}

}  // namespace suspension::campaign
