// The work-precision study of frac1d on Nordgren's problem (zero leak-off, clean fluid):
// relative errors of l(T) and w(0,T) against the similarity solution, and wall-clock time,
// over grids of cells x tolerances; observed orders of convergence in the cell size.
// And the same on three pad-then-slurry schedules (issue 17), where the proppant front makes
// the problem non-smooth: errors of l(T), w(0,T), p(0,T) and the proppant front against the
// Richardson extrapolation of the front-tracking scheme's finest two grids, observed orders
// from successive differences, and the muscl scheme beside it.
#pragma once

#include <suspension/frac1d/params.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::frac1d {

struct WorkPrecisionPoint {
  int cells = 0;
  double rtol = 0, atol = 0;
  std::string jacobian;     // "bordered" | "banded"
  double wall_seconds = 0;  // median over the repeats
  long steps = 0, rhs_evaluations = 0, nonlinear_failures = 0;
  double length_error = 0;  // |l/l_exact - 1|
  double width_error = 0;   // |w0/w0_exact - 1|
};

// A pad-then-slurry verification case (h = 20 m, E' = 25 GPa, mu0 = 0.1 Pa s, q0 = 0.02
// m^3/s, Maron-Pierce c* = 0.77, A = 2, bridging off, T = 500 s).
struct FrontCase {
  std::string name;         // "pad-slurry", "pad-slurry-carter", "pad-two-slurries"
  std::string description;  // one line
  Params params;            // the scene, at 200 cells, rtol 1e-6, atol 1e-10 (the defaults)
};
std::vector<FrontCase> front_cases();
// The case at the given resolution and tolerance (atol = 1e-4 rtol) and scheme.
Params front_case_params(const FrontCase& c, int cells, double rtol, ProppantScheme scheme);

// The four quantities compared at T: l, w(0), p(0), proppant front x_f.
struct FrontValues {
  double length = 0, width = 0, pressure = 0, front = 0;
};

struct FrontPoint {
  std::string scheme;  // "front-tracking" | "muscl"
  int cells = 0;
  double rtol = 0, atol = 0;
  double wall_seconds = 0;
  long steps = 0, rhs_evaluations = 0, nonlinear_failures = 0;
  FrontValues value, error;  // error: |value/reference - 1|
};

struct FrontCaseReport {
  std::string name, description;
  std::vector<FrontPoint> points;
  FrontValues reference;  // Richardson extrapolation of the finest two front-tracking grids
  // Observed orders p = log2(|f_N - f_2N| / |f_2N - f_4N|) (front tracking, tightest rtol)
  std::vector<int> order_cells;  // N of each triple
  std::vector<FrontValues> order;
  FrontPoint at_default;  // front tracking, 200 cells, rtol 1e-6, atol 1e-10
};

struct WorkPrecisionOptions {
  std::vector<int> cells{25, 50, 100, 200, 400, 800};
  std::vector<double> rtols{1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  int repeats = 3;
  bool compare_banded = true;  // also the band-only Newton matrix at 100 cells
  // the pad-then-slurry cases
  bool fronts = true;
  std::vector<int> front_cells{50, 100, 200, 400};
  std::vector<double> front_rtols{1e-6, 1e-8, 1e-10};
  std::vector<int> muscl_cells{50, 100, 200};  // at rtol 1e-8
};

// One pad-then-slurry case (front tracking on cells x rtols; muscl on muscl_cells).
FrontCaseReport front_convergence(const FrontCase& c, const WorkPrecisionOptions& options);

struct WorkPrecisionReport {
  std::vector<WorkPrecisionPoint> points;
  // Observed orders p = log2(e(N)/e(2N)) at the tightest tolerance, per refinement.
  std::vector<int> order_cells;  // N of each ratio (N -> 2N)
  std::vector<double> length_order, width_order;
  double time = 0;  // T [s]
  double exact_length = 0, exact_width = 0;
  std::vector<FrontCaseReport> fronts;  // the pad-then-slurry cases
};

WorkPrecisionReport work_precision(const WorkPrecisionOptions& options);
// Write <dir>/work_precision.csv, work_precision.txt, work_precision.png (returns the text),
// and with the front cases <dir>/work_precision_fronts.{csv,png} (their table is appended
// to work_precision.txt).
std::string write_work_precision(const WorkPrecisionReport& report,
                                 const std::filesystem::path& dir, const std::string& command);

}  // namespace suspension::frac1d
