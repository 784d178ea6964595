// What every fuzz target shares: bad input must end in core::InputError (the error the command
// turns into exit code 2 with file, line and key); anything else that escapes — another exception,
// a crash, a sanitizer report, a non-finite number in a result — is a bug, and libFuzzer keeps the
// input that found it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace grove::fuzz {

inline std::string Text(const std::uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `parse`; InputError is the expected way to refuse.
template <typename Parse>
void Refuses(Parse&& parse) {
  try {
    parse();
  } catch (const core::InputError&) {
  }
}

// Aborts (a finding) when a value that a reader accepted is NaN or infinite.
inline void Finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    std::fprintf(stderr, "fuzz: accepted a non-finite %s\n", what);
    std::abort();
  }
}

// Aborts (a finding) when what a reader promised of an accepted input does not hold.
inline void Holds(bool promise, const char* what) {
  if (!promise) {
    std::fprintf(stderr, "fuzz: accepted an input but %s\n", what);
    std::abort();
  }
}

}  // namespace grove::fuzz
