// The bordered band solver (banded LU + rank-2 Woodbury + closed integrator rows) against a
// dense solve, and what the bordering buys CVODE.
#include <cvode/cvode.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_band.h>

#include <cmath>
#include <random>
#include <vector>

#include "bordered_band.hpp"
#include "cases.hpp"
#include "sundials.hpp"

using namespace frac1d_test;
namespace sd = suspension::frac1d::sundials;

namespace {

// Dense Gaussian elimination with partial pivoting (the reference).
std::vector<double> dense_solve(std::vector<std::vector<double>> a, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::abs(a[i][k]) > std::abs(a[piv][k])) piv = i;
    std::swap(a[k], a[piv]);
    std::swap(b[k], b[piv]);
    for (std::size_t i = k + 1; i < n; ++i) {
      const double m = a[i][k] / a[k][k];
      for (std::size_t j = k; j < n; ++j) a[i][j] -= m * a[k][j];
      b[i] -= m * b[k];
    }
  }
  std::vector<double> x(n);
  for (std::size_t k = n; k-- > 0;) {
    double s = b[k];
    for (std::size_t j = k + 1; j < n; ++j) s -= a[k][j] * x[j];
    x[k] = s / a[k][k];
  }
  return x;
}

int zero_rhs(double, N_Vector, N_Vector ydot, void*) {
  N_VConst(0.0, ydot);
  return 0;
}

}  // namespace

// (I - gamma B) - gamma (u0 v0^T + u1 v1^T), B banded random, u dense, v with a few entries
// (as in frac1d): the solver's x against the dense solve, to 1e-12 relative.
TEST(BorderedBand, MatchesDenseSolve) {
  const long n = 40, mu = 3, ml = 4;
  sd::Context ctx;
  sd::Vector y = sd::make_vector(n, ctx), x = sd::make_vector(n, ctx), b = sd::make_vector(n, ctx);
  N_VConst(1.0, y.get());
  // A CVODE memory only to provide gamma (CVodeGetCurrentGamma): set up, one step.
  sd::CvodeMemory mem(CV_BDF, ctx);
  sd::check(CVodeInit(mem.get(), zero_rhs, 0.0, y.get()), "CVodeInit");
  sd::check(CVodeSStolerances(mem.get(), 1e-6, 1e-8), "CVodeSStolerances");
  double gamma = 0.0;
  sd::check(CVodeGetCurrentGamma(mem.get(), &gamma), "CVodeGetCurrentGamma");

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<std::vector<double>> dense(n, std::vector<double>(n, 0.0));
  sd::Matrix band(SUNBandMatrix(n, mu, ml, ctx));
  for (long j = 0; j < n; ++j)
    for (long i = std::max(0L, j - mu); i <= std::min(n - 1, j + ml); ++i) {
      const double bij = uni(rng) + (i == j ? 5.0 : 0.0);
      SM_ELEMENT_B(band.get(), i, j) = (i == j ? 1.0 : 0.0) - gamma * bij;
      dense[i][j] = SM_ELEMENT_B(band.get(), i, j);
    }
  suspension::frac1d::LowRankCoupling coupling;
  coupling.u.resize(2);
  coupling.v.resize(2);
  for (auto& u : coupling.u) {
    u.resize(n);
    for (double& v : u) v = uni(rng);
  }
  for (auto& v : coupling.v) v.assign(n, 0.0);
  coupling.v[0][n - 1] = 1.0;
  coupling.v[1][n - 2] = 0.7;
  coupling.v[1][n - 3] = -0.3;
  coupling.active = true;
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j)
      dense[i][j] -= gamma * (coupling.u[0][i] * coupling.v[0][j] + coupling.u[1][i] * coupling.v[1][j]);
  sd::LinearSolver solver(
      suspension::frac1d::make_bordered_band_solver(y.get(), band.get(), mem.get(), &coupling, ctx));
  ASSERT_NE(solver.get(), nullptr);
  ASSERT_EQ(SUNLinSolInitialize(solver.get()), 0);
  ASSERT_EQ(SUNLinSolSetup(solver.get(), band.get()), 0);
  std::vector<double> rhs(n);
  for (long i = 0; i < n; ++i) rhs[i] = N_VGetArrayPointer(b.get())[i] = uni(rng);
  ASSERT_EQ(SUNLinSolSolve(solver.get(), band.get(), x.get(), b.get(), 0.0), 0);
  const std::vector<double> expected = dense_solve(dense, rhs);
  for (long i = 0; i < n; ++i)
    EXPECT_NEAR(N_VGetArrayPointer(x.get())[i], expected[i], 1e-12 * (1 + std::abs(expected[i])));
}

// The two global couplings of the scaled grid matter to Newton: without them (band only),
// CVODE needs several times the Newton convergence failures and steps for the same answer.
TEST(BorderedBand, BorderingPaysOff) {
  Params p = nordgren_case(100, 1e-6);
  const Result bordered = run(p);
  p.jacobian = JacobianMode::banded;
  const Result banded = run(p);
  ASSERT_EQ(bordered.status, Status::completed);
  ASSERT_EQ(banded.status, Status::completed);
  EXPECT_LT(5 * bordered.statistics.nonlinear_failures, banded.statistics.nonlinear_failures);
  EXPECT_LT(bordered.statistics.steps, banded.statistics.steps);
  // both converge to the same solution (within the tolerance-level time error)
  EXPECT_LT(relative(bordered.history.length.back(), banded.history.length.back()), 1e-4);
}
