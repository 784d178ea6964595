// Errors: bad input (exit 2) with its location, and run-time failures (exit 1).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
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

// `text` as it may go to a terminal: control bytes (but line breaks where `keep_line_breaks`) and
// bytes that are not UTF-8 shown as \xNN, so that what is shown is what the input holds.
std::string Printable(std::string_view text, bool keep_line_breaks = false);

// The length of the UTF-8 sequence that starts text[at] (1 for ASCII), or 0 where none does
// (a stray continuation byte, an overlong form, a surrogate, past U+10FFFF, cut short).
std::size_t Utf8SequenceAt(std::string_view text, std::size_t at);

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
