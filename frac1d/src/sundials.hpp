// RAII owners for the SUNDIALS objects frac1d uses, and the one return-code check.
// Creation order (SUNDIALS examples): context, vectors, CVODE memory, matrix, linear
// solver; destruction runs in reverse through the members of the owning class.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <string>

namespace suspension::frac1d::sundials {

// Throw suspension::Error naming the call when a SUNDIALS return code is negative
// (CVODE, CVLS and SUNLinSol all use negative codes for failure).
void check(int flag, const char* call);
// Throw when a constructor returned NULL.
void check_created(const void* object, const char* call);
// CVODE's name for a return code ("CV_CONV_FAILURE").
std::string flag_name(int flag);

class Context {
 public:
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  operator SUNContext() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
Vector make_vector(long length, SUNContext ctx);

struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;

struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;

class CvodeMemory {
 public:
  CvodeMemory(int method, SUNContext ctx);
  ~CvodeMemory();
  CvodeMemory(const CvodeMemory&) = delete;
  CvodeMemory& operator=(const CvodeMemory&) = delete;
  void* get() const { return mem_; }

 private:
  void* mem_ = nullptr;
};

}  // namespace suspension::frac1d::sundials
