/* C API of the suspension viscosity closures, for C and Fortran (ISO_C_BINDING) codes.
 *
 * mu_s(c) = mu0 * mu_r(c): relative viscosity mu_r and its derivative dmu_r/dc of a
 * fluid-proppant slurry at solid volume (area) fraction c. Models: "einstein",
 * "mooney", "maron-pierce", "krieger-dougherty", "eilers", "thomas", "zarraga", "boyer"
 * (the last three 3D laws of other codes: OpenFOAM, Zarraga et al., Dontsov-Peirce), and
 * tabulated closures
 * (from a closure file or from arrays). See libsuspension/src/closure/README.md.
 *
 *   suspension_closure *mp = NULL;
 *   double mu, dmu;
 *   if (suspension_closure_make("maron-pierce", 0.77, 2.0, &mp) != 0 ||
 *       suspension_closure_eval(mp, 0.3, &mu, &dmu) != 0) {
 *     fprintf(stderr, "%s\n", suspension_last_error());
 *   }                                   // mu = 2.68402, dmu = 11.4214
 *   suspension_closure_close(mp);
 *
 * Conventions: every int function returns SUSPENSION_OK (0) on success and a non-zero
 * SUSPENSION_ERROR_* code on failure, with a message from suspension_last_error(); no
 * function ever lets a C++ exception out. Output arguments are written only on success.
 * A closure is immutable except through suspension_closure_regularize(): evaluating one
 * closure from several threads at once is safe; regularising it while others evaluate it
 * is not. */
#ifndef SUSPENSION_CLOSURE_H
#define SUSPENSION_CLOSURE_H

#include <stddef.h>

#include <suspension/closure_export.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes. */
enum {
  SUSPENSION_OK = 0,
  SUSPENSION_ERROR_ARGUMENT = 1, /* bad model name, parameter, null pointer */
  SUSPENSION_ERROR_DOMAIN = 2,   /* c < 0, not finite, or at/past c* without regularisation */
  SUSPENSION_ERROR_FILE = 3,     /* closure file missing, unreadable or invalid */
  SUSPENSION_ERROR_INTERNAL = 4  /* anything else (out of memory, a bug) */
};

/* An opaque closure. */
typedef struct suspension_closure suspension_closure;

/* Read a closure file (YAML, see the README for the format). */
SUSPENSION_CLOSURE_API int suspension_closure_open(const char *yaml_path,
                                                   suspension_closure **out);

/* A closure by model name. c_star: critical concentration (ignored by "einstein" and
 * "thomas"; zarraga's published value is 0.62, boyer's 0.585); A: Einstein coefficient, 2 in
 * 2D, 2.5 in 3D (used by einstein, mooney, krieger-dougherty, eilers only). boyer's mu1, mu2,
 * I0 take their published values 0.32, 0.7, 0.005 (a closure file may set them). */
SUSPENSION_CLOSURE_API int suspension_closure_make(const char *model, double c_star, double A,
                                                   suspension_closure **out);

/* A tabulated closure: PCHIP in log mu_r through n >= 2 points (c strictly increasing from
 * exactly 0, mu_r(0) = 1, mu_r non-decreasing). The arrays are copied. */
SUSPENSION_CLOSURE_API int suspension_closure_make_tabulated(const double *c, const double *mu_r,
                                                             size_t n, suspension_closure **out);

/* Continue the law past c_cap (0 < c_cap < c*) by its tangent line: finite, increasing and
 * C1 for all c >= 0. Replaces an earlier cap. */
SUSPENSION_CLOSURE_API int suspension_closure_regularize(suspension_closure *closure,
                                                         double c_cap);

/* mu_r(c) and dmu_r/dc. Either output pointer may be NULL. */
SUSPENSION_CLOSURE_API int suspension_closure_eval(const suspension_closure *closure, double c,
                                                   double *relative_viscosity,
                                                   double *derivative);

/* The same for n concentrations at once (Fortran arrays); stops at the first bad c and
 * reports its index in the message (the entries before it are written). Either output
 * array may be NULL. */
SUSPENSION_CLOSURE_API int suspension_closure_eval_n(const suspension_closure *closure,
                                                     const double *c, size_t n,
                                                     double *relative_viscosity,
                                                     double *derivative);

/* The model name ("maron-pierce", ..., "tabulated"); NULL for a NULL closure. The string
 * lives as long as the closure. */
SUSPENSION_CLOSURE_API const char *suspension_closure_model(const suspension_closure *closure);

/* c* (+inf for einstein, the last c of a table). */
SUSPENSION_CLOSURE_API int suspension_closure_c_star(const suspension_closure *closure,
                                                     double *c_star);

/* The regularisation cap; *c_cap = +inf when the closure is not regularised. */
SUSPENSION_CLOSURE_API int suspension_closure_c_cap(const suspension_closure *closure,
                                                    double *c_cap);

/* The base-fluid viscosity mu0 of a closure file and its units ("Pa s"); closures made by
 * suspension_closure_make have mu0 = 1 with units "1". *units lives as long as the closure;
 * either pointer may be NULL. */
SUSPENSION_CLOSURE_API int suspension_closure_mu0(const suspension_closure *closure, double *mu0,
                                                  const char **units);

/* Where the closure holds, lo <= c <= hi: a closure file's valid_range (the span of the data
 * it was fitted to) or, without one, the law's domain [0, c*) (hi = c*, itself excluded; a
 * table's [0, last c]); hi = +inf for "einstein" and "thomas", which have no c* (the library
 * claims no bound it does not know). Evaluating outside it still works (it is the law). */
SUSPENSION_CLOSURE_API int suspension_closure_valid_range(const suspension_closure *closure,
                                                          double *lo, double *hi);

/* The dimension c belongs to: 2 (area fraction of discs) or 3 (volume fraction of spheres),
 * from a closure file's `dimension`; for a closure made by name 3 for thomas, zarraga and
 * boyer (their constants are measured on spheres) and 2 otherwise. */
SUSPENSION_CLOSURE_API int suspension_closure_dimension(const suspension_closure *closure,
                                                        int *dimension);

/* The message of the last failure in this thread ("" if none). Valid until the next call
 * into this API from the same thread. */
SUSPENSION_CLOSURE_API const char *suspension_last_error(void);

/* Free a closure; NULL is allowed. */
SUSPENSION_CLOSURE_API void suspension_closure_close(suspension_closure *closure);

#ifdef __cplusplus
}
#endif

#endif /* SUSPENSION_CLOSURE_H */
