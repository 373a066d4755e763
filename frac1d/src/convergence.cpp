// Work-precision study on Nordgren's problem (see convergence.hpp).
#include <suspension/common/atomic_file.hpp>
#include <suspension/common/plot.hpp>
#include <suspension/frac1d/convergence.hpp>
#include <suspension/frac1d/nordgren.hpp>
#include <suspension/frac1d/solver.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace suspension::frac1d {
namespace {

plot::Figure figure(const std::string& title, const std::string& x_label,
                    const std::string& y_label) {
  plot::Figure f;
  f.title = title;
  f.x_label = x_label;
  f.y_label = y_label;
  return f;
}

// The verification case: h = 20 m, E' = 25 GPa, mu = 0.1 Pa s, q0 = 0.02 m^3/s, T = 100 s,
// started from the similarity solution at t0 = 0.01 s (four decades before T, so that the
// discrete solution has settled on its own self-similar attractor).
Params nordgren_params(int cells, double rtol, JacobianMode jacobian) {
  Params p;
  p.height = 20.0;
  p.plane_strain_modulus = 2.5e10;
  p.viscosity = 0.1;
  p.schedule = {{100.0, 0.0, 0.02}};
  p.closure = closure::make("einstein", 0.0, 2.0);
  p.cells = cells;
  p.rtol = rtol;
  p.atol = 1e-4 * rtol;  // absolute on m^3 / m: far below every cell volume from t0 on
  p.start_time = 0.01;
  p.jacobian = jacobian;
  return p;
}

}  // namespace

WorkPrecisionReport work_precision(const WorkPrecisionOptions& options) {
  WorkPrecisionReport report;
  const NordgrenSimilarity similarity(4000);
  const Params base = nordgren_params(4, 1e-6, JacobianMode::bordered);
  report.time = base.end_time();
  report.exact_length = similarity.length(base.plane_strain_modulus, 0.02, base.viscosity,
                                          base.height, report.time);
  report.exact_width = similarity.inlet_width(base.plane_strain_modulus, 0.02, base.viscosity,
                                              base.height, report.time);
  const auto measure = [&](int cells, double rtol, JacobianMode mode) {
    WorkPrecisionPoint point;
    point.cells = cells;
    point.rtol = rtol;
    point.jacobian = mode == JacobianMode::bordered ? "bordered" : "banded";
    std::vector<double> walls;
    for (int r = 0; r < std::max(1, options.repeats); ++r) {
      const Params p = nordgren_params(cells, rtol, mode);
      point.atol = p.atol;
      const Result result = run(p);
      walls.push_back(result.statistics.wall_seconds);
      point.steps = result.statistics.steps;
      point.rhs_evaluations =
          result.statistics.rhs_evaluations + result.statistics.jacobian_rhs_evaluations;
      point.nonlinear_failures = result.statistics.nonlinear_failures;
      point.length_error = std::abs(result.history.length.back() / report.exact_length - 1.0);
      point.width_error = std::abs(result.history.inlet_width.back() / report.exact_width - 1.0);
    }
    std::sort(walls.begin(), walls.end());
    point.wall_seconds = walls[walls.size() / 2];
    report.points.push_back(point);
  };
  for (double rtol : options.rtols)
    for (int cells : options.cells) measure(cells, rtol, JacobianMode::bordered);
  if (options.compare_banded)
    for (double rtol : options.rtols) measure(100, rtol, JacobianMode::banded);
  // Orders at the tightest tolerance.
  const double tight = *std::min_element(options.rtols.begin(), options.rtols.end());
  std::map<int, const WorkPrecisionPoint*> by_cells;
  for (const auto& p : report.points)
    if (p.rtol == tight && p.jacobian == "bordered") by_cells[p.cells] = &p;
  for (auto it = by_cells.begin(); it != by_cells.end(); ++it) {
    auto next = std::next(it);
    if (next == by_cells.end()) break;
    const double ratio = static_cast<double>(next->first) / it->first;
    report.order_cells.push_back(it->first);
    report.length_order.push_back(std::log(it->second->length_error / next->second->length_error) /
                                  std::log(ratio));
    report.width_order.push_back(std::log(it->second->width_error / next->second->width_error) /
                                 std::log(ratio));
  }
  return report;
}

