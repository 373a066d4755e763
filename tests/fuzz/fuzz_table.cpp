// Fuzz target: a mu_r(c) table read by closure::read_table. The bytes are written to a
// private file (the loader takes a path) and read: CSV, or HDF5 when they start with the
// HDF5 signature (the seed corpus has both; see fuzz_table_hdf5.cpp for HDF5 contents).
#include <suspension/fit.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"

namespace {
std::filesystem::path scratch() {
  static const auto path = [] {
    auto dir = std::filesystem::temp_directory_path() / ("suspension-fuzz-table-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / "table";
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = scratch();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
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
