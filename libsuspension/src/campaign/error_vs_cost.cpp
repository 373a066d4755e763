// The uncertainty of c*_MP against CPU-hours, from sub-campaigns of the finished runs
// (error_vs_cost.hpp).
#include <suspension/analysis/estimate.hpp>
#include <suspension/campaign/error_vs_cost.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/fit.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace suspension::campaign {
namespace {

const double fractions[] = {0.125, 0.25, 0.5, 1.0};

// One run's eq. (5) value and within-run error over the first `fraction` of its steady
// window, and the CPU seconds up to its end.
struct Window {
  double mu = 0, stderr_mu = 0, cpu_seconds = 0;
  bool ok = false;
};

Window window_of(const SteadySeries& s, int threads, double fraction) {
  Window w;
  const auto n = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(s.v_av.size())));
  if (n < 4 || n > s.v_av.size()) return w;
  const std::span<const double> part(s.v_av.data(), n);
  const auto m = analysis::estimate_mean(part, analysis::ErrorMethod::blocking);
  if (!(m.mean > 0)) return w;
  w.mu = s.density * s.body_force * s.length * s.length / (12.0 * m.mean);  // eq. (5)
  w.stderr_mu = w.mu * m.standard_error / m.mean;
  w.cpu_seconds = threads * (s.wall_before + static_cast<double>(n - 1) * s.wall_per_sample);
  w.ok = std::isfinite(w.mu) && std::isfinite(w.stderr_mu);
  return w;
}

struct Mean {
  double mean = 0, stderr_mean = 0;
};

// The mean of the first k windows, with the error a k-realization campaign has: the
// run-to-run standard deviation measured on all realizations (at this window length),
// divided by sqrt(k). (A sub-campaign's own estimate of its spread is noisy for small k,
// and impossible for k = 1, where only the within-run error would be left: it misses the
// placement spread entirely.) With a single realization in all, its within-run error.
Mean mean_of(const std::vector<Window>& all, std::size_t k) {
  Mean m;
  const std::size_t used = std::min(k, all.size());
  if (used == 0) return m;
  double sum = 0;
  for (std::size_t i = 0; i < used; ++i) sum += all[i].mu;
  m.mean = sum / static_cast<double>(used);
  if (all.size() == 1) {
    m.stderr_mean = all.front().stderr_mu;
    return m;
  }
  double mean_all = 0;
  for (const auto& w : all) mean_all += w.mu;
  mean_all /= static_cast<double>(all.size());
  double ss = 0;
  for (const auto& w : all) ss += (w.mu - mean_all) * (w.mu - mean_all);
  const double sd = std::sqrt(ss / static_cast<double>(all.size() - 1));
  m.stderr_mean = sd / std::sqrt(static_cast<double>(used));
  return m;
}

}  // namespace

ErrorVsCost error_vs_cost(const CampaignScene& scene, const std::vector<RunRecord>& records,
                          const std::filesystem::path& runs_directory) {
  ErrorVsCost out;
  out.fit_set = scene.fit.closure_from;
  out.max_concentration = scene.fit.max_concentration;
  // The steady series of every usable run, read once.
  std::vector<std::pair<const RunRecord*, SteadySeries>> series;
  for (const auto& r : records) {
    if (r.status != "finished" || !std::isfinite(r.viscosity)) continue;
    try {
      // a borrowed c = 0 run (mu0_from) is in its lender's runs folder
      const auto dir = r.borrowed_from.empty() ? runs_directory : scene.output_directory / (r.borrowed_from + ".runs");
      series.emplace_back(&r, read_steady_series(dir / r.file));
    } catch (const Error&) {
      // a run without a steady window takes no part in this analysis
    }
  }
  if (series.empty()) {
    out.note = "no finished run with a steady window";
    return out;
  }
  closure::FitOptions options;
  options.dimension = closure::Dimension::two;
  options.bootstrap_samples = 0;  // the covariance error: cheap, and what is compared here
  options.scale_errors = scene.fit.scale_errors;
  // The fit the closure file comes from: the methods of fit.closure_from, c <= fit.max_concentration;
  // the CPU-hours are those of the runs that feed it.
  std::vector<std::string> methods = scene.methods;
  if (scene.fit.closure_from != "all") methods = {scene.fit.closure_from};

  for (int k = 1; k <= scene.realizations; ++k) {
    for (double f : fractions) {
      CostRow row;
      row.realizations = k;
      row.window_fraction = f;
      closure::FitData data;
      double cpu = 0;
      for (const auto& method : methods) {
        // Every realization's window (in realization order); the first k make the sub-campaign.
        std::map<double, std::vector<std::pair<int, Window>>> by_c;
        for (const auto& [r, s] : series) {
          if (r->group != method) continue;
          const auto w = window_of(s, r->threads, f);
          if (!w.ok) continue;
          by_c[r->concentration].emplace_back(r->realization, w);
          if (r->realization <= k && r->concentration <= scene.fit.max_concentration) cpu += w.cpu_seconds;
        }
        std::map<double, std::vector<Window>> ordered;
        for (auto& [c, list] : by_c) {
          if (c > scene.fit.max_concentration) continue;
          std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
          for (const auto& [realization, w] : list) ordered[c].push_back(w);
        }
        const auto zero = ordered.find(0.0);
        if (zero == ordered.end()) continue;
        const auto kk = static_cast<std::size_t>(k);
        const Mean m0 = mean_of(zero->second, kk);
        for (const auto& [c, windows] : ordered) {
          if (c <= 0) continue;
          const Mean m = mean_of(windows, kk);
          const double mu_r = m.mean / m0.mean;
          const double rel = m.stderr_mean / m.mean, rel0 = m0.stderr_mean / m0.mean;
          const double sigma = mu_r * std::sqrt(rel * rel + rel0 * rel0);
          if (!std::isfinite(mu_r) || !(sigma > 0)) continue;
          data.c.push_back(c);
          data.mu_r.push_back(mu_r);
          data.sigma.push_back(sigma);
        }
      }
      row.cpu_hours = cpu / 3600.0;
      row.points = static_cast<int>(data.c.size());
      if (data.c.size() >= 2) {
        try {
          const auto fit = closure::fit_model(out.model, data, options);
          row.c_star = fit.statistics.parameter_values.at(0);
          row.c_star_stderr = fit.statistics.parameter_stderr.at(0);
          row.chi2_per_dof = fit.statistics.chi2_per_dof;
          row.valid = fit.converged && !fit.at_bound && std::isfinite(row.c_star_stderr) && row.c_star_stderr > 0;
        } catch (const Error&) {
          row.valid = false;
        }
      }
      out.rows.push_back(row);
    }
  }
  std::vector<double> t, err, sigma;
  for (const auto& r : out.rows) {
    if (!r.valid || !(r.cpu_hours > 0)) continue;
    t.push_back(r.cpu_hours);
    err.push_back(r.c_star_stderr);
    sigma.push_back(1.0);  // equal weights in log space: the rows share runs, a fit of the trend
  }
  bool spread = false;
  for (std::size_t i = 1; i < t.size(); ++i) spread = spread || t[i] != t[0];
  if (t.size() >= 2 && spread) {
    out.fit = analysis::fit_power_law(t, err, sigma);
    out.fit_valid = true;
  } else {
    out.note = "fewer than two valid sub-campaign fits: no power law";
  }
  return out;
}

