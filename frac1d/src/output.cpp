// frac1d result files, plots and reports (see output.hpp).
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/frac1d/output.hpp>
#include <suspension/frac1d/scene_parameters.hpp>

#include <cstdio>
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

std::string join(const std::string& group, const std::string& path) {
  return group.empty() ? path : group + path;
}

}  // namespace

void write_run(h5::File& file, const std::string& group, const SceneRun& run) {
  const Result& r = run.result;
  const History& h = r.history;
  const std::string hist = join(group, "/history/");
  file.write(hist + "time", h.time, "s");
  file.write(hist + "length", h.length, "m");
  file.write(hist + "front_speed", h.front_speed, "m/s");
  file.write(hist + "inlet_width", h.inlet_width, "m");
  file.write(hist + "inlet_net_pressure", h.inlet_net_pressure, "Pa");
  file.write(hist + "proppant_front", h.proppant_front, "m");
  file.write(hist + "injected_volume", h.injected_volume, "m^3");
  file.write(hist + "fracture_volume", h.fracture_volume, "m^3");
  file.write(hist + "leaked_volume", h.leaked_volume, "m^3");
  file.write(hist + "leaked_volume_closed_form", h.leaked_volume_closed_form, "m^3");
  file.write(hist + "scheduled_proppant", h.scheduled_proppant, "m^3");
  file.write(hist + "injected_proppant", h.injected_proppant, "m^3");
  file.write(hist + "fracture_proppant", h.fracture_proppant, "m^3");
  file.write(hist + "max_concentration", h.max_concentration, "1");
  // Issue 12: how much of the proppant lay where the closure is extrapolated.
  file.write(hist + "proppant_above_valid_range", h.proppant_above_valid_range, "m^3");
  file.set_attribute(hist + "proppant_above_valid_range", "meaning",
                     "proppant volume in the fracture at concentrations above the closure's "
                     "valid range (c > closure_valid_max), where mu_r is extrapolated");
  file.set_attribute(hist + "proppant_above_valid_range", "closure_valid_max", r.closure_valid_max);
  file.set_attribute(hist + "proppant_above_valid_range", "closure_valid_max.units", "1");
  for (std::size_t k = 0; k < r.profiles.size(); ++k) {
    const Profile& pr = r.profiles[k];
    const std::string g = join(group, "/profiles/" + std::to_string(k));
    file.write(g + "/x", pr.x, "m");
    file.write(g + "/width", pr.width, "m");
    file.write(g + "/concentration", pr.concentration, "1");
    file.write(g + "/net_pressure", pr.net_pressure, "Pa");
    file.write(g + "/flux", pr.flux, "m^3/s");
    file.set_attribute(g, "time", pr.time);
    file.set_attribute(g, "time.units", "s");
    file.set_attribute(g, "length", pr.length);
    file.set_attribute(g, "length.units", "m");
  }
  const std::string so = join(group, "/screenout");
  file.create_group(so);
  std::vector<double> st, sx;
  std::string kinds;
  for (const auto& s : r.screenouts) {
    st.push_back(s.time);
    sx.push_back(s.position);
    kinds += (kinds.empty() ? "" : ",") + s.kind;
  }
  file.write(so + "/time", st, "s");
  file.write(so + "/position", sx, "m");
  file.write_string(so + "/kind", kinds);

  const std::string sv = join(group, "/solver");
  file.create_group(sv);
  const SolverStatistics& s = r.statistics;
  const std::pair<const char*, long> counts[] = {
      {"steps", s.steps},
      {"rhs_evaluations", s.rhs_evaluations},
      {"jacobian_rhs_evaluations", s.jacobian_rhs_evaluations},
      {"jacobian_evaluations", s.jacobian_evaluations},
      {"linear_setups", s.linear_setups},
      {"error_test_failures", s.error_test_failures},
      {"nonlinear_iterations", s.nonlinear_iterations},
      {"nonlinear_failures", s.nonlinear_failures},
      {"root_evaluations", s.root_evaluations},
      {"reinitializations", s.reinitializations},
      {"last_order", s.last_order},
      {"unknowns", s.unknowns},
      {"bandwidth_lower", s.bandwidth_lower},
      {"bandwidth_upper", s.bandwidth_upper}};
  for (const auto& [name, value] : counts) file.set_attribute(sv, name, static_cast<std::int64_t>(value));
  file.set_attribute(sv, "last_step", s.last_step);
  file.set_attribute(sv, "wall_seconds", s.wall_seconds);
  file.set_attribute(sv, "status", status_name(r.status));
  file.set_attribute(sv, "message", r.message);
  file.set_attribute(sv, "start_time", r.start_time);
  file.set_attribute(sv, "start_state", r.start_state);
  file.set_attribute(sv, "volume_balance_error", r.volume_balance_error);
  file.set_attribute(sv, "proppant_balance_error", r.proppant_balance_error);
  file.set_attribute(sv, "min_width", r.min_width);
  file.set_attribute(sv, "min_concentration", r.min_concentration);
  file.set_attribute(sv, "max_concentration", r.max_concentration);
  file.set_attribute(sv, "closure_valid_max", r.closure_valid_max);
  file.set_attribute(sv, "closure_valid_max.units", "1 (proppant volume fraction)");
  file.set_attribute(sv, "closure_valid_max.meaning",
                     "upper end of the closure's valid range (its file's valid_range, else the "
                     "law's domain end c*; inf: no bound known)");
  file.set_attribute(sv, "max_fraction_above_valid_range", r.max_fraction_above_valid_range);
  file.set_attribute(sv, "max_fraction_above_valid_range.units", "1 (of the proppant in the fracture)");
  file.set_attribute(sv, "max_fraction_above_valid_range.meaning",
                     "largest fraction, over the history, of the proppant in the fracture that "
                     "lay at c > closure_valid_max");
  file.set_attribute(sv, "time_of_max_fraction_above_valid_range",
                     r.time_of_max_fraction_above_valid_range);
  file.set_attribute(sv, "time_of_max_fraction_above_valid_range.units", "s");
  file.set_attribute(sv, "method", "CVODE BDF (orders 1-5), Newton with banded LU + rank-2 "
                                   "Woodbury (bordered band), coloured finite-difference Jacobian");

  write_scene_attributes(file, join(group, "/scene"), run.scene);
}

