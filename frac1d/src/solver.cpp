// frac1d's driver: CVODE (BDF, variable order 1-5) on the semi-discrete PKN model, with
// the banded-plus-rank-2 Newton matrix (bordered_band.hpp), a coloured finite-difference
// Jacobian, root finding for screen-out, and re-initialisation at every stage change and
// event (the right-hand side jumps there). The integrator (SUNDIALS set-up, callbacks,
// Jacobian) is integrator.cpp; here: the zones' cells, the run through the schedule, its
// events (zone births, screen-out, bridging), the outputs and the final state.
#include <suspension/core/error.hpp>
#include <suspension/frac1d/solver.hpp>

#include <cvode/cvode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <sstream>

#include "integrator.hpp"
#include "pkn_model.hpp"

namespace suspension::frac1d {

const char* status_name(Status s) {
  switch (s) {
    case Status::completed: return "completed";
    case Status::screened_out: return "screened-out";
    case Status::failed: return "failed";
  }
  return "?";
}

namespace {

// Volume and proppant injected by the schedule up to t (piecewise-constant stages).
double scheduled_integral(const std::vector<Stage>& schedule, double t, bool proppant) {
  double total = 0.0, begin = 0.0;
  for (const auto& s : schedule) {
    const double end = std::min(s.until, t);
    if (end > begin) total += s.rate * (proppant ? s.concentration : 1.0) * (end - begin);
    begin = s.until;
    if (begin >= t) break;
  }
  return total;
}

// The zones of the front-tracking scheme: one per run of stages with the same injected
// concentration (a zone for every front), with its share of the cells. The share follows
// the zone's injected volume (without leak-off a zone's volume is exactly that), but at
// least a quarter of an equal share, so a short pad still resolves the tip; at least 4 cells.
// The muscl scheme and proppant-free schedules: one zone with all cells.
struct Segment {
  std::size_t first_stage = 0;
  int cells = 0;
};

std::vector<Segment> plan_zones(const Params& p) {
  std::vector<Segment> segments{{0, p.cells}};
  if (p.proppant_scheme == ProppantScheme::muscl || !p.has_proppant()) return segments;
  std::vector<double> volume{0.0};
  double begin = 0.0;
  for (std::size_t k = 0; k < p.schedule.size(); ++k) {
    const Stage& s = p.schedule[k];
    if (k > 0 && s.concentration != p.schedule[k - 1].concentration) {
      segments.push_back({k, 0});
      volume.push_back(0.0);
    }
    volume.back() += s.rate * (s.until - begin);
    begin = s.until;
  }
  const auto zones = static_cast<int>(segments.size());
  if (p.cells < 4 * zones)
    throw Error("frac1d: solver.cells = " + std::to_string(p.cells) + " is too few for the " +
                std::to_string(zones) + " zones of the front-tracking scheme (" +
                std::to_string(zones - 1) + " concentration fronts); allowed: >= " +
                std::to_string(4 * zones) + " (or solver.proppant_scheme: muscl)");
  double total = 0.0;
  for (double v : volume) total += v;
  std::vector<double> weight(volume.size());
  double sum = 0.0;
  for (std::size_t z = 0; z < volume.size(); ++z) {
    weight[z] = std::max(total > 0.0 ? volume[z] / total : 0.0, 0.25 / zones);
    sum += weight[z];
  }
  // Round each share; the largest zone takes what rounding left over. The shares are
  // rounded at the coarsest grid N/2^k that still has 16 cells per zone and then multiplied
  // by 2^k, so that doubling N doubles every zone's cells exactly (rounding at each N had
  // given the Carter case's pad 6, 12, 24, 49, 98 cells on 50 ... 800: a zone's resolution
  // that does not halve with h moves the observed order, issue 17).
  int base = p.cells, scale = 1;
  while (base % 2 == 0 && base / 2 >= 16 * zones) base /= 2, scale *= 2;
  int assigned = 0;
  std::size_t largest = 0;
  for (std::size_t z = 0; z < segments.size(); ++z) {
    segments[z].cells = scale * std::max(4, static_cast<int>(std::lround(base * weight[z] / sum)));
    assigned += segments[z].cells;
    if (weight[z] > weight[largest]) largest = z;
  }
  segments[largest].cells += p.cells - assigned;
  if (segments[largest].cells < 4)
    throw Error("frac1d: solver.cells = " + std::to_string(p.cells) +
                " leaves too few cells for a zone of the front-tracking scheme; allowed: >= " +
                std::to_string(8 * zones));
  return segments;
}

// A zone is born after a step of this fraction of t (its first slurry, injected in one
// forward-Euler step, README "Proppant scheme"); the error it makes is ~3e-7 x fraction
// relative in l without leak-off (measured: fractions 1e-1 .. 1e-4 at 100 cells, rtol
// 1e-10), ~3.4e-3 x fraction with Carter leak-off (pad-slurry-carter, 1e-2 .. 1e-6, issue
// 17; 2e-2 x fraction before the birth step leaked off). A far smaller fraction (1e-8)
// makes the new zone's cells so small that round-off swamps their fluxes; 1e-4 already let
// the raw c of the stiff schedules overshoot by 1e-5 (the tests' bound 10 rtol).
constexpr double birth_step_fraction = 1e-3;

SolverStatistics add(SolverStatistics a, const SolverStatistics& b) {
  a.steps += b.steps;
  a.rhs_evaluations += b.rhs_evaluations;
  a.jacobian_rhs_evaluations += b.jacobian_rhs_evaluations;
  a.jacobian_evaluations += b.jacobian_evaluations;
  a.linear_setups += b.linear_setups;
  a.error_test_failures += b.error_test_failures;
  a.nonlinear_iterations += b.nonlinear_iterations;
  a.nonlinear_failures += b.nonlinear_failures;
  a.root_evaluations += b.root_evaluations;
  a.reinitializations += b.reinitializations;
  if (b.steps > 0) {
    a.last_order = b.last_order;
    a.last_step = b.last_step;
  }
  a.bandwidth_lower = b.bandwidth_lower;
  a.bandwidth_upper = b.bandwidth_upper;
  a.unknowns = b.unknowns;
  return a;
}

std::string format_time(double t) {
  std::ostringstream s;
  s.precision(6);
  s << t << " s";
  return s.str();
}

}  // namespace

Result run(const Params& params) {
  const auto wall_start = std::chrono::steady_clock::now();
  params.validate();
  // Front tracking: one zone per run of equal injected concentrations; the first exists
  // from t0, the others are born at their stage changes.
  const std::vector<Segment> segments = plan_zones(params);
  // The first zone runs with all the cells it can take in whole multiples of its share until
  // the first birth, which merges them back to its share (exactly: PknModel::merge_cells).
  // Its phase alone (the pad) otherwise ran on its share only (6 of 50 cells on the Carter
  // case), and that coarse phase's error was carried to the end (issue 17).
  int first_factor = segments.size() > 1 ? params.cells / segments.front().cells : 1;
  Params first_zone = params;
  first_zone.cells = segments.front().cells * first_factor;
  PknModel model(first_zone);
  const double t0 = params.start_time > 0.0
                        ? params.start_time
                        : 1e-3 * params.schedule.front().until;
  Result result;
  result.start_time = t0;
  result.closure_valid_max = params.closure_valid_range ? params.closure_valid_range->hi
                                                        : closure::valid_range(*params.closure).hi;
  std::vector<double> y0;
  model.initial_state(t0, y0);
  auto integrator = std::make_unique<Integrator>(model, params, t0, y0);
  SolverStatistics retired;  // of the integrators replaced at zone births
  long retired_steps = 0;
  result.start_state = model.carter_start() ? "carter" : "nordgren";

  std::vector<double> outputs = params.output_times;
  std::sort(outputs.begin(), outputs.end());
  std::size_t next_output = 0;
  while (next_output < outputs.size() && outputs[next_output] <= t0) {
    result.profiles.push_back(model.profile(t0, integrator->y()));  // requested before t0
    result.profiles.back().time = outputs[next_output++];
  }

  auto& h = result.history;
  const auto record = [&](double t, const double* y) {
    h.time.push_back(t);
    h.length.push_back(model.length(y));
    h.front_speed.push_back(model.front_speed(y));
    const double w0 = model.inlet_width(y);
    h.inlet_width.push_back(w0);
    h.inlet_net_pressure.push_back(params.plane_strain_modulus * w0 / (2.0 * params.height));
    h.proppant_front.push_back(model.proppant_front(y));
    const double injected = scheduled_integral(params.schedule, t, false);
    const double volume = model.fracture_volume(y);
    const double leaked = model.leakoff() ? y[model.leaked_index()] : 0.0;
    h.injected_volume.push_back(injected);
    h.fracture_volume.push_back(volume);
    h.leaked_volume.push_back(leaked);
    h.scheduled_proppant.push_back(scheduled_integral(params.schedule, t, true));
    const double entered = model.proppant() ? y[model.entered_index()] : 0.0;
    const double in_fracture = model.fracture_proppant(y);
    h.injected_proppant.push_back(entered);
    h.fracture_proppant.push_back(in_fracture);
    h.max_concentration.push_back(model.max_concentration(y));
    h.leaked_volume_closed_form.push_back(model.leaked_volume_from_exposure(y));
    const double above = model.proppant_above(y, result.closure_valid_max);
    h.proppant_above_valid_range.push_back(above);
    if (in_fracture > 0.0 && above / in_fracture > result.max_fraction_above_valid_range) {
      result.max_fraction_above_valid_range = above / in_fracture;
      result.time_of_max_fraction_above_valid_range = t;
    }
    const double w_min = model.min_signed_width(y);
    const auto [c_lo, c_hi] = model.signed_concentration_range(y);
    if (h.time.size() == 1) {
      result.min_width = w_min;
      result.min_concentration = c_lo;
      result.max_concentration = c_hi;
    }
    result.min_width = std::min(result.min_width, w_min);
    result.min_concentration = std::min(result.min_concentration, c_lo);
    result.max_concentration = std::max(result.max_concentration, c_hi);
    result.volume_balance_error = std::max(result.volume_balance_error,
                                           std::abs(injected - volume - leaked) / injected);
    if (entered > 0.0)
      result.proppant_balance_error =
          std::max(result.proppant_balance_error, std::abs(entered - in_fracture) / entered);
  };
  double t = t0;
  record(t, integrator->y());

  const auto fail = [&](Status status, const std::string& message) {
    result.status = status;
    result.message = message;
  };
  // Screen-out events: `found` flags the root functions (bridging faces first while watched,
  // then packing cells) that reached zero. Returns true when the run must stop.
  const auto handle_events = [&](const std::vector<int>& found) {
    double* y = integrator->y();
    const int cells = model.cells();
    const int offset = integrator->bridging_watched() ? cells : 0;
    bool changed = false, bridged = false;
    std::string what;
    if (integrator->bridging_watched()) {
      for (int f = 0; f < cells; ++f) {
        if (found[static_cast<std::size_t>(f)] == 0) continue;
        result.screenouts.push_back({t, model.face_position(y, f), "bridging"});
        if (f == 0) {
          fail(Status::screened_out,
               "near-wellbore screen-out: the proppant bridges at the inlet (w(0) = " +
                   std::to_string(1e3 * model.inlet_width(y)) + " mm < " +
                   std::to_string(1e3 * params.bridging_factor * params.proppant_diameter) +
                   " mm = k d_p) at t = " + format_time(t) + "; the slurry cannot enter");
          return true;
        }
        what = "bridging at x = " + std::to_string(model.face_position(y, f)) + " m";
        bridged = true;
        model.limit();  // c is no longer smooth in its zone: the limited MUSCL from here on
        changed = true;
        break;  // the first (nearest the inlet) is the one recorded
      }
    }
    for (int i = 0; i < cells; ++i) {
      if (found[static_cast<std::size_t>(offset + i)] == 0) continue;
      result.screenouts.push_back({t, model.cell_position(y, i), "packing"});
      if (what.empty())
        what = "packing (c = c_max) at x = " + std::to_string(model.cell_position(y, i)) + " m";
      model.pack(i);
      model.arrest();
      changed = true;
    }
    for (int b = 1; b < model.zones(); ++b) {
      if (found[static_cast<std::size_t>(offset + cells + b - 1)] == 0) continue;
      model.untrack(b);  // its zone ahead closed up: it moves with the scaled grid now
      changed = true;
    }
    if (model.packed(0)) {
      fail(Status::screened_out,
           "near-wellbore screen-out: the cell at the inlet packed (c = c_max) at t = " +
               format_time(t) + "; the injection cannot go on");
      return true;
    }
    if (params.on_screenout == ScreenoutAction::stop && !what.empty()) {
      fail(Status::screened_out, "screen-out (" + what + ") at t = " + format_time(t) +
                                     "; stopped as the scene asks (proppant.on_screenout: stop)");
      return true;
    }
    try {
      if (bridged) integrator->stop_watching_bridging();  // only the first bridging matters
      if (changed) integrator->reinit(t);  // packed cells freeze, the front is arrested
    } catch (const Error& e) {
      fail(Status::failed, e.what());
      return true;
    }
    return false;
  };
  // Conditions already met when an integration (re)starts cross no zero: test them here.
  const auto initial_events = [&]() {
    const int count = model.root_count(integrator->bridging_watched());
    if (count == 0) return false;
    std::vector<double> g(static_cast<std::size_t>(count));
    model.roots(integrator->y(), g.data(), integrator->bridging_watched());
    std::vector<int> found(g.size(), 0);
    bool any = false;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g[k] <= 0.0) found[k] = 1, any = true;
    return any && handle_events(found);
  };

