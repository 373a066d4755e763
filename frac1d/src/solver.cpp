// frac1d's driver: CVODE (BDF, variable order 1-5) on the semi-discrete PKN model, with
// the banded-plus-rank-2 Newton matrix (bordered_band.hpp), a coloured finite-difference
// Jacobian, root finding for screen-out, and re-initialisation at every stage change and
// event (the right-hand side jumps there). Set-up order as in the SUNDIALS examples.
#include <suspension/common/error.hpp>
#include <suspension/frac1d/solver.hpp>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "bordered_band.hpp"
#include "pkn_model.hpp"
#include "sundials.hpp"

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

class Integrator {
 public:
  Integrator(PknModel& model, const Params& params, double t0, const std::vector<double>& y0)
      : model_(model),
        params_(params),
        n_(static_cast<long>(model.size())),
        watch_bridging_(model.proppant() && params.bridging_factor > 0.0) {
    y_ = sundials::make_vector(n_, ctx_);
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y_.get()));
    mem_ = std::make_unique<sundials::CvodeMemory>(CV_BDF, ctx_);
    void* mem = mem_->get();
    sundials::check(CVodeInit(mem, rhs_callback, t0, y_.get()), "CVodeInit");
    sundials::check(CVodeSStolerances(mem, params.rtol, params.atol), "CVodeSStolerances");
    sundials::check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    sundials::check(CVodeSetMaxNumSteps(mem, 100000), "CVodeSetMaxNumSteps");
    sundials::check(CVodeSetMaxErrTestFails(mem, 20), "CVodeSetMaxErrTestFails");
    sundials::check(CVodeSetMaxConvFails(mem, 50), "CVodeSetMaxConvFails");
    // No CVODE inequality constraints: their corrections act on single components and would
    // break the exact volume and proppant balances; positivity comes from the scheme
    // (README "Positivity"), and the run reports the most negative width it met.
    // Band matrix sized from the stencil, the bordered band solver, our Jacobian.
    const long mu = model.upper_bandwidth(), ml = model.lower_bandwidth();
    band_.reset(SUNBandMatrix(static_cast<sunindextype>(n_), static_cast<sunindextype>(mu),
                              static_cast<sunindextype>(ml), ctx_));
    sundials::check_created(band_.get(), "SUNBandMatrix");
    for (auto& u : coupling_.u) u.assign(static_cast<std::size_t>(n_), 0.0);
    for (auto& v : coupling_.v) v.assign(static_cast<std::size_t>(n_), 0.0);
    // The two balances, kept by every Newton iterate (bordered_band.hpp).
    if (model.leakoff()) {
      LowRankCoupling::ClosedRow leaked{static_cast<long>(model.leaked_index()), -1.0, {}};
      for (int i = 0; i < model.cells(); ++i)
        leaked.sum.push_back(static_cast<long>(model.volume_index(i)));
      coupling_.closed_rows.push_back(leaked);
    }
    if (model.proppant()) {
      LowRankCoupling::ClosedRow entered{static_cast<long>(model.entered_index()), 1.0, {}};
      for (int i = 0; i < model.cells(); ++i)
        entered.sum.push_back(static_cast<long>(model.proppant_index(i)));
      coupling_.closed_rows.push_back(entered);
    }
    solver_.reset(make_bordered_band_solver(y_.get(), band_.get(), mem, &coupling_, ctx_));
    sundials::check_created(solver_.get(), "SUNLinSolNewEmpty (bordered band solver)");
    sundials::check(CVodeSetLinearSolver(mem, solver_.get(), band_.get()), "CVodeSetLinearSolver");
    sundials::check(CVodeSetJacFn(mem, jacobian_callback), "CVodeSetJacFn");
    set_roots();
  }

  void* mem() const { return mem_->get(); }
  double* y() { return N_VGetArrayPointer(y_.get()); }
  bool bridging_watched() const { return watch_bridging_; }

  void set_roots() {
    const int count = model_.root_count(watch_bridging_);
    sundials::check(CVodeRootInit(mem(), count, count > 0 ? root_callback : nullptr),
                    "CVodeRootInit");
    if (count > 0) {
      std::vector<int> direction(static_cast<std::size_t>(count), -1);  // g falls through 0
      sundials::check(CVodeSetRootDirection(mem(), direction.data()), "CVodeSetRootDirection");
      sundials::check(CVodeSetNoInactiveRootWarn(mem()), "CVodeSetNoInactiveRootWarn");
    }
  }
  void stop_watching_bridging() {
    watch_bridging_ = false;
    set_roots();
  }

  // Restart the integration at (t, current y) after the right-hand side changed.
  void reinit(double t) {
    accumulate_statistics();
    sundials::check(CVodeReInit(mem(), t, y_.get()), "CVodeReInit");
    set_roots();
    ++statistics_.reinitializations;
  }
  void set_stop_time(double t) { sundials::check(CVodeSetStopTime(mem(), t), "CVodeSetStopTime"); }

  // One internal step towards tout; returns the CVODE flag (negative: failure).
  int step(double tout, double& t) {
    const int flag = CVode(mem(), tout, y_.get(), &t, CV_ONE_STEP);
    ++steps_taken_;
    return flag;
  }
  long steps_taken() const { return steps_taken_; }

  void interpolate(double t, std::vector<double>& out) {
    sundials::Vector v = sundials::make_vector(n_, ctx_);
    sundials::check(CVodeGetDky(mem(), t, 0, v.get()), "CVodeGetDky");
    const double* d = N_VGetArrayPointer(v.get());
    out.assign(d, d + n_);
  }

  std::vector<int> roots_found() {
    std::vector<int> found(static_cast<std::size_t>(model_.root_count(watch_bridging_)));
    if (!found.empty()) sundials::check(CVodeGetRootInfo(mem(), found.data()), "CVodeGetRootInfo");
    return found;
  }

  // Why a callback failed (exception text), if it did.
  std::string callback_error() const {
    if (!error_) return "";
    try {
      std::rethrow_exception(error_);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "unknown exception";
  }

  SolverStatistics statistics() {
    accumulate_statistics();
    SolverStatistics s = statistics_;
    s.jacobian_rhs_evaluations = jacobian_rhs_;
    s.bandwidth_lower = model_.lower_bandwidth();
    s.bandwidth_upper = model_.upper_bandwidth();
    s.unknowns = n_;
    return s;
  }

 private:
  void accumulate_statistics() {
    long nst = 0, nfe = 0, nsetups = 0, netf = 0, nni = 0, nncf = 0, nje = 0, nge = 0;
    int qlast = 0, qcur = 0;
    double h0 = 0, hlast = 0, hcur = 0, tcur = 0;
    sundials::check(CVodeGetIntegratorStats(mem(), &nst, &nfe, &nsetups, &netf, &qlast, &qcur,
                                            &h0, &hlast, &hcur, &tcur),
                    "CVodeGetIntegratorStats");
    sundials::check(CVodeGetNonlinSolvStats(mem(), &nni, &nncf), "CVodeGetNonlinSolvStats");
    sundials::check(CVodeGetNumJacEvals(mem(), &nje), "CVodeGetNumJacEvals");
    if (model_.root_count(watch_bridging_) > 0)
      sundials::check(CVodeGetNumGEvals(mem(), &nge), "CVodeGetNumGEvals");
    // CVodeReInit resets the counters: add them up segment by segment.
    statistics_.steps += nst;
    statistics_.rhs_evaluations += nfe;
    statistics_.linear_setups += nsetups;
    statistics_.error_test_failures += netf;
    statistics_.nonlinear_iterations += nni;
    statistics_.nonlinear_failures += nncf;
    statistics_.jacobian_evaluations += nje;
    statistics_.root_evaluations += nge;
    if (nst > 0) {
      statistics_.last_order = qlast;
      statistics_.last_step = hlast;
    }
  }

  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Integrator*>(user);
    try {
      const double* yd = N_VGetArrayPointer(y);
      double* fd = N_VGetArrayPointer(ydot);
      self->model_.rhs(t, yd, fd);
      for (long i = 0; i < self->n_; ++i)
        if (!std::isfinite(fd[i])) return 1;  // recoverable: CVODE cuts the step
      return 0;
    } catch (...) {
      self->error_ = std::current_exception();
      return -1;
    }
  }

  static int root_callback(double, N_Vector y, double* g, void* user) {
    auto* self = static_cast<Integrator*>(user);
    try {
      self->model_.roots(N_VGetArrayPointer(y), g, self->watch_bridging_);
      return 0;
    } catch (...) {
      self->error_ = std::current_exception();
      return -1;
    }
  }

  // Coloured finite differences: B (local part, l and l' frozen) column group by column
  // group; then df/dl (one column), df/dl' (one column) and dl'/dy (tip cell).
  static int jacobian_callback(double t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user,
                               N_Vector tmp1, N_Vector tmp2, N_Vector tmp3) {
    auto* self = static_cast<Integrator*>(user);
    try {
      self->jacobian(t, y, fy, jac, tmp1, tmp2, tmp3);
      return 0;
    } catch (...) {
      self->error_ = std::current_exception();
      return -1;
    }
  }

  void jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jac, N_Vector tmp1, N_Vector tmp2,
                N_Vector tmp3) {
    const PknModel& m = model_;
    const auto n = static_cast<std::size_t>(n_);
    const double* yd = N_VGetArrayPointer(y);
    const double* f0 = N_VGetArrayPointer(fy);
    sundials::check(CVodeGetErrWeights(mem(), tmp1), "CVodeGetErrWeights");
    const double* ewt = N_VGetArrayPointer(tmp1);
    double* yt = N_VGetArrayPointer(tmp2);
    double* ft = N_VGetArrayPointer(tmp3);
    // Increments as CVODE's own difference quotients (cvLsBandDQJac): sqrt(eps)|y_j|, but
    // at least min_inc/ewt_j with min_inc ~ 1000 |h| eps n ||f||, so that an unknown at 0
    // next to large fluxes is not perturbed below the round-off of f.
    const double eps = std::numeric_limits<double>::epsilon();
    const double srur = std::sqrt(eps);
    double step = 0.0;
    sundials::check(CVodeGetCurrentStep(mem(), &step), "CVodeGetCurrentStep");
    const double fnorm = N_VWrmsNorm(fy, tmp1);
    const double min_inc =
        fnorm != 0.0 ? 1000.0 * std::abs(step) * eps * static_cast<double>(n) * fnorm : 1.0;
    const auto increment = [&](std::size_t j) {
      return std::max(srur * std::abs(yd[j]), min_inc / ewt[j]);
    };
    SUNMatZero(jac);
    const long mu = m.upper_bandwidth(), ml = m.lower_bandwidth();
    const std::size_t colours = static_cast<std::size_t>(mu + ml + 1);
    const std::size_t first = m.first_cell_unknown(), end = m.end_cell_unknown();
    const std::size_t length = m.length_index();
    const double lambda = m.front_speed(yd);
    std::copy(yd, yd + n, yt);
    for (std::size_t g = 0; g < colours; ++g) {
      for (std::size_t j = first + g; j < end; j += colours) yt[j] = yd[j] + increment(j);
      m.rhs(t, yt, ft, lambda);
      ++jacobian_rhs_;
      for (std::size_t j = first + g; j < end; j += colours) {
        const double inc = yt[j] - yd[j];
        const std::size_t lo = j > static_cast<std::size_t>(mu) ? j - static_cast<std::size_t>(mu) : 0;
        const std::size_t hi = std::min(length, j + static_cast<std::size_t>(ml) + 1);  // cell rows
        for (std::size_t i = lo; i < hi; ++i)
          SM_ELEMENT_B(jac, i, j) = (ft[i] - f0[i]) / inc;
        yt[j] = yd[j];
      }
    }
    // dl'/dy on the tip cell: row l of B, and v1.
    std::fill(coupling_.v[1].begin(), coupling_.v[1].end(), 0.0);
    if (!m.arrested()) {
      const int tip = m.cells() - 1;
      std::vector<std::size_t> tip_unknowns{m.volume_index(tip)};
      if (m.proppant()) tip_unknowns.push_back(m.proppant_index(tip));
      for (std::size_t j : tip_unknowns) {
        const double inc = increment(j);
        yt[j] = yd[j] + inc;
        const double ds = (m.front_speed(yt) - lambda) / inc;
        yt[j] = yd[j];
        SM_ELEMENT_B(jac, length, j) = ds;
        coupling_.v[1][j] = ds;
      }
    }
    // df/dl (total: l' follows l): the l row and the leak-off row go into B, the rest is u0.
    {
      const double inc = increment(length);
      yt[length] = yd[length] + inc;
      m.rhs(t, yt, ft);
      ++jacobian_rhs_;
      yt[length] = yd[length];
      auto& u0 = coupling_.u[0];
      for (std::size_t i = 0; i < n; ++i) u0[i] = (ft[i] - f0[i]) / inc;
      SM_ELEMENT_B(jac, length, length) = u0[length];
      u0[length] = 0.0;
      if (m.leakoff()) {
        SM_ELEMENT_B(jac, m.leaked_index(), length) = u0[m.leaked_index()];
        u0[m.leaked_index()] = 0.0;
      }
      std::fill(coupling_.v[0].begin(), coupling_.v[0].end(), 0.0);
      coupling_.v[0][length] = 1.0;
    }
    // df/dl' with y frozen: u1 (cell rows only).
    auto& u1 = coupling_.u[1];
    std::fill(u1.begin(), u1.end(), 0.0);
    if (!m.arrested()) {
      const double inc = srur * std::max(std::abs(lambda), 1e-30);
      m.rhs(t, yd, ft, lambda + inc);
      ++jacobian_rhs_;
      for (std::size_t i = 0; i < length; ++i) u1[i] = (ft[i] - f0[i]) / inc;
    }
    coupling_.active = params_.jacobian == JacobianMode::bordered;
  }

  PknModel& model_;
  const Params& params_;
  long n_;
  sundials::Context ctx_;
  sundials::Vector y_;
  std::unique_ptr<sundials::CvodeMemory> mem_;
  sundials::Matrix band_;
  LowRankCoupling coupling_;
  sundials::LinearSolver solver_;
  bool watch_bridging_;
  std::exception_ptr error_;
  SolverStatistics statistics_;
  long jacobian_rhs_ = 0;
  long steps_taken_ = 0;
};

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
  PknModel model(params);
  const double t0 = params.start_time > 0.0
                        ? params.start_time
                        : 1e-3 * params.schedule.front().until;
  Result result;
  result.start_time = t0;
  std::vector<double> y0;
  model.initial_state(t0, y0);
  Integrator integrator(model, params, t0, y0);
  result.start_state = model.carter_start() ? "carter" : "nordgren";

  std::vector<double> outputs = params.output_times;
  std::sort(outputs.begin(), outputs.end());
  std::size_t next_output = 0;
  while (next_output < outputs.size() && outputs[next_output] <= t0) {
    result.profiles.push_back(model.profile(t0, integrator.y()));  // requested before t0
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
  record(t, integrator.y());

  const auto fail = [&](Status status, const std::string& message) {
    result.status = status;
    result.message = message;
  };
  // Screen-out events: `found` flags the root functions (bridging faces first while watched,
  // then packing cells) that reached zero. Returns true when the run must stop.
  const auto handle_events = [&](const std::vector<int>& found) {
    double* y = integrator.y();
    const int cells = model.cells();
    const int offset = integrator.bridging_watched() ? cells : 0;
    bool changed = false, bridged = false;
    std::string what;
    if (integrator.bridging_watched()) {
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
      if (bridged) integrator.stop_watching_bridging();  // only the first bridging matters
      if (changed) integrator.reinit(t);  // packed cells freeze, the front is arrested
    } catch (const Error& e) {
      fail(Status::failed, e.what());
      return true;
    }
    return false;
  };
  // Conditions already met when an integration (re)starts cross no zero: test them here.
  const auto initial_events = [&]() {
    const int count = model.root_count(integrator.bridging_watched());
    if (count == 0) return false;
    std::vector<double> g(static_cast<std::size_t>(count));
    model.roots(integrator.y(), g.data(), integrator.bridging_watched());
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
    if (k > 0 || model.stage().until != stage.until) {
      model.set_stage(stage);
      integrator.reinit(t);  // the inlet rate and concentration jump here
    }
    if (initial_events()) break;
    integrator.set_stop_time(stage.until);
    while (t < stage.until && !done) {
      int flag = 0;
      try {
        flag = integrator.step(stage.until, t);
      } catch (const Error& e) {
        fail(Status::failed, e.what());
        done = true;
        break;
      }
      if (flag < 0) {
        std::string why = integrator.callback_error();
        fail(Status::failed, "CVODE could not go on at t = " + format_time(t) + ": " +
                                 sundials::flag_name(flag) +
                                 (why.empty() ? std::string() : " (" + why + ")"));
        done = true;
        break;
      }
      if (integrator.steps_taken() > params.max_steps) {
        fail(Status::failed, "more than solver.max_steps = " + std::to_string(params.max_steps) +
                                 " steps by t = " + format_time(t));
        done = true;
      }
      double* y = integrator.y();
      while (next_output < outputs.size() && outputs[next_output] <= t) {
        integrator.interpolate(outputs[next_output], y_out);
        result.profiles.push_back(model.profile(outputs[next_output], y_out.data()));
        ++next_output;
      }
      record(t, y);
      if (flag != CV_ROOT_RETURN) continue;
      if (handle_events(integrator.roots_found())) done = true;
    }
  }
  result.statistics = integrator.statistics();
  result.statistics.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace suspension::frac1d
