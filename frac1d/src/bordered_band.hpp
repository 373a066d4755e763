// A direct linear solver for CVODE's Newton matrix  I - gamma J  when
//   J = B + sum_k u_k v_k^T,
// B banded and the rank-one terms the global couplings of the moving grid, two per moving
// mesh boundary b (the tip l and, with front tracking, every proppant interface s_b):
//   u = df/ds_b (every cell of the adjacent zones feels the boundary),   v = e_{s_b};
//   u = df/ds_b' (faces move with the boundary speeds),   v = ds_b'/dy (cells next to b).
// CVODE forms P = I - gamma B in a SUNDIALS band matrix (from B returned by our Jacobian
// function); this solver factors P with SUNLinSol_Band and applies the Woodbury identity
//   (P - U V^T)^-1 = P^-1 + P^-1 U (I - V^T P^-1 U)^-1 V^T P^-1,   U = gamma [u_1 .. u_r],
// i.e. r extra band solves per setup and an r x r system (r = 2 for one moving boundary).
// It is therefore exact (as exact as the finite-difference J), at the cost of a banded solver.
#pragma once

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <vector>

namespace suspension::frac1d {

struct LowRankCoupling {
  std::vector<std::vector<double>> u, v;  // r pairs, filled with the Jacobian, length n each
  bool active = false;             // false: B alone (the `banded` Jacobian mode)
  // Integrator rows closed exactly: a row k whose unknown obeys dy_k/dt = sign * sum_{i in S}
  // dy_i/dt + g(t) (the leaked volume against the cell volumes, sign -1; the proppant that
  // entered against the cell proppant, sign +1) gets, after the solve,
  //   x_k = b_k + sign * sum_{i in S} (x_i - b_i),
  // the Newton row consistent with the linear invariant y_k - sign * sum_S y_i. Its true row
  // is dense (outside the band); with it every Newton iterate keeps the balance exactly.
  struct ClosedRow {
    long row = -1;
    double sign = 1.0;
    std::vector<long> sum;  // S
  };
  std::vector<ClosedRow> closed_rows;
};

// `coupling` and `cvode_mem` (for gamma) must outlive the solver. The returned solver owns
// its inner band solver and work vectors; free it with SUNLinSolFree.
SUNLinearSolver make_bordered_band_solver(N_Vector y, SUNMatrix band, void* cvode_mem,
                                          const LowRankCoupling* coupling, SUNContext ctx);

}  // namespace suspension::frac1d
