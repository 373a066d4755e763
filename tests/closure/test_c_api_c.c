/* The C API compiled as C11 with -Wall -Wextra -Wpedantic: the header is valid C and the
 * acceptance numbers come out. Exits non-zero on any failure. */
#include <math.h>
#include <stdio.h>
#include <suspension/closure.h>

static int failures = 0;

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "FAILED: %s (%s)\n", what, suspension_last_error());
    ++failures;
  }
}

int main(void) {
  suspension_closure *mp = NULL;
  double mu = 0.0, dmu = 0.0, mu_at = 0.0, dmu_at = 0.0;
  check(suspension_closure_make("maron-pierce", 0.77, 2.0, &mp) == SUSPENSION_OK, "make");
  check(suspension_closure_eval(mp, 0.3, &mu, &dmu) == SUSPENSION_OK, "eval");
  check(fabs(mu - 2.68402) < 5e-6, "mu_r(0.3) = 2.68402");
  check(fabs(dmu - 11.4214) < 5e-5, "dmu_r/dc(0.3) = 11.4214");
  mu_at = mu;
  dmu_at = dmu;
  check(suspension_closure_eval(mp, 0.9, &mu, &dmu) == SUSPENSION_ERROR_DOMAIN, "c > c* is an error");
  check(suspension_closure_regularize(mp, 0.7) == SUSPENSION_OK, "regularize");
  check(suspension_closure_eval(mp, 0.9, &mu, &dmu) == SUSPENSION_OK && isfinite(mu), "finite past c*");
  {
    double lo = -1.0, hi = -1.0;
    int dimension = 0;
    check(suspension_closure_valid_range(mp, &lo, &hi) == SUSPENSION_OK && lo == 0.0 && hi == 0.77,
          "valid range [0, c*)");
    check(suspension_closure_dimension(mp, &dimension) == SUSPENSION_OK && dimension == 2, "2D");
  }
  suspension_closure_close(mp);
  printf("C API: mu_r(0.3) = %.6g, dmu_r/dc = %.6g, %d failures\n", mu_at, dmu_at, failures);
  return failures == 0 ? 0 : 1;
}
