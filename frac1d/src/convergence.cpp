// Work-precision study on Nordgren's problem (see convergence.hpp).
#include <suspension/io/atomic_file.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/frac1d/convergence.hpp>
#include <suspension/frac1d/nordgren.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/solver.hpp>

#include <suspension/core/error.hpp>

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

std::vector<FrontCase> front_cases() {
  const auto base = [](double leakoff, std::vector<Stage> schedule) {
    Params p;
    p.height = 20.0;
    p.plane_strain_modulus = 2.5e10;
    p.viscosity = 0.1;
    p.leakoff_coefficient = leakoff;
    p.schedule = std::move(schedule);
    p.max_concentration = 0.6;
    p.closure = prepare_closure(*closure::make("maron-pierce", 0.77, 2.0), p.max_concentration);
    p.closure_label = "maron-pierce";
    p.bridging_factor = 0.0;  // the verification is of transport; bridging has its own tests
    p.cells = 200;
    p.rtol = 1e-6;
    p.atol = 1e-10;
    return p;
  };
  return {
      {"pad-slurry", "pad 50 s, then c = 0.4 to 500 s; no leak-off (issue 17's case)",
       base(0.0, {{50.0, 0.0, 0.02}, {500.0, 0.4, 0.02}})},
      {"pad-slurry-carter", "pad 50 s, then c = 0.3 to 500 s; Carter leak-off C_L = 1e-5 m/s^0.5",
       base(1e-5, {{50.0, 0.0, 0.02}, {500.0, 0.3, 0.02}})},
      {"pad-two-slurries", "pad 50 s, c = 0.2 to 250 s, c = 0.4 to 500 s; no leak-off",
       base(0.0, {{50.0, 0.0, 0.02}, {250.0, 0.2, 0.02}, {500.0, 0.4, 0.02}})},
  };
}

Params front_case_params(const FrontCase& c, int cells, double rtol, ProppantScheme scheme) {
  Params p = c.params;
  p.cells = cells;
  p.rtol = rtol;
  p.atol = 1e-4 * rtol;  // m^3 / m: far below every cell volume (1e-10 at the default rtol)
  p.proppant_scheme = scheme;
  p.max_steps = 2000000;
  return p;
}

namespace {

FrontPoint measure_front(const FrontCase& c, int cells, double rtol, ProppantScheme scheme,
                         int repeats) {
  FrontPoint point;
  point.scheme = scheme == ProppantScheme::muscl ? "muscl" : "front-tracking";
  point.cells = cells;
  point.rtol = rtol;
  std::vector<double> walls;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const Params p = front_case_params(c, cells, rtol, scheme);
    point.atol = p.atol;
    const Result result = run(p);
    if (result.status != Status::completed)
      throw Error("frac1d convergence: case " + c.name + " (" + point.scheme + ", " +
                  std::to_string(cells) + " cells) did not complete: " + result.message);
    walls.push_back(result.statistics.wall_seconds);
    point.steps = result.statistics.steps;
    point.rhs_evaluations =
        result.statistics.rhs_evaluations + result.statistics.jacobian_rhs_evaluations;
    point.nonlinear_failures = result.statistics.nonlinear_failures;
    const History& h = result.history;
    point.value = {h.length.back(), h.inlet_width.back(), h.inlet_net_pressure.back(),
                   h.proppant_front.back()};
  }
  std::sort(walls.begin(), walls.end());
  point.wall_seconds = walls[walls.size() / 2];
  return point;
}

// f(value) applied to the four quantities
template <class F>
FrontValues each(const FrontValues& a, const FrontValues& b, const FrontValues& c, F f) {
  return {f(a.length, b.length, c.length), f(a.width, b.width, c.width),
          f(a.pressure, b.pressure, c.pressure), f(a.front, b.front, c.front)};
}

}  // namespace

