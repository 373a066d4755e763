// Shared pieces of the fuzz targets (README.md here): the bytes as text, and the one
// rule every loader must keep: bad input ends in suspension::Error (InputError for a
// scene or closure file); any other exception, a crash, a hang or a sanitizer report is
// a bug. A foreign exception is turned into a trap so that libFuzzer records the input.
#pragma once

#include <suspension/core/error.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

namespace suspension::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Run `load` on the input: an Error is the expected answer to bad input; anything
// else that escapes is a bug.
template <class F>
void expect_only_errors(F&& load) {
  try {
    load();
  } catch (const suspension::Error&) {
    // refused with a message: fine
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception that is not suspension::Error escaped: %s\n", e.what());
    __builtin_trap();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-std exception escaped\n");
    __builtin_trap();
  }
}

}  // namespace suspension::fuzz
