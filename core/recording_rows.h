// The Recording's CSV readers' one loop: the rows after a header line. Internal to core/.
#pragma once

#include <string>
#include <string_view>

#include "core/error.h"
#include "core/file_io.h"

namespace grove::core {

// Each non-blank line after the header, with its line number, handed to `row`; InputError naming
// line 1 of `file` when the text does not start with `header`.
template <typename Row>
void ForEachCsvRow(const std::string& text, const std::string& file, std::string_view header, Row&& row) {
  LineCursor lines(text);
  std::string_view line;
  if (!lines.Next(&line) || line.substr(0, header.size()) != header) {
    throw InputError(Problem{file, 1, 1, "", "expected the header " + std::string(header)});
  }
  while (lines.Next(&line)) {
    if (!line.empty()) row(std::string(line), lines.number());
  }
}

}  // namespace grove::core
