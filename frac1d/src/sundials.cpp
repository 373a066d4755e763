#include "sundials.hpp"

#include <suspension/core/error.hpp>

#include <cstdlib>

namespace suspension::frac1d::sundials {

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by CVODE
  std::string out = name ? name : "unknown";
  std::free(name);
  return out;
}

void check(int flag, const char* call) {
  if (flag >= 0) return;
  throw Error(std::string("SUNDIALS call ") + call + " failed with code " +
              std::to_string(flag) + " (" + flag_name(flag) + ")");
}

void check_created(const void* object, const char* call) {
  if (!object) throw Error(std::string("SUNDIALS call ") + call + " returned NULL");
}

Context::Context() { check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create"); }
Context::~Context() { SUNContext_Free(&ctx_); }

Vector make_vector(long length, SUNContext ctx) {
  N_Vector v = N_VNew_Serial(static_cast<sunindextype>(length), ctx);
  check_created(v, "N_VNew_Serial");
  return Vector(v);
}

CvodeMemory::CvodeMemory(int method, SUNContext ctx) : mem_(CVodeCreate(method, ctx)) {
  check_created(mem_, "CVodeCreate");
}
CvodeMemory::~CvodeMemory() { CVodeFree(&mem_); }

}  // namespace suspension::frac1d::sundials
