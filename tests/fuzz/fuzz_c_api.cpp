// Fuzz target: the C API (closure.h) with the strings and arrays a Fortran or C caller
// may pass: a model name and parameters, a table (c, mu_r, n), concentrations for
// eval/eval_n, a cap for regularize, a closure file's text for open (written to a private
// file), and NULL pointers. Every call must return 0 or a SUSPENSION_ERROR_* code with a
// message, never crash; a closure that is made is evaluated, queried and closed.
#include <suspension/closure.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double number() {
    const std::uint8_t kind = byte();
    if (kind < 128) return kind / 128.0;  // an ordinary concentration
    std::uint64_t bits = 0;  // eight bytes, little end first: any double, NaN and inf included
    for (int i = 0; i < 8; ++i) bits |= std::uint64_t{byte()} << (8 * i);
    return std::bit_cast<double>(bits);
  }
  std::string string() {
    const std::size_t n = byte() % 24;
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(byte());
    return s;
  }
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(data_ + at_), size_ - at_);
    at_ = size_;
    return s;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// A failed call must leave a message.
void check(int status) {
  if (status != 0 && std::strlen(suspension_last_error()) == 0) {
    std::fprintf(stderr, "fuzz: status %d without a message\n", status);
    __builtin_trap();
  }
}

void exercise(suspension_closure* law, Bytes& in) {
  double mu = 0, dmu = 0, c_star = 0, cap = 0, mu0 = 0;
  const char* units = nullptr;
  check(suspension_closure_eval(law, in.number(), &mu, &dmu));
  check(suspension_closure_eval(law, in.number(), nullptr, nullptr));
  std::vector<double> c(in.byte() % 8), out(c.size()), d(c.size());
  for (auto& x : c) x = in.number();
  check(suspension_closure_eval_n(law, c.data(), c.size(), out.data(), d.data()));
  check(suspension_closure_eval_n(law, c.empty() ? nullptr : c.data(), c.size(), nullptr, d.data()));
  check(suspension_closure_regularize(law, in.number()));
  check(suspension_closure_eval(law, in.number(), &mu, &dmu));
  (void)suspension_closure_model(law);
  check(suspension_closure_c_star(law, &c_star));
  check(suspension_closure_c_cap(law, &cap));
  check(suspension_closure_mu0(law, &mu0, &units));
  check(suspension_closure_mu0(law, nullptr, nullptr));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  suspension_closure* law = nullptr;
  switch (in.byte() % 4) {
    case 0: {
      const std::string model = in.string();
      const double c_star = in.number(), a = in.number();
      check(suspension_closure_make(in.byte() & 1 ? model.c_str() : nullptr, c_star, a, &law));
      break;
    }
    case 1: {
      std::vector<double> c(in.byte() % 12), mu(c.size());
      for (std::size_t i = 0; i < c.size(); ++i) {
        c[i] = in.number();
        mu[i] = 1 + 4 * in.number();
      }
      const std::uint8_t nulls = in.byte();
      check(suspension_closure_make_tabulated(nulls & 1 ? nullptr : c.data(), nulls & 2 ? nullptr : mu.data(),
                                              c.size(), &law));
      break;
    }
    case 2: {
      static const auto path = std::filesystem::temp_directory_path() /
                               ("suspension-fuzz-c-api-" + std::to_string(::getpid()) + ".yaml");
      std::ofstream(path, std::ios::binary | std::ios::trunc) << in.rest();
      check(suspension_closure_open(path.c_str(), &law));
      break;
    }
    default:
      check(suspension_closure_open(nullptr, &law));
      check(suspension_closure_make("maron-pierce", 0.77, 2.0, nullptr));
      check(suspension_closure_eval(nullptr, 0.3, nullptr, nullptr));
      (void)suspension_closure_model(nullptr);
      break;
  }
  if (law) exercise(law, in);
  suspension_closure_close(law);
  return 0;
}
