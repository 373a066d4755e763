// Fuzz target: the contents of an HDF5 table (closure::read_table on group /table). The
// bytes describe a well-formed HDF5 file (which datasets exist, their type, rank and
// values: lengths and doubles taken from the bytes, so NaN, inf, negative and huge values
// come naturally); the file is written with h5::File and read back. Random bytes as an
// HDF5 file exercise libhdf5's own parser more than ours: fuzz_table has such seeds.
#include <suspension/io/hdf5.hpp>
#include <suspension/fit.hpp>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <vector>

#include "fuzz_support.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double number() {
    std::uint64_t bits = 0;  // eight bytes, little end first: any double, NaN and inf included
    for (int i = 0; i < 8; ++i) bits |= std::uint64_t{byte()} << (8 * i);
    return std::bit_cast<double>(bits);
  }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

std::filesystem::path scratch() {
  static const auto path = [] {
    auto dir = std::filesystem::temp_directory_path() / ("suspension-fuzz-table-h5-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / "table.h5";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const auto path = scratch();
  {
    auto file = suspension::h5::File::create(path);
    const std::uint8_t which = in.byte();
    const char* names[] = {"/table/c", "/table/mu_r", "/table/mu_r_stderr", "/table/sigma"};
    for (int k = 0; k < 4; ++k) {
      if (!(which & (1u << k))) continue;
      const std::uint8_t shape = in.byte();
      const std::size_t n = in.byte() % 40;
      std::vector<double> values;
      for (std::size_t i = 0; i < n; ++i) {
        // Half the values small and exact (0, 0.05, ...; 1, 1.1, ...), half raw doubles.
        const std::uint8_t kind = in.byte();
        values.push_back(kind & 1 ? in.number() : 0.05 * (kind >> 1));
      }
      switch (shape % 5) {
        case 0:
          file.write(names[k], values, "1");
          break;
        case 1: {
          std::vector<std::int64_t> ints;
          for (double v : values) ints.push_back(static_cast<std::int64_t>(v > -1e15 && v < 1e15 ? v : 0));
          file.write(names[k], ints);
          break;
        }
        case 2:
          file.write_scalar(names[k], values.empty() ? 0.0 : values[0]);
          break;
        case 3:  // a 2 x m matrix where a column is expected
          values.resize(values.size() / 2 * 2);
          file.write_matrix(names[k], values, 2, values.size() / 2);
          break;
        default:
          file.write_string(names[k], std::string(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 16)));
          break;
      }
    }
    if (which & 0x10) file.set_attribute("/table", "units", "1");
    file.close();
  }
  suspension::fuzz::expect_only_errors([&] {
    const auto table = suspension::closure::read_table(path);
    if (table.c.size() != table.mu_r.size() || table.c.size() != table.sigma.size()) {
      std::fprintf(stderr, "fuzz: a table that loaded has columns of different lengths\n");
      __builtin_trap();
    }
  });
  return 0;
}
