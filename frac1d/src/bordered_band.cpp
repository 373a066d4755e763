#include "bordered_band.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

namespace suspension::frac1d {
namespace {

struct Content {
  SUNLinearSolver band = nullptr;  // inner SUNLinSol_Band (owned)
  void* cvode_mem = nullptr;
  const LowRankCoupling* coupling = nullptr;
  std::vector<N_Vector> z;  // P^-1 (gamma u_k), one per rank-one term
  N_Vector work = nullptr;
  // LU (partial pivoting) of C = I - V^T Z, r x r, row-major, and its pivots
  std::vector<double> c_lu;
  std::vector<int> c_pivot;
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
  if (!c->coupling || !c->coupling->active || c->coupling->u.empty()) return 0;
  double gamma = 0.0;
  if (CVodeGetCurrentGamma(c->cvode_mem, &gamma) != CV_SUCCESS) return SUNLS_PACKAGE_FAIL_UNREC;
  const std::size_t r = c->coupling->u.size();
  while (c->z.size() < r) {
    c->z.push_back(N_VClone(c->work));
    if (!c->z.back()) return SUNLS_MEM_FAIL;
  }
  for (std::size_t k = 0; k < r; ++k) {
    double* w = N_VGetArrayPointer(c->work);
    const auto& u = c->coupling->u[k];
    for (std::size_t i = 0; i < u.size(); ++i) w[i] = gamma * u[i];
    flag = SUNLinSolSolve_Band(c->band, a, c->z[k], c->work, 0.0);
    if (flag != 0) return c->last_flag = flag, flag;
  }
  // C = I - V^T Z (r x r), factored by Gaussian elimination with partial pivoting.
  auto& m = c->c_lu;
  m.assign(r * r, 0.0);
  c->c_pivot.assign(r, 0);
  double scale = 0.0;
  for (std::size_t i = 0; i < r; ++i)
    for (std::size_t j = 0; j < r; ++j) {
      m[i * r + j] = (i == j ? 1.0 : 0.0) - dot(c->coupling->v[i], c->z[j]);
      scale = std::max(scale, std::abs(m[i * r + j]));
    }
  for (std::size_t k = 0; k < r; ++k) {
    std::size_t piv = k;
    for (std::size_t i = k + 1; i < r; ++i)
      if (std::abs(m[i * r + k]) > std::abs(m[piv * r + k])) piv = i;
    c->c_pivot[k] = static_cast<int>(piv);
    if (piv != k)
      for (std::size_t j = 0; j < r; ++j) std::swap(m[k * r + j], m[piv * r + j]);
    const double d = m[k * r + k];
    if (!std::isfinite(d) || std::abs(d) < 1e-14 * std::max(scale, 1.0)) {
      c->last_flag = 1;
      return 1;  // recoverable: CVODE retries with a fresh Jacobian / smaller step
    }
    for (std::size_t i = k + 1; i < r; ++i) {
      const double f = m[i * r + k] /= d;
      for (std::size_t j = k + 1; j < r; ++j) m[i * r + j] -= f * m[k * r + j];
    }
  }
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
  // d = C^-1 V^T x, then x += Z d.
  const std::size_t r = c->coupling->u.size();
  std::vector<double> d(r);
  for (std::size_t i = 0; i < r; ++i) d[i] = dot(c->coupling->v[i], x);
  const auto& m = c->c_lu;
  for (std::size_t k = 0; k < r; ++k) std::swap(d[k], d[static_cast<std::size_t>(c->c_pivot[k])]);
  for (std::size_t i = 1; i < r; ++i)
    for (std::size_t j = 0; j < i; ++j) d[i] -= m[i * r + j] * d[j];
  for (std::size_t i = r; i-- > 0;) {
    for (std::size_t j = i + 1; j < r; ++j) d[i] -= m[i * r + j] * d[j];
    d[i] /= m[i * r + i];
  }
  for (std::size_t k = 0; k < r; ++k) N_VLinearSum(d[k], c->z[k], 1.0, x, x);
  close_invariant_rows(c->coupling, x, b);
  return 0;
}

int free_solver(SUNLinearSolver s) {
  if (!s) return 0;
  if (Content* c = content(s)) {
    if (c->band) SUNLinSolFree(c->band);
    for (N_Vector v : c->z)
      if (v) N_VDestroy(v);
    if (c->work) N_VDestroy(c->work);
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
  c->work = N_VClone(y);
  if (!c->band || !c->work) {
    free_solver(s);
    return nullptr;
  }
  return s;
}

}  // namespace suspension::frac1d
