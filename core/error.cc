#include "core/error.h"

namespace grove::core {
namespace {

std::string JoinProblems(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) {
    if (!text.empty()) text += '\n';
    text += p.ToString();
  }
  return text;
}

}  // namespace

std::string Problem::ToString() const {
  std::string text = file;
  if (line > 0) {
    text.append(":").append(std::to_string(line));
    if (column > 0) text.append(":").append(std::to_string(column));
  }
  if (!text.empty()) text.append(": ");
  if (!key.empty()) text.append(key).append(": ");
  text.append(message);
  // Control bytes of the input (a stray NUL, an escape) shown as \xNN, so that the line on the
  // terminal is the line in the file.
  std::string shown;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      shown.push_back(c);
    } else {
      static const char kHex[] = "0123456789abcdef";
      shown.append("\\x").push_back(kHex[u >> 4]);
      shown.push_back(kHex[u & 15]);
    }
  }
  return shown;
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(JoinProblems(problems)), problems_(std::move(problems)) {}

InputError::InputError(Problem problem) : InputError(std::vector<Problem>{std::move(problem)}) {}

}  // namespace grove::core
