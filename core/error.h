// Errors: bad input (exit 2) with its location, and run-time failures (exit 1).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace grove::core {

// One problem found in an input file: where it is and what is wrong.
struct Problem {
  std::string file;
  int line = 0;     // 1-based; 0 when unknown
  int column = 0;   // 1-based; 0 when unknown
  std::string key;  // dotted key path, e.g. "grove.canopy.height_m"
  std::string message;

  // "FILE:LINE:COL: key: message", leaving out the parts that are unknown.
  std::string ToString() const;
};

// Bad input: a scenario, option or file the user gave. Carries every problem found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  explicit InputError(Problem problem);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// A failure that is not the input's fault (disk full, library error).
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grove::core