  std::vector<double> y_out;
  bool done = false;
  for (std::size_t k = 0; k < params.schedule.size() && !done; ++k) {
    const Stage& stage = params.schedule[k];
    if (stage.until <= t) continue;
    const auto segment = std::find_if(segments.begin(), segments.end(),
                                      [&](const Segment& s) { return s.first_stage == k; });
    if (k > 0 && segment != segments.end() && segment != segments.begin() && !model.arrested()) {
      // A new concentration front at the inlet: a zone is born (the birth step, README).
      std::vector<double> y(integrator->y(), integrator->y() + model.size());
      const double dt = birth_step_fraction * t;
      try {
        model.set_stage(stage);
        if (first_factor > 1) model.merge_cells(first_factor, y);
        first_factor = 1;
        model.add_inlet_zone(segment->cells, stage, dt, y);
        retired = add(retired, integrator->statistics());
        retired_steps += integrator->steps_taken();
        ++retired.reinitializations;
        integrator = std::make_unique<Integrator>(model, params, t + dt, y);
      } catch (const Error& e) {
        fail(Status::failed, e.what());
        break;
      }
      t += dt;
      record(t, integrator->y());
    } else if (k > 0 || model.stage().until != stage.until) {
      model.set_stage(stage);
      integrator->reinit(t);  // the inlet rate and concentration jump here
    }
    if (initial_events()) break;
    integrator->set_stop_time(stage.until);
    while (t < stage.until && !done) {
      int flag = 0;
      try {
        flag = integrator->step(stage.until, t);
      } catch (const Error& e) {
        fail(Status::failed, e.what());
        done = true;
        break;
      }
      if (flag < 0) {
        std::string why = integrator->callback_error();
        fail(Status::failed, "CVODE could not go on at t = " + format_time(t) + ": " +
                                 sundials::flag_name(flag) +
                                 (why.empty() ? std::string() : " (" + why + ")"));
        done = true;
        break;
      }
      if (retired_steps + integrator->steps_taken() > params.max_steps) {
        fail(Status::failed, "more than solver.max_steps = " + std::to_string(params.max_steps) +
                                 " steps by t = " + format_time(t));
        done = true;
      }
      double* y = integrator->y();
      while (next_output < outputs.size() && outputs[next_output] <= t) {
        integrator->interpolate(outputs[next_output], y_out);
        result.profiles.push_back(model.profile(outputs[next_output], y_out.data()));
        ++next_output;
      }
      record(t, y);
      if (flag != CV_ROOT_RETURN) continue;
      if (handle_events(integrator->roots_found())) done = true;
    }
  }
  result.statistics = add(retired, integrator->statistics());
  result.statistics.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace suspension::frac1d
