#include "bordered_band.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>

#include <cmath>
#include <new>

namespace suspension::frac1d {
namespace {

struct Content {
  SUNLinearSolver band = nullptr;  // inner SUNLinSol_Band (owned)
  void* cvode_mem = nullptr;
  const LowRankCoupling* coupling = nullptr;
  N_Vector z[2] = {nullptr, nullptr};  // P^-1 (gamma u_k)
  N_Vector work = nullptr;
  double c_inverse[2][2] = {{1, 0}, {0, 1}};
  bool low_rank = false;  // Woodbury step prepared by the last setup
  sunindextype last_flag = 0;
};

Content* content(SUNLinearSolver s) { return static_cast<Content*>(s->content); }

double dot(const std::vector<double>& a, N_Vector x) {
  const double* xd = N_VGetArrayPointer(x);
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * xd[i];
  return sum;
}

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) { return SUNLinSolInitialize_Band(content(s)->band); }
sunindextype last_flag(SUNLinearSolver s) { return content(s)->last_flag; }

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content* c = content(s);
  c->low_rank = false;
  int flag = SUNLinSolSetup_Band(c->band, a);  // LU of P in place
  c->last_flag = flag;
  if (flag != 0) return flag;
  if (!c->coupling || !c->coupling->active) return 0;
  double gamma = 0.0;
  if (CVodeGetCurrentGamma(c->cvode_mem, &gamma) != CV_SUCCESS) return SUNLS_PACKAGE_FAIL_UNREC;
  for (int k = 0; k < 2; ++k) {
    double* w = N_VGetArrayPointer(c->work);
    const auto& u = c->coupling->u[k];
    for (std::size_t i = 0; i < u.size(); ++i) w[i] = gamma * u[i];
    flag = SUNLinSolSolve_Band(c->band, a, c->z[k], c->work, 0.0);
    if (flag != 0) return c->last_flag = flag, flag;
  }
  // C = I - V^T Z (2x2) and its inverse.
  double m[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) m[i][j] = (i == j ? 1.0 : 0.0) - dot(c->coupling->v[i], c->z[j]);
  const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  if (!std::isfinite(det) || std::abs(det) < 1e-14) {
    c->last_flag = 1;
    return 1;  // recoverable: CVODE retries with a fresh Jacobian / smaller step
  }
  c->c_inverse[0][0] = m[1][1] / det;
  c->c_inverse[1][1] = m[0][0] / det;
  c->c_inverse[0][1] = -m[0][1] / det;
  c->c_inverse[1][0] = -m[1][0] / det;
  c->low_rank = true;
  return 0;
}

void close_invariant_rows(const LowRankCoupling* coupling, N_Vector x, N_Vector b) {
  if (!coupling) return;
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  for (const auto& closed : coupling->closed_rows) {
    double sum = 0.0;
    for (long i : closed.sum) sum += xd[i] - bd[i];
    xd[closed.row] = bd[closed.row] + closed.sign * sum;
  }
}

int solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, realtype tol) {
  Content* c = content(s);
  int flag = SUNLinSolSolve_Band(c->band, a, x, b, tol);  // x = P^-1 b
  c->last_flag = flag;
  if (flag != 0) return flag;
  if (!c->low_rank) {
    close_invariant_rows(c->coupling, x, b);
    return 0;
  }
  const double t0 = dot(c->coupling->v[0], x), t1 = dot(c->coupling->v[1], x);
  const double d0 = c->c_inverse[0][0] * t0 + c->c_inverse[0][1] * t1;
  const double d1 = c->c_inverse[1][0] * t0 + c->c_inverse[1][1] * t1;
  N_VLinearSum(d0, c->z[0], 1.0, x, x);
  N_VLinearSum(d1, c->z[1], 1.0, x, x);
  close_invariant_rows(c->coupling, x, b);
  return 0;
}

int free_solver(SUNLinearSolver s) {
  if (!s) return 0;
  if (Content* c = content(s)) {
    if (c->band) SUNLinSolFree(c->band);
    for (N_Vector v : {c->z[0], c->z[1], c->work})
      if (v) N_VDestroy(v);
    delete c;
    s->content = nullptr;
  }
  SUNLinSolFreeEmpty(s);
  return 0;
}

}  // namespace

SUNLinearSolver make_bordered_band_solver(N_Vector y, SUNMatrix band, void* cvode_mem,
                                          const LowRankCoupling* coupling, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  auto* c = new (std::nothrow) Content;
  if (!c) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  s->content = c;
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  c->cvode_mem = cvode_mem;
  c->coupling = coupling;
  c->band = SUNLinSol_Band(y, band, ctx);
  c->z[0] = N_VClone(y);
  c->z[1] = N_VClone(y);
  c->work = N_VClone(y);
  if (!c->band || !c->z[0] || !c->z[1] || !c->work) {
    free_solver(s);
    return nullptr;
  }
  return s;
}

}  // namespace suspension::frac1d
