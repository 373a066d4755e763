// A direct linear solver for CVODE's Newton matrix  I - gamma J  when
//   J = B + u0 v0^T + u1 v1^T,
// B banded and the two rank-one terms the global couplings of the scaled grid:
//   u0 = df/dl (every cell feels the length),      v0 = e_l;
//   u1 = df/dl' (every face moves at xi l'),        v1 = dl'/dy (the tip cell only).
// CVODE forms P = I - gamma B in a SUNDIALS band matrix (from B returned by our Jacobian
// function); this solver factors P with SUNLinSol_Band and applies the Woodbury identity
//   (P - U V^T)^-1 = P^-1 + P^-1 U (I - V^T P^-1 U)^-1 V^T P^-1,   U = gamma [u0 u1],
// i.e. two extra band solves per setup and a 2x2 system. It is therefore exact (as exact
// as the finite-difference J), at the cost of a banded solver.
#pragma once

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <vector>

namespace suspension::frac1d {

struct LowRankCoupling {
  std::vector<double> u[2], v[2];  // filled with the Jacobian, length n each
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
