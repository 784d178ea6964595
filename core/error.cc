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
  return Printable(text);  // the line on the terminal is the line in the file
}

std::size_t Utf8SequenceAt(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  // The lead byte's length and the range its first continuation byte may take (RFC 3629).
  std::size_t length = 0;
  unsigned char lo = 0x80, hi = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf)
    length = 2;
  else if (lead == 0xe0)
    length = 3, lo = 0xa0;
  else if (lead >= 0xe1 && lead <= 0xef)
    length = 3, hi = lead == 0xed ? 0x9f : 0xbf;
  else if (lead == 0xf0)
    length = 4, lo = 0x90;
  else if (lead >= 0xf1 && lead <= 0xf3)
    length = 4;
  else if (lead == 0xf4)
    length = 4, hi = 0x8f;
  if (length == 0 || at + length > text.size()) return 0;
  if (byte(at + 1) < lo || byte(at + 1) > hi) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(at + i) < 0x80 || byte(at + i) > 0xbf) return 0;
  }
  return length;
}

std::string Printable(std::string_view text, bool keep_line_breaks) {
  static const char kHex[] = "0123456789abcdef";
  std::string shown;
  for (std::size_t i = 0; i < text.size();) {
    const auto u = static_cast<unsigned char>(text[i]);
    const std::size_t n = u >= 0x80 ? Utf8SequenceAt(text, i) : (u >= 0x20 && u != 0x7f) || (keep_line_breaks && u == '\n');
    if (n > 0) {
      shown.append(text.substr(i, n));
      i += n;
    } else {
      shown.append("\\x").push_back(kHex[u >> 4]);
      shown.push_back(kHex[u & 15]);
      ++i;
    }
  }
  return shown;
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(JoinProblems(problems)), problems_(std::move(problems)) {}

InputError::InputError(Problem problem) : InputError(std::vector<Problem>{std::move(problem)}) {}

}  // namespace grove::core
