// Outside consumer of the installed package (C++17: the installed headers must not need
// the project's C++20): the acceptance numbers, a domain error caught across the shared
// library boundary, a closure file written and read back, and a fit.
#include <suspension/closure.hpp>
#include <suspension/fit.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace sc = suspension::closure;

int main(int argc, char** argv) {
  int failures = 0;
  const auto check = [&](bool ok, const char* what) {
    if (!ok) {
      std::fprintf(stderr, "FAILED: %s\n", what);
      ++failures;
    }
  };
  const auto mp = sc::make("maron-pierce", 0.77, 2.0);
  const sc::Value v = mp->evaluate(0.3);
  std::printf("maron-pierce c*=0.77 at c=0.3: mu_r = %.6g, dmu_r/dc = %.6g\n", v.relative_viscosity,
              v.derivative);
  check(std::fabs(v.relative_viscosity - 2.68402) < 5e-6, "mu_r(0.3) = 2.68402");
  check(std::fabs(v.derivative - 11.4214) < 5e-5, "dmu_r/dc(0.3) = 11.4214");

  bool caught = false;
  try {
    mp->evaluate(0.8);
  } catch (const sc::DomainError& e) {
    caught = std::string(e.what()).find("0.8") != std::string::npos;
  }
  check(caught, "DomainError caught by the consumer");
  caught = false;
  try {
    sc::make("maron-peirce", 0.77, 2.0);
  } catch (const suspension::Error&) {  // InputError, caught as its base
    caught = true;
  }
  check(caught, "InputError caught as suspension::Error");

  if (argc > 1) {
    sc::ClosureFile file;
    file.closure = mp->regularized(0.7);
    file.mu0 = 1e-3;
    sc::save(file, argv[1]);
    const sc::ClosureFile back = sc::load(argv[1]);
    check(back.closure->relative_viscosity(0.9) == file.closure->relative_viscosity(0.9),
          "closure file round trip");
  }

  sc::FitData data;
  for (int i = 1; i <= 12; ++i) {
    const double c = 0.05 * i;
    data.c.push_back(c);
    data.mu_r.push_back(mp->relative_viscosity(c));
    data.sigma.push_back(0.02 * data.mu_r.back());
  }
  sc::FitOptions options;
  options.bootstrap_samples = 50;
  const auto fits = sc::fit_models(data, options);
  check(fits.front().model() == "maron-pierce", "fit ranks maron-pierce first");
  check(std::fabs(fits.front().closure->critical_concentration() - 0.77) < 1e-8, "fit recovers c*");
  std::printf("consumer: %d failures\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
