#include "pictures.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace suspension::channel {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", value);
  return buffer;
}
}  // namespace

void plot_particles(const Snapshot& s, const std::string& title, const std::filesystem::path& png) {
  plot::Figure f;
  f.title = title;
  f.x_label = "x (flow, periodic)";
  f.y_label = "y (across, walls)";
  f.width = 900;
  f.height = 950;
  f.extra_commands = "set size ratio -1\nset key outside top center horizontal\nunset grid";
  f.x_range = "[0:" + number(s.length) + "]";
  plot::Series fluid{"fluid", {}, {}, {}, "dots", "lc rgb '#4a90d9'"};
  plot::Series wall{"wall", {}, {}, {}, "points", "pt 7 ps 0.3 lc rgb '#555555'"};
  plot::Series member{"disc particles", {}, {}, {}, "points", "pt 7 ps 0.25 lc rgb '#d0342c'"};
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    auto& target = s.kind[i] == 1 ? wall : s.kind[i] == 2 ? member : fluid;
    target.x.push_back(s.x[i]);
    target.y.push_back(s.y[i]);
  }
  // More than ~1e4 fluid dots fill the picture uniformly anyway; points then become dots.
  if (fluid.x.size() < 5000) fluid = {"fluid", fluid.x, fluid.y, {}, "points", "pt 7 ps 0.35 lc rgb '#4a90d9'"};
  plot::Series discs{"discs", {}, {}, {}, "circles", "lc rgb 'black' lw 1.5 fs empty"};
  plot::Series orientation{"orientation", {}, {}, {}, "lines", "lc rgb 'black' lw 1.5"};
  for (std::size_t d = 0; d < s.disc_x.size(); ++d) {
    const double r = d < s.disc_radius.size() ? s.disc_radius[d] : 0.0;
    const double angle = d < s.disc_angle.size() ? s.disc_angle[d] : 0.0;
    // A disc across the periodic boundary x = 0 = L is drawn on both sides.
    for (const double shift : {0.0, -s.length, s.length}) {
      const double x = s.disc_x[d] + shift;
      if (shift != 0.0 && (x + r < 0.0 || x - r > s.length)) continue;
      discs.x.push_back(x);
      discs.y.push_back(s.disc_y[d]);
      discs.y_error.push_back(r);  // third column: the circle radius
      orientation.x.insert(orientation.x.end(), {x, x + r * std::cos(angle), nan});
      orientation.y.insert(orientation.y.end(), {s.disc_y[d], s.disc_y[d] + r * std::sin(angle), nan});
    }
  }
  for (auto* series : {&fluid, &wall, &member}) {
    if (!series->x.empty()) f.series.push_back(*series);
  }
  if (!discs.x.empty()) {
    f.series.push_back(discs);
    f.series.push_back(orientation);
  }
  plot::to_png(f, png);
}

void plot_profile(const ProfileEstimate& pe, const Estimates& e, const std::filesystem::path& png) {
  const auto& p = pe.profile;
  plot::Figure v;
  v.title = "steady velocity profile (" + std::to_string(p.samples) + " samples)";
  if (std::isfinite(e.viscosity_profile)) {
    v.title += ": mu_s(profile) = " + number(e.viscosity_profile) + " +- " + number(e.viscosity_profile_stderr) +
               ", mu_s(eq. 5) = " + number(e.viscosity) + " +- " + number(e.viscosity_stderr);
  }
  v.x_label = "y";
  v.y_label = "v_x";
  plot::Series used{"bins in the fit", {}, {}, {}, "yerrorbars", "pt 7 ps 0.6 lc rgb '#1f77b4'"};
  plot::Series left{"bins left out (wall margin)", {}, {}, {}, "yerrorbars", "pt 6 ps 0.6 lc rgb '#999999'"};
  for (std::size_t i = 0; i < p.y.size(); ++i) {
    auto& target = pe.used[i] ? used : left;
    target.x.push_back(p.y[i]);
    target.y.push_back(p.vx[i]);
    target.y_error.push_back(std::isfinite(p.vx_stderr[i]) ? p.vx_stderr[i] : 0.0);
  }
  if (!used.x.empty()) v.series.push_back(used);
  if (!left.x.empty()) v.series.push_back(left);
  if (pe.fit && !p.y.empty()) {
    plot::Series parabola{"fitted parabola, chi2/dof = " + number(pe.fit->reduced_chi_squared), {}, {}, {}, "lines",
                          "lw 2 lc rgb '#d62728'"};
    const double length = p.y.back() + p.y.front();  // bins centred in [0, L]
    for (int k = 0; k <= 200; ++k) {
      const double y = length * k / 200.0;
      parabola.x.push_back(y);
      parabola.y.push_back(pe.fit->evaluate(y));
    }
    v.series.push_back(parabola);
  }
  plot::Figure t;
  t.title = "temperature profile (thermal kinetic energy per particle)";
  t.x_label = "y";
  t.y_label = "T";
  plot::Series temperature{"T(y)", p.y, p.temperature, {}, "yerrorbars", "pt 7 ps 0.6 lc rgb '#ff7f0e'"};
  for (std::size_t i = 0; i < p.y.size(); ++i) {
    temperature.y_error.push_back(std::isfinite(p.temperature_stderr[i]) ? p.temperature_stderr[i] : 0.0);
  }
  t.series.push_back(temperature);
  plot::to_png(std::vector<plot::Figure>{v, t}, 2, 1, png);
}

void plot_series(const Series& s, const Estimates& e, const std::filesystem::path& png) {
  plot::Figure v;
  v.title = "centre-of-mass velocity";
  v.x_label = "t";
  v.y_label = "v_{av}";
  v.series.push_back({"v_{av}(t)", s.time, s.v_av, {}, "lines", "lc rgb '#1f77b4'"});
  if (std::isfinite(e.steady_start_time) && !s.time.empty()) {
    v.extra_commands = "set arrow from " + number(e.steady_start_time) + ", graph 0 to " +
                       number(e.steady_start_time) + ", graph 1 nohead dt 2 lc rgb '#2ca02c'\n" +
                       "set label 'steady from here' at " + number(e.steady_start_time) +
                       ", graph 0.05 offset 0.5,0 tc rgb '#2ca02c'";
    if (std::isfinite(e.v_av)) {
      v.series.push_back({"steady mean " + number(e.v_av) + " +- " + number(e.v_av_stderr),
                          {e.steady_start_time, s.time.back()},
                          {e.v_av, e.v_av},
                          {},
                          "lines",
                          "lw 2 lc rgb '#d62728'"});
    }
  }
  plot::Figure t;
  t.title = "temperature (thermal kinetic energy per fluid particle)";
  t.x_label = "t";
  t.y_label = "T";
  t.series.push_back({"T(t)", s.time, s.temperature, {}, "lines", "lc rgb '#ff7f0e'"});
  plot::to_png(std::vector<plot::Figure>{v, t}, 2, 1, png);
}

}  // namespace suspension::channel