std::string error_vs_cost_csv(const ErrorVsCost& table) {
  std::ostringstream out;
  out << "# uncertainty of the fitted c* (" << table.model
      << ") against CPU-hours, from sub-campaigns of the finished runs\n";
  out << "# realizations k: the first k placements per concentration; window_fraction f: of each steady window\n";
  out << "# errors of a sub-campaign: the run-to-run standard deviation (all realizations, same window) / sqrt(k)\n";
  out << "# fit set: " << table.fit_set << " (fit.closure_from), c <= " << table.max_concentration
      << " (fit.max_concentration); cpu_hours: of the runs that feed it\n";
  if (table.fit_valid) {
    char line[256];
    std::snprintf(line, sizeof line, "# power law: c_star_stderr = %.6g * cpu_hours^(%+.4g) (exponent +- %.2g)\n",
                  table.fit.prefactor, -table.fit.exponent, table.fit.exponent_stderr);
    out << line;
  }
  out << "realizations,window_fraction,cpu_hours,points,valid,c_star,c_star_stderr,chi2_per_dof\n";
  for (const auto& r : table.rows) {
    char line[512];
    std::snprintf(line, sizeof line, "%d,%.6g,%.6g,%d,%d,%.8g,%.6g,%.6g\n", r.realizations, r.window_fraction,
                  r.cpu_hours, r.points, r.valid ? 1 : 0, r.c_star, r.c_star_stderr, r.chi2_per_dof);
    out << line;
  }
  return out.str();
}

void plot_error_vs_cost(const ErrorVsCost& table, const std::string& title, const std::filesystem::path& png) {
  plot::Figure fig;
  fig.title = title;
  fig.x_label = "CPU-hours";
  fig.y_label = "standard error of c*_{MP}";
  fig.log_x = fig.log_y = true;
  std::map<int, plot::Series> by_k;
  double t_min = 0, t_max = 0;
  for (const auto& r : table.rows) {
    if (!r.valid) continue;
    auto& s = by_k[r.realizations];
    s.title = "first " + std::to_string(r.realizations) + " realization" + (r.realizations > 1 ? "s" : "") +
              " per c (windows 1/8 ... 1)";
    s.style = "linespoints";
    s.x.push_back(r.cpu_hours);
    s.y.push_back(r.c_star_stderr);
    t_min = t_min == 0 ? r.cpu_hours : std::min(t_min, r.cpu_hours);
    t_max = std::max(t_max, r.cpu_hours);
  }
  for (auto& [k, s] : by_k) fig.series.push_back(s);
  if (table.fit_valid && t_max > t_min) {
    plot::Series law;
    char text[128];
    std::snprintf(text, sizeof text, "fit %.3g (CPU-hours)^{%+.2f}", table.fit.prefactor, -table.fit.exponent);
    law.title = text;
    law.extra = "dt 2 lw 2";
    for (int i = 0; i <= 20; ++i) {
      const double t = t_min * std::pow(t_max / t_min, i / 20.0);
      law.x.push_back(t);
      law.y.push_back(table.fit.prefactor * std::pow(t, -table.fit.exponent));
    }
    fig.series.push_back(law);
  }
  if (fig.series.empty()) throw Error("no valid sub-campaign fit to plot in " + png.string());
  plot::to_png(fig, png);
}

}  // namespace suspension::campaign
