// The work-precision study of frac1d on Nordgren's problem (zero leak-off, clean fluid):
// relative errors of l(T) and w(0,T) against the similarity solution, and wall-clock time,
// over grids of cells x tolerances; observed orders of convergence in the cell size.
#pragma once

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

struct WorkPrecisionOptions {
  std::vector<int> cells{25, 50, 100, 200, 400, 800};
  std::vector<double> rtols{1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  int repeats = 3;
  bool compare_banded = true;  // also the band-only Newton matrix at 100 cells
};

struct WorkPrecisionReport {
  std::vector<WorkPrecisionPoint> points;
  // Observed orders p = log2(e(N)/e(2N)) at the tightest tolerance, per refinement.
  std::vector<int> order_cells;  // N of each ratio (N -> 2N)
  std::vector<double> length_order, width_order;
  double time = 0;  // T [s]
  double exact_length = 0, exact_width = 0;
};

WorkPrecisionReport work_precision(const WorkPrecisionOptions& options);
// Write <dir>/work_precision.csv, work_precision.txt, work_precision.png (returns the text).
std::string write_work_precision(const WorkPrecisionReport& report,
                                 const std::filesystem::path& dir, const std::string& command);

}  // namespace suspension::frac1d