void write_scene_attributes(h5::File& file, const std::string& sc, const Scene& scene) {
  using engine::ParameterType;
  const Params& p = scene.params;
  file.write_string(sc + "/yaml", scene.text);
  file.set_attribute(sc, "source", scene.source);
  // Every described key with an attribute (scene_parameters.cpp): a number as "<attribute>"
  // with "<attribute>.units", an integer too (a double, as these files always had it), a
  // choice or a text as its name.
  for (const auto& e : scene_parameters()) {
    if (e.attribute.empty()) continue;
    const std::string name(e.attribute);
    switch (e.type) {
      case ParameterType::number:
        file.set_attribute(sc, name, e.get(scene));
        file.set_attribute(sc, name + ".units", std::string(e.units));
        break;
      case ParameterType::integer:
        if (e.written_as_number) {
          file.set_attribute(sc, name, e.get(scene));
        } else {
          file.set_attribute(sc, name, e.get_integer(scene));
        }
        if (!e.units.empty()) file.set_attribute(sc, name + ".units", std::string(e.units));
        break;
      case ParameterType::choice:
        file.set_attribute(sc, name, std::string(e.choices.at(static_cast<std::size_t>(e.get(scene)))));
        break;
      case ParameterType::text: file.set_attribute(sc, name, e.get_text(scene)); break;
      case ParameterType::flag:
      case ParameterType::named_flag:
        throw Error("frac1d: scene key '" + std::string(e.key) + "': no attribute writer for its type");
      case ParameterType::structured: break;  // below
    }
  }
  // The structured keys, at the attributes the table names: the closure as used, one value
  // per stage (with the units of until and rate; concentration's were never written), the
  // output times.
  const auto put = [&](std::string_view key, const std::vector<double>& values, bool units) {
    const auto& e = scene_parameter(key);
    const std::string name(e.attribute);
    file.set_attribute(sc, name, values);
    if (units) file.set_attribute(sc, name + ".units", std::string(e.units));
  };
  file.set_attribute(sc, std::string(scene_parameter("fluid.closure").attribute), scene.closure_source);
  std::vector<double> until, conc, rate;
  for (const Stage& stage : p.schedule) {
    until.push_back(stage.until);
    conc.push_back(stage.concentration);
    rate.push_back(stage.rate);
  }
  put("injection.schedule[k].until", until, true);
  put("injection.schedule[k].concentration", conc, false);
  put("injection.schedule[k].rate", rate, true);
  put("output.times", p.output_times, true);
}

void write_result_file(const std::filesystem::path& path, const std::vector<SceneRun>& runs) {
  AtomicFile out(path);
  {
    h5::File file = h5::File::create(out.temp_path());
    h5::write_provenance(file, "frac1d result: PKN fracture with proppant (issue 4)");
    if (runs.size() == 1) {
      write_run(file, "", runs.front());
    } else {
      for (const SceneRun& run : runs) write_run(file, "/runs/" + run.scene.name, run);
    }
    file.close();
  }
  out.commit();
}