std::string write_work_precision(const WorkPrecisionReport& report,
                                 const std::filesystem::path& dir, const std::string& command) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "# frac1d work-precision on Nordgren's problem; made by: " << command << "\n";
  csv << "cells,rtol,atol,jacobian,wall_seconds,steps,rhs_evaluations,nonlinear_failures,"
         "length_rel_error,inlet_width_rel_error\n";
  char line[512];
  for (const auto& p : report.points) {
    std::snprintf(line, sizeof line, "%d,%.1e,%.1e,%s,%.6f,%ld,%ld,%ld,%.6e,%.6e\n", p.cells,
                  p.rtol, p.atol, p.jacobian.c_str(), p.wall_seconds, p.steps, p.rhs_evaluations,
                  p.nonlinear_failures, p.length_error, p.width_error);
    csv << line;
  }
  write_text_atomically(dir / "work_precision.csv", csv.str());

  std::ostringstream txt;
  txt << "frac1d work-precision report: Nordgren's zero-leak-off PKN problem\n"
      << "  h = 20 m, E' = 2.5e10 Pa, mu = 0.1 Pa s, q0 = 0.02 m^3/s (one wing), T = "
      << report.time << " s, start t0 = 0.01 s\n"
      << "  exact l(T) = " << report.exact_length << " m, w(0,T) = " << report.exact_width
      << " m (similarity constants from nordgren.cpp)\n"
      << "  made by: " << command << "\n"
      << "  wall: median of the repeats, one core\n\n";
  std::snprintf(line, sizeof line, "%6s %8s %9s %10s %7s %8s %6s %12s %12s\n", "cells", "rtol",
                "jacobian", "wall [s]", "steps", "f-evals", "ncf", "err l", "err w(0)");
  txt << line;
  for (const auto& p : report.points) {
    std::snprintf(line, sizeof line, "%6d %8.0e %9s %10.4f %7ld %8ld %6ld %12.3e %12.3e\n",
                  p.cells, p.rtol, p.jacobian.c_str(), p.wall_seconds, p.steps, p.rhs_evaluations,
                  p.nonlinear_failures, p.length_error, p.width_error);
    txt << line;
  }
  txt << "\nobserved order in the cell size (tightest tolerance):\n";
  for (std::size_t k = 0; k < report.order_cells.size(); ++k) {
    std::snprintf(line, sizeof line, "  %4d -> %4d cells: p(l) = %5.2f   p(w0) = %5.2f\n",
                  report.order_cells[k], 2 * report.order_cells[k], report.length_order[k],
                  report.width_order[k]);
    txt << line;
  }
  write_text_atomically(dir / "work_precision.txt", txt.str());

  if (plot::available()) {
    plot::Figure el = figure("Relative error of l(T) against work", "wall-clock [s]",
                             "|l / l_{exact} - 1|");
    plot::Figure ew = figure("Relative error of w(0,T) against work", "wall-clock [s]",
                    "|w(0) / w(0)_{exact} - 1|");
    plot::Figure nl = figure("Error against cells (tightest tolerance)", "cells", "relative error");
    for (auto* f : {&el, &ew, &nl}) {
      f->log_x = f->log_y = true;
      f->width = 1100;
      f->extra_commands = "set format y '10^{%L}'\nset key outside right top";
    }
    std::map<std::string, plot::Series> sl, sw;
    for (const auto& p : report.points) {
      char key[64];
      std::snprintf(key, sizeof key, "%s rtol %.0e", p.jacobian.c_str(), p.rtol);
      auto& a = sl[key];
      auto& b = sw[key];
      a.title = b.title = key;
      a.style = b.style = "linespoints";
      a.x.push_back(p.wall_seconds);
      a.y.push_back(p.length_error);
      b.x.push_back(p.wall_seconds);
      b.y.push_back(p.width_error);
    }
    for (auto& [k, s] : sl) el.series.push_back(s);
    for (auto& [k, s] : sw) ew.series.push_back(s);
    const double tight = report.points.empty() ? 0 : [&] {
      double t = 1;
      for (const auto& p : report.points) t = std::min(t, p.rtol);
      return t;
    }();
    plot::Series cl{"l(T)", {}, {}, {}, "linespoints", "lw 2"};
    plot::Series cw{"w(0,T)", {}, {}, {}, "linespoints", "lw 2"};
    plot::Series ref{"slope -2", {}, {}, {}, "lines", "dt 2"};
    for (const auto& p : report.points) {
      if (p.rtol != tight || p.jacobian != "bordered") continue;
      cl.x.push_back(p.cells);
      cl.y.push_back(p.length_error);
      cw.x.push_back(p.cells);
      cw.y.push_back(p.width_error);
    }
    if (!cl.x.empty()) {
      for (double n : cl.x) {
        ref.x.push_back(n);
        ref.y.push_back(cl.y.front() * std::pow(cl.x.front() / n, 2.0));
      }
    }
    nl.series = {cl, cw, ref};
    plot::to_png({el, ew, nl}, 3, 1, dir / "work_precision.png");
  }
  return txt.str();
}

}  // namespace suspension::frac1d
