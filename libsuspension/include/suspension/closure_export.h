/* Symbol visibility of libsuspension_closure.
 *
 * The library is built with -fvisibility=hidden: only what is marked SUSPENSION_CLOSURE_API
 * (the C API, the Closure class, the free functions of closure.hpp and fit.hpp) is exported,
 * so its internals and the static project utilities linked into it cannot clash with the
 * symbols of a host program. For a consumer the macro only restates the default visibility. */
#ifndef SUSPENSION_CLOSURE_EXPORT_H
#define SUSPENSION_CLOSURE_EXPORT_H

#if defined(_WIN32)
#  if defined(SUSPENSION_CLOSURE_BUILDING)
#    define SUSPENSION_CLOSURE_API __declspec(dllexport)
#  else
#    define SUSPENSION_CLOSURE_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define SUSPENSION_CLOSURE_API __attribute__((visibility("default")))
#else
#  define SUSPENSION_CLOSURE_API
#endif

#endif /* SUSPENSION_CLOSURE_EXPORT_H */
