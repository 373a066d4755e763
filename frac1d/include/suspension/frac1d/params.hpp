// Parameters of one frac1d run: plain data in SI units, with documented defaults. The
// scene file is read into this at the edge (scene.hpp); the solver never sees YAML.
#pragma once

#include <suspension/closure.hpp>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace suspension::frac1d {

// One injection stage: from the end of the previous stage (or t = 0) until `until`.
struct Stage {
  double until = 0.0;          // end time of the stage [s]
  double concentration = 0.0;  // injected proppant volume fraction [-]
  double rate = 0.0;           // injection rate into the one wing [m^3/s]
};

enum class ScreenoutAction { keep_going, stop };
// How the Newton matrix of CVODE treats the two global couplings of the scaled grid (the
// length l, and the front speed that depends on the tip cell): `bordered` keeps them
// exactly (banded LU + rank-2 Woodbury correction), `banded` drops them (band only).
enum class JacobianMode { bordered, banded };
// How proppant is transported (frac1d/README.md "Proppant scheme"): `front_tracking` (scene
// value `front-tracking`) puts every concentration front of the schedule on a mesh face that
// moves with the slurry (second order on pad-then-slurry schedules); `muscl` is the one-zone
// scaled grid with van Leer limited upwinding, which smears the fronts over cells (kept for
// comparison; order ~0.65 on a pad-then-slurry schedule).
enum class ProppantScheme { front_tracking, muscl };

struct Params {
  // fracture
  double height = 20.0;                 // h [m]
  double plane_strain_modulus = 2.5e10;  // E' = E/(1 - nu^2) [Pa]
  double leakoff_coefficient = 0.0;      // Carter C_L [m/s^(1/2)]; 0: no leak-off term
  // injection (one wing)
  std::vector<Stage> schedule;  // at least one stage, `until` strictly increasing
  // fluid: mu_s(c) = viscosity * closure(c)
  double viscosity = 0.1;  // mu0 of the carrier fluid [Pa s]
  std::shared_ptr<const closure::Closure> closure;  // relative viscosity law mu_r(c)
  std::string closure_label = "einstein";           // for reports
  // Where the closure holds (closure::valid_range: a closure file's `valid_range`, the span of
  // the data it was fitted to, or else the law's domain [0, c*)). Proppant at c above its
  // upper end is reported, not refused (History::proppant_above_valid_range). Unset: the
  // closure's own, closure::valid_range(*closure).
  std::optional<closure::ValidRange> closure_valid_range;
  // proppant
  double proppant_diameter = 6.0e-4;  // d_p [m]
  double bridging_factor = 3.0;       // k: bridging where width < k d_p [-]; 0: no bridging
  double max_concentration = 0.6;     // c_max: packing [-] (< c* of the closure)
  double bridging_concentration = 0.0;  // proppant counts as present above this [-]; 0 -> half
                                        // the first non-zero stage concentration
  ScreenoutAction on_screenout = ScreenoutAction::keep_going;
  // output
  std::vector<double> output_times;  // profiles at these times [s] (within the schedule)
  // solver
  int cells = 200;             // cells on xi = x/l in [0, 1]
  double rtol = 1.0e-6;        // CVODE relative tolerance [-]
  double atol = 1.0e-10;       // CVODE absolute tolerance [m^3 for volumes, m for l]
  double start_time = 0.0;     // t0 [s] of the similarity initial state; 0 -> 1e-3 x the end
                               // of the first stage
  long max_steps = 200000;     // CVODE internal steps over the whole run
  JacobianMode jacobian = JacobianMode::bordered;
  ProppantScheme proppant_scheme = ProppantScheme::front_tracking;
  double closed_width = 1.0e-7;  // a cell narrower than this is closed: its leak-off fades
                                 // out and c is taken as M over this width [m]
  double bridging_ramp = 0.1;  // proppant passes fully for w >= (1 + ramp) k d_p [-]

  double end_time() const { return schedule.empty() ? 0.0 : schedule.back().until; }
  bool has_proppant() const;
  bool has_leakoff() const { return leakoff_coefficient > 0.0; }
  // The concentration that marks "proppant present" (front, bridging).
  double front_concentration() const;
  // Programmer-level consistency checks (the scene reader gives the user-facing errors).
  void validate() const;
};

}  // namespace suspension::frac1d
