// frac1d: a PKN fracture carrying proppant (issue 4), integrated by CVODE.
//
//   Result r = suspension::frac1d::run(params);
//
// run() never throws for a run that starts and then cannot go on (solver failure,
// screen-out with on_screenout = stop): it returns what was computed so far with
// status != completed and a message saying why. Bad parameters throw suspension::Error.
#pragma once

#include <suspension/frac1d/params.hpp>

#include <string>
#include <vector>

namespace suspension::frac1d {

// Time series, one entry per accepted CVODE step (plus the start, events, stage ends).
struct History {
  std::vector<double> time;                // t [s]
  std::vector<double> length;              // l(t) [m]
  std::vector<double> front_speed;         // dl/dt [m/s]
  std::vector<double> inlet_width;         // w(0,t) [m], maximum width of the ellipse
  std::vector<double> inlet_net_pressure;  // p(0,t) = E' w(0,t)/(2h) [Pa]
  std::vector<double> proppant_front;      // furthest x with c >= front concentration [m]
  std::vector<double> injected_volume;     // int_0^t q0 dt [m^3]
  std::vector<double> fracture_volume;     // int_0^l (pi h/4) w dx [m^3]
  std::vector<double> leaked_volume;       // int_0^t int_0^l q_L dx dt [m^3]
  std::vector<double> scheduled_proppant;  // int_0^t q0 c_inj dt [m^3 of solid]
  std::vector<double> injected_proppant;   // proppant that entered at x = 0 [m^3 of solid]
  std::vector<double> fracture_proppant;   // int_0^l c A dx [m^3 of solid]
  std::vector<double> max_concentration;   // max_x c [-]
  // int_0^l 4 h C_L sqrt(t - tau(x)) dx from the tracked exposure time: the leaked volume in
  // closed form, a check on the integrated leaked_volume [m^3] (0 without leak-off).
  std::vector<double> leaked_volume_closed_form;
  // Proppant in cells whose c lies above the upper end of the closure's valid range
  // (Result::closure_valid_max): where mu_r is the closure's extrapolation, not its data
  // [m^3 of solid] (issue 12).
  std::vector<double> proppant_above_valid_range;
};

// A snapshot at one requested output time (cell centres, cell means).
struct Profile {
  double time = 0;    // [s]
  double length = 0;  // [m]
  std::vector<double> x;              // cell centres [m]
  std::vector<double> width;          // cell-mean maximum width w [m]
  std::vector<double> concentration;  // cell-mean proppant volume fraction c [-]
  std::vector<double> net_pressure;   // E' w/(2h) [Pa]
  std::vector<double> flux;           // slurry flux q at the cell centres [m^3/s]
};

struct Screenout {
  double time = 0;      // [s]
  double position = 0;  // x [m]
  std::string kind;     // "bridging" (w < k d_p at the proppant front) or "packing" (c = c_max)
};

struct SolverStatistics {
  long steps = 0;
  long rhs_evaluations = 0;           // by CVODE itself
  long jacobian_rhs_evaluations = 0;  // by the coloured finite-difference Jacobian
  long jacobian_evaluations = 0;
  long linear_setups = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long root_evaluations = 0;
  long reinitializations = 0;  // stage changes and screen-out events
  int last_order = 0;
  double last_step = 0;       // [s]
  double wall_seconds = 0;    // of run()
  long bandwidth_lower = 0, bandwidth_upper = 0, unknowns = 0;
};

enum class Status { completed, screened_out, failed };

struct Result {
  Status status = Status::completed;
  std::string message;  // why it stopped, when it did not complete
  History history;
  std::vector<Profile> profiles;
  std::vector<Screenout> screenouts;
  SolverStatistics statistics;
  double start_time = 0;    // t0 of the initial state [s]
  std::string start_state;  // "nordgren" (storage vertex) or "carter" (leak-off vertex)
  // Largest relative balance errors over all history entries:
  //   |injected - fracture - leaked| / injected,  |entered - in fracture| / entered.
  double volume_balance_error = 0;
  double proppant_balance_error = 0;
  // Raw extremes of the state over all history entries (no clamping): the most negative cell
  // width [m] and the range of cell concentrations [-]. Positivity is a property of the
  // scheme, not imposed, so these are reported rather than assumed.
  double min_width = 0;
  double min_concentration = 0, max_concentration = 0;
  // The closure's valid range over the run (issue 12): its upper end c_hi [-] (Params::
  // closure_valid_range, or the closure's own), and the largest fraction of the proppant in
  // the fracture that lay at c > c_hi (History::proppant_above_valid_range / fracture_proppant)
  // over all history entries [-], with the first time it was reached [s] (0 when never above).
  double closure_valid_max = 0;
  double max_fraction_above_valid_range = 0;
  double time_of_max_fraction_above_valid_range = 0;
};

Result run(const Params& params);

const char* status_name(Status s);

}  // namespace suspension::frac1d
