// Fuzz target: a closure file (YAML text) read by closure::load_string; a closure that
// loads is evaluated across and beyond its domain, regularised, written back with
// to_yaml and read again (the round trip must load).
#include <suspension/closure.hpp>

#include <cmath>
#include <limits>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  suspension::fuzz::expect_only_errors([&] {
    const auto file = suspension::closure::load_string(suspension::fuzz::text_of(data, size), "fuzz-closure.yaml");
    const auto& law = *file.closure;
    const double end = law.domain_end();
    for (double c : {0.0, 0.1, 0.3, 0.5, 0.7, 0.76, 0.99, 1.5, -0.1, std::nan(""),
                     std::numeric_limits<double>::infinity()}) {
      try {
        const auto v = law.evaluate(c);
        if (!std::isfinite(v.relative_viscosity) || !(v.relative_viscosity >= 1.0 - 1e-9)) {
          std::fprintf(stderr, "fuzz: mu_r(%g) = %g from a closure that loaded\n", c, v.relative_viscosity);
          __builtin_trap();
        }
      } catch (const suspension::closure::DomainError&) {
      }
    }
    if (std::isfinite(end) && end > 0) {
      const auto capped = law.regularized(0.5 * end);
      (void)capped->evaluate(10.0 * end);
    }
    (void)suspension::closure::load_string(suspension::closure::to_yaml(file), "fuzz-closure-round-trip.yaml");
  });
  return 0;
}
