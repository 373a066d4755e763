// The C API (suspension/closure.h): a thin layer over the C++ closures. Every entry point
// catches everything; failures set a thread-local message and return a non-zero code.
#include <suspension/closure.h>
#include <suspension/closure.hpp>

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <string>

struct suspension_closure {
  std::unique_ptr<suspension::closure::Closure> closure;
  std::string model;  // kept for suspension_closure_model()
  double mu0 = 1.0;
  std::string mu0_units = "1";
  int dimension = 2;                       // 2 (area fraction) or 3 (volume fraction)
  std::optional<suspension::closure::ValidRange> valid_range;  // a file's; absent: the law's
};

namespace {

thread_local std::string last_error;

int fail(int code, std::string message) {
  try {
    last_error = std::move(message);
  } catch (...) {
    // out of memory while reporting: keep the old message rather than throw
  }
  return code;
}

// Run `body`, translating every exception into a return code and a message.
template <class Body>
int guarded(const char* function, Body&& body) noexcept {
  try {
    body();
    return SUSPENSION_OK;
  } catch (const suspension::closure::DomainError& e) {
    return fail(SUSPENSION_ERROR_DOMAIN, std::string(function) + ": " + e.what());
  } catch (const suspension::InputError& e) {
    return fail(e.file() == "<arguments>" ? SUSPENSION_ERROR_ARGUMENT : SUSPENSION_ERROR_FILE,
                std::string(function) + ": " + e.what());
  } catch (const suspension::Error& e) {
    return fail(SUSPENSION_ERROR_FILE, std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(SUSPENSION_ERROR_INTERNAL, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(SUSPENSION_ERROR_INTERNAL, std::string(function) + ": internal error: " + e.what());
  } catch (...) {
    return fail(SUSPENSION_ERROR_INTERNAL, std::string(function) + ": unknown internal error");
  }
}

int null_argument(const char* function, const char* name) {
  return fail(SUSPENSION_ERROR_ARGUMENT, std::string(function) + ": argument '" + name +
                                             "' is NULL");
}

suspension_closure* wrap(std::unique_ptr<suspension::closure::Closure> closure) {
  auto handle = std::make_unique<suspension_closure>();
  handle->model = closure->model();
  handle->dimension = static_cast<int>(suspension::closure::model_dimension(handle->model));
  handle->closure = std::move(closure);
  return handle.release();
}

}  // namespace

extern "C" {

int suspension_closure_open(const char* yaml_path, suspension_closure** out) {
  if (yaml_path == nullptr) return null_argument(__func__, "yaml_path");
  if (out == nullptr) return null_argument(__func__, "out");
  return guarded(__func__, [&] {
    suspension::closure::ClosureFile file = suspension::closure::load(yaml_path);
    suspension_closure* handle = wrap(std::move(file.closure));
    handle->mu0 = file.mu0;
    handle->mu0_units = file.mu0_units;
    handle->dimension = static_cast<int>(file.dimension);
    handle->valid_range = file.valid_range;
    *out = handle;
  });
}

int suspension_closure_make(const char* model, double c_star, double A, suspension_closure** out) {
  if (model == nullptr) return null_argument(__func__, "model");
  if (out == nullptr) return null_argument(__func__, "out");
  return guarded(__func__, [&] { *out = wrap(suspension::closure::make(model, c_star, A)); });
}

int suspension_closure_make_tabulated(const double* c, const double* mu_r, size_t n,
                                      suspension_closure** out) {
  if (c == nullptr) return null_argument(__func__, "c");
  if (mu_r == nullptr) return null_argument(__func__, "mu_r");
  if (out == nullptr) return null_argument(__func__, "out");
  return guarded(__func__, [&] {
    *out = wrap(suspension::closure::make_tabulated(std::vector<double>(c, c + n),
                                                    std::vector<double>(mu_r, mu_r + n)));
  });
}

int suspension_closure_regularize(suspension_closure* closure, double c_cap) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  return guarded(__func__, [&] { closure->closure = closure->closure->regularized(c_cap); });
}

int suspension_closure_eval(const suspension_closure* closure, double c,
                            double* relative_viscosity, double* derivative) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  return guarded(__func__, [&] {
    const suspension::closure::Value v = closure->closure->evaluate(c);
    if (relative_viscosity != nullptr) *relative_viscosity = v.relative_viscosity;
    if (derivative != nullptr) *derivative = v.derivative;
  });
}

int suspension_closure_eval_n(const suspension_closure* closure, const double* c, size_t n,
                              double* relative_viscosity, double* derivative) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  if (c == nullptr && n > 0) return null_argument(__func__, "c");
  return guarded(__func__, [&] {
    for (size_t i = 0; i < n; ++i) {
      suspension::closure::Value v{};
      try {
        v = closure->closure->evaluate(c[i]);
      } catch (const suspension::closure::DomainError& e) {
        throw suspension::closure::DomainError("c[" + std::to_string(i) + "]: " + e.what());
      }
      if (relative_viscosity != nullptr) relative_viscosity[i] = v.relative_viscosity;
      if (derivative != nullptr) derivative[i] = v.derivative;
    }
  });
}

const char* suspension_closure_model(const suspension_closure* closure) {
  if (closure == nullptr) {
    null_argument(__func__, "closure");
    return nullptr;
  }
  return closure->model.c_str();
}

int suspension_closure_c_star(const suspension_closure* closure, double* c_star) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  if (c_star == nullptr) return null_argument(__func__, "c_star");
  *c_star = closure->closure->critical_concentration();
  return SUSPENSION_OK;
}

int suspension_closure_c_cap(const suspension_closure* closure, double* c_cap) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  if (c_cap == nullptr) return null_argument(__func__, "c_cap");
  const auto& regularization = closure->closure->regularization();
  *c_cap = regularization ? regularization->c_cap : std::numeric_limits<double>::infinity();
  return SUSPENSION_OK;
}

int suspension_closure_mu0(const suspension_closure* closure, double* mu0, const char** units) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  if (mu0 != nullptr) *mu0 = closure->mu0;
  if (units != nullptr) *units = closure->mu0_units.c_str();
  return SUSPENSION_OK;
}

int suspension_closure_valid_range(const suspension_closure* closure, double* lo, double* hi) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  if (lo == nullptr) return null_argument(__func__, "lo");
  if (hi == nullptr) return null_argument(__func__, "hi");
  const suspension::closure::ValidRange range =
      closure->valid_range ? *closure->valid_range
                           : suspension::closure::valid_range(*closure->closure);
  *lo = range.lo;
  *hi = range.hi;
  return SUSPENSION_OK;
}

int suspension_closure_dimension(const suspension_closure* closure, int* dimension) {
  if (closure == nullptr) return null_argument(__func__, "closure");
  if (dimension == nullptr) return null_argument(__func__, "dimension");
  *dimension = closure->dimension;
  return SUSPENSION_OK;
}

const char* suspension_last_error(void) { return last_error.c_str(); }

void suspension_closure_close(suspension_closure* closure) { delete closure; }

}  // extern "C"
