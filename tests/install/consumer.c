/* Outside C consumer of the installed package, built with pkg-config. */
#include <math.h>
#include <stdio.h>
#include <suspension/closure.h>

int main(void) {
  suspension_closure *law = NULL;
  double mu = 0.0, dmu = 0.0;
  if (suspension_closure_make("maron-pierce", 0.77, 2.0, &law) != SUSPENSION_OK ||
      suspension_closure_eval(law, 0.3, &mu, &dmu) != SUSPENSION_OK) {
    fprintf(stderr, "FAILED: %s\n", suspension_last_error());
    return 1;
  }
  printf("C consumer: mu_r(0.3) = %.6g, dmu_r/dc = %.6g\n", mu, dmu);
  if (fabs(mu - 2.68402) > 5e-6 || fabs(dmu - 11.4214) > 5e-5) {
    fprintf(stderr, "FAILED: wrong values\n");
    return 1;
  }
  if (suspension_closure_eval(law, 0.8, &mu, &dmu) != SUSPENSION_ERROR_DOMAIN) {
    fprintf(stderr, "FAILED: c > c* must be a domain error\n");
    return 1;
  }
  suspension_closure_close(law);
  return 0;
}