FrontCaseReport front_convergence(const FrontCase& c, const WorkPrecisionOptions& options) {
  FrontCaseReport report;
  report.name = c.name;
  report.description = c.description;
  for (double rtol : options.front_rtols)
    for (int cells : options.front_cells)
      report.points.push_back(measure_front(c, cells, rtol, ProppantScheme::front_tracking,
                                            options.repeats));
  for (int cells : options.muscl_cells)
    report.points.push_back(measure_front(c, cells, 1e-8, ProppantScheme::muscl, options.repeats));
  report.at_default = measure_front(c, 200, 1e-6, ProppantScheme::front_tracking, options.repeats);
  // Orders and the reference from the tightest tolerance's front-tracking sequence.
  const double tight = *std::min_element(options.front_rtols.begin(), options.front_rtols.end());
  std::vector<const FrontPoint*> seq;
  for (const auto& p : report.points)
    if (p.rtol == tight && p.scheme == "front-tracking") seq.push_back(&p);
  std::sort(seq.begin(), seq.end(), [](auto* a, auto* b) { return a->cells < b->cells; });
  for (std::size_t k = 0; k + 2 < seq.size(); ++k) {
    report.order_cells.push_back(seq[k]->cells);
    report.order.push_back(each(seq[k]->value, seq[k + 1]->value, seq[k + 2]->value,
                                [](double a, double b, double d) {
                                  return std::log2(std::abs(a - b) / std::abs(b - d));
                                }));
  }
  if (seq.size() >= 2) {
    // Richardson with the observed order of the last triple (2 if there is none), bounded
    // to [1, 3] so that a noisy triple cannot throw the reference far.
    const FrontValues p = report.order.empty() ? FrontValues{2, 2, 2, 2} : report.order.back();
    const auto& fine = seq.back()->value;
    const auto& coarse = seq[seq.size() - 2]->value;
    report.reference = each(fine, coarse, p, [](double f, double g, double order) {
      const double q = std::clamp(std::isfinite(order) ? order : 2.0, 1.0, 3.0);
      return f + (f - g) / (std::pow(2.0, q) - 1.0);
    });
  }
  const auto errors = [&](FrontPoint& p) {
    p.error = each(p.value, report.reference, report.reference,
                   [](double v, double r, double) { return std::abs(v / r - 1.0); });
  };
  for (auto& p : report.points) errors(p);
  errors(report.at_default);
  return report;
}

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
  if (options.fronts)
    for (const FrontCase& c : front_cases()) report.fronts.push_back(front_convergence(c, options));
  return report;
}