std::vector<std::filesystem::path> plot_runs(const std::vector<SceneRun>& runs,
                                             const std::filesystem::path& stem) {
  std::vector<std::filesystem::path> written;
  if (!plot::available()) return written;
  const auto png = [&](const std::string& suffix) {
    return std::filesystem::path(stem.string() + suffix);
  };
  // l(t), w(0,t), p(0,t)
  plot::Figure length = figure("Fracture length", "t [s]", "l [m]");
  plot::Figure width = figure("Inlet width", "t [s]", "w(0,t) [mm]");
  plot::Figure pressure = figure("Inlet net pressure", "t [s]", "p(0,t) [MPa]");
  for (const SceneRun& run : runs) {
    const History& h = run.result.history;
    std::vector<double> w, p;
    for (double v : h.inlet_width) w.push_back(1e3 * v);
    for (double v : h.inlet_net_pressure) p.push_back(1e-6 * v);
    const std::string label = run.scene.name;
    length.series.push_back({label, h.time, h.length, {}, "lines", "lw 2"});
    width.series.push_back({label, h.time, w, {}, "lines", "lw 2"});
    pressure.series.push_back({label, h.time, p, {}, "lines", "lw 2"});
  }
  for (auto* f : {&length, &width, &pressure}) f->width = 900, f->height = 420;
  plot::to_png({length, width, pressure}, 3, 1, png("-history.png"));
  written.push_back(png("-history.png"));
  // w(x), c(x) at the output times: one row per run.
  std::vector<plot::Figure> panels;
  for (const SceneRun& run : runs) {
    plot::Figure w = figure(run.scene.name + ": width", "x [m]", "w [mm]");
    plot::Figure c = figure(run.scene.name + ": concentration", "x [m]", "c [-]");
    for (const Profile& pr : run.result.profiles) {
      std::vector<double> wmm;
      for (double v : pr.width) wmm.push_back(1e3 * v);
      char label[64];
      std::snprintf(label, sizeof label, "t = %g s", pr.time);
      w.series.push_back({label, pr.x, wmm, {}, "lines", "lw 2"});
      c.series.push_back({label, pr.x, pr.concentration, {}, "lines", "lw 2"});
    }
    c.y_range = "[0:*]";
    panels.push_back(w);
    panels.push_back(c);
  }
  if (!panels.empty()) {
    plot::to_png(panels, static_cast<int>(runs.size()), 2, png("-profiles.png"));
    written.push_back(png("-profiles.png"));
  }
  return written;
}

std::string summary_table(const std::vector<SceneRun>& runs) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-22s %-12s %9s %9s %9s %9s %9s %6s %-26s %8s %8s %6s %7s %9s\n",
                "run", "status", "t [s]", "l [m]", "w0 [mm]", "p0 [MPa]", "front [m]", "max c",
                "screen-out (t s, x m)", "vol.bal", "prop.bal", "steps", "wall s",
                "c>valid %");
  out << line;
  for (const SceneRun& run : runs) {
    const Result& r = run.result;
    const History& h = r.history;
    std::string so = "-";
    if (!r.screenouts.empty()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s %.4g, %.4g", r.screenouts.front().kind.c_str(),
                    r.screenouts.front().time, r.screenouts.front().position);
      so = buf;
    }
    std::snprintf(line, sizeof line,
                  "%-22s %-12s %9.4g %9.4g %9.4g %9.4g %9.4g %6.3f %-26s %8.1e %8.1e %6ld %7.3f %9.3g\n",
                  run.scene.name.c_str(), status_name(r.status), h.time.back(), h.length.back(),
                  1e3 * h.inlet_width.back(), 1e-6 * h.inlet_net_pressure.back(),
                  h.proppant_front.back(), h.max_concentration.back(), so.c_str(),
                  r.volume_balance_error, r.proppant_balance_error, r.statistics.steps,
                  r.statistics.wall_seconds, 100.0 * r.max_fraction_above_valid_range);
    out << line;
  }
  return out.str();
}

std::string statistics_text(const SolverStatistics& s) {
  std::ostringstream out;
  out << "CVODE BDF: " << s.steps << " steps (last order " << s.last_order << ", last step "
      << s.last_step << " s), " << s.rhs_evaluations << " RHS evaluations + "
      << s.jacobian_rhs_evaluations << " for " << s.jacobian_evaluations
      << " coloured-FD Jacobians, " << s.linear_setups << " linear setups, "
      << s.nonlinear_iterations << " Newton iterations, " << s.nonlinear_failures
      << " Newton convergence failures, " << s.error_test_failures << " error-test failures, "
      << s.root_evaluations << " root-function evaluations, " << s.reinitializations
      << " re-initialisations; " << s.unknowns << " unknowns, band " << s.bandwidth_lower << "/"
      << s.bandwidth_upper << "; " << s.wall_seconds << " s wall";
  return out.str();
}

}  // namespace suspension::frac1d
