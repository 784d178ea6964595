#include "core/csv.h"

#include <algorithm>

#include "core/error.h"
#include "core/file_io.h"

namespace grove::core {

std::vector<std::string> CsvFields(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"', ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::optional<size_t> CsvTable::Column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<size_t>(it - header.begin());
}

CsvTable ReadCsv(const std::filesystem::path& file) {
  const std::string text = ReadFile(file);
  CsvTable table;
  LineCursor lines(text);
  std::string_view line;
  while (lines.Next(&line)) {
    if (lines.number() == 1) {
      table.header = CsvFields(line);
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> row = CsvFields(line);
    if (row.size() > table.header.size()) {
      throw InputError(
          Problem{file.string(), lines.number(), 0, "",
                  std::to_string(row.size()) + " fields where the header has " + std::to_string(table.header.size())});
    }
    row.resize(table.header.size());
    table.rows.push_back(std::move(row));
    table.lines.push_back(lines.number());
  }
  if (table.header.empty()) throw InputError(Problem{file.string(), 0, 0, "", "empty: no header line"});
  return table;
}

}  // namespace grove::core