namespace {

void write_fronts(const WorkPrecisionReport& report, const std::filesystem::path& dir,
                  const std::string& command, std::ostringstream& txt) {
  char line[512];
  std::ostringstream csv;
  csv << "# frac1d work-precision on pad-then-slurry schedules (issue 17); made by: " << command
      << "\n# errors relative to the Richardson extrapolation of the finest two front-tracking "
         "grids at the tightest rtol; units: l, front [m], w0 [m], p0 [Pa]\n";
  csv << "case,scheme,cells,rtol,atol,wall_seconds,steps,rhs_evaluations,nonlinear_failures,"
         "length,inlet_width,inlet_net_pressure,proppant_front,length_rel_error,"
         "inlet_width_rel_error,inlet_pressure_rel_error,front_rel_error\n";
  for (const auto& c : report.fronts) {
    for (const auto& p : c.points) {
      std::snprintf(line, sizeof line,
                    "%s,%s,%d,%.1e,%.1e,%.6f,%ld,%ld,%ld,%.12g,%.12g,%.12g,%.12g,%.6e,%.6e,%.6e,%.6e\n",
                    c.name.c_str(), p.scheme.c_str(), p.cells, p.rtol, p.atol, p.wall_seconds,
                    p.steps, p.rhs_evaluations, p.nonlinear_failures, p.value.length,
                    p.value.width, p.value.pressure, p.value.front, p.error.length, p.error.width,
                    p.error.pressure, p.error.front);
      csv << line;
    }
  }
  write_text_atomically(dir / "work_precision_fronts.csv", csv.str());

  txt << "\n\nPad-then-slurry schedules (issue 17): h = 20 m, E' = 2.5e10 Pa, mu0 = 0.1 Pa s,\n"
         "  q0 = 0.02 m^3/s, Maron-Pierce c* = 0.77 (A = 2), c_max = 0.6, bridging off, T = 500 s.\n"
         "  Errors against the Richardson extrapolation (observed order) of the finest two\n"
         "  front-tracking grids at the tightest rtol; muscl = the limited scheme, for comparison.\n";
  for (const auto& c : report.fronts) {
    txt << "\n" << c.name << ": " << c.description << "\n";
    std::snprintf(line, sizeof line,
                  "  reference: l = %.10g m, w(0) = %.10g m, p(0) = %.10g Pa, front = %.10g m\n",
                  c.reference.length, c.reference.width, c.reference.pressure, c.reference.front);
    txt << line;
    std::snprintf(line, sizeof line, "%16s %6s %8s %9s %7s %6s %11s %11s %11s %11s\n", "scheme",
                  "cells", "rtol", "wall [s]", "steps", "ncf", "err l", "err w(0)", "err p(0)",
                  "err front");
    txt << line;
    for (const auto& p : c.points) {
      std::snprintf(line, sizeof line, "%16s %6d %8.0e %9.4f %7ld %6ld %11.3e %11.3e %11.3e %11.3e\n",
                    p.scheme.c_str(), p.cells, p.rtol, p.wall_seconds, p.steps,
                    p.nonlinear_failures, p.error.length, p.error.width, p.error.pressure,
                    p.error.front);
      txt << line;
    }
    const auto& d = c.at_default;
    std::snprintf(line, sizeof line,
                  "  default resolution (200 cells, rtol 1e-6, atol 1e-10): errors l %.2e, w(0) "
                  "%.2e, p(0) %.2e, front %.2e; %.3f s\n",
                  d.error.length, d.error.width, d.error.pressure, d.error.front, d.wall_seconds);
    txt << line;
    txt << "  observed order (front tracking, tightest rtol, successive differences):\n";
    for (std::size_t k = 0; k < c.order_cells.size(); ++k) {
      const auto& o = c.order[k];
      std::snprintf(line, sizeof line,
                    "    %4d -> %4d -> %4d cells: p(l) = %5.2f  p(w0) = %5.2f  p(p0) = %5.2f  "
                    "p(front) = %5.2f\n",
                    c.order_cells[k], 2 * c.order_cells[k], 4 * c.order_cells[k], o.length,
                    o.width, o.pressure, o.front);
      txt << line;
    }
  }

  if (!plot::available()) return;
  std::vector<plot::Figure> panels;
  for (const auto& c : report.fronts) {
    plot::Figure work = figure(c.name + ": error of l(T) against work", "wall-clock [s]",
                               "|l / l_{ref} - 1|");
    plot::Figure cells = figure(c.name + ": errors against cells", "cells", "relative error");
    for (auto* f : {&work, &cells}) {
      f->log_x = f->log_y = true;
      f->width = 1100;
      f->extra_commands = "set format y '10^{%L}'\nset key outside right top";
    }
    std::map<std::string, plot::Series> by_key;
    for (const auto& p : c.points) {
      char key[64];
      std::snprintf(key, sizeof key, "%s rtol %.0e", p.scheme.c_str(), p.rtol);
      auto& series = by_key[key];
      series.title = key;
      series.style = "linespoints";
      series.x.push_back(p.wall_seconds);
      series.y.push_back(std::max(p.error.length, 1e-16));
    }
    for (auto& [k, series] : by_key) work.series.push_back(series);
    const double tight = [&] {
      double t = 1;
      for (const auto& p : c.points) t = std::min(t, p.rtol);
      return t;
    }();
    const char* names[4] = {"l", "w(0)", "p(0)", "front"};
    for (const char* scheme : {"front-tracking", "muscl"}) {
      const bool muscl = std::string(scheme) == "muscl";
      for (int q = 0; q < 4; ++q) {
        if (q == 2) continue;  // p(0) = E' w(0)/(2h): the same relative error as w(0)
        plot::Series s{std::string(scheme) + " " + names[q], {}, {}, {}, "linespoints",
                       muscl ? "dt 2" : "lw 2"};
        for (const auto& p : c.points) {
          if (p.scheme != scheme || (!muscl && p.rtol != tight)) continue;
          const double e[4] = {p.error.length, p.error.width, p.error.pressure, p.error.front};
          s.x.push_back(p.cells);
          s.y.push_back(std::max(e[q], 1e-16));
        }
        if (!s.x.empty()) cells.series.push_back(s);
      }
    }
    plot::Series ref{"slope -2", {}, {}, {}, "lines", "dt 3 lc rgb 'black'"};
    for (const auto& p : c.points) {
      if (p.scheme != "front-tracking" || p.rtol != tight) continue;
      if (ref.x.empty()) ref.y.push_back(std::max(p.error.width, 1e-12));
      else ref.y.push_back(ref.y.front() * std::pow(ref.x.front() / p.cells, 2.0));
      ref.x.push_back(p.cells);
    }
    cells.series.push_back(ref);
    panels.push_back(work);
    panels.push_back(cells);
  }
  plot::to_png(panels, static_cast<int>(report.fronts.size()), 2,
               dir / "work_precision_fronts.png");
}

}  // namespace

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
  if (!report.fronts.empty()) write_fronts(report, dir, command, txt);
  write_text_atomically(dir / "work_precision.txt", txt.str());
  return txt.str();
}

}  // namespace suspension::frac1d
