#include "core/csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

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
  return ParseCsv(ReadFile(file), file.string());
}

CsvTable ParseCsv(const std::string& raw, const std::string& file) {
  const std::string text = PlainLines(raw);  // a BOM dropped, CR line breaks made LF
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
          Problem{file, lines.number(), 0, "",
                  std::to_string(row.size()) + " fields where the header has " + std::to_string(table.header.size())});
    }
    row.resize(table.header.size());
    table.rows.push_back(std::move(row));
    table.lines.push_back(lines.number());
  }
  if (table.header.empty()) throw InputError(Problem{file, 0, 0, "", "empty: no header line"});
  return table;
}

std::string CsvTrimmed(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t"), last = text.find_last_not_of(" \t");
  return std::string(first == std::string_view::npos ? std::string_view() : text.substr(first, last - first + 1));
}

std::string CsvName(std::string_view text) {
  std::string name = CsvTrimmed(text);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

void RefuseRepeatedColumns(const CsvTable& table, const std::string& file) {
  for (size_t i = 0; i < table.header.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (!table.header[i].empty() && table.header[i] == table.header[j])
        throw InputError(Problem{file, 1, 0, "", "the header names '" + table.header[i] + "' twice"});
    }
  }
}

double CsvNumber(const CsvTable& table, size_t row, size_t column, const std::string& file) {
  const std::string cell = CsvTrimmed(table.rows[row][column]);
  // Decimal only: strtod would also take hex (0x10), and stop at a NUL.
  const bool decimal = !cell.empty() && cell.find_first_not_of("0123456789+-.eE") == std::string::npos;
  char* end = nullptr;
  const double v = decimal ? std::strtod(cell.c_str(), &end) : 0.0;
  if (!decimal || *end != '\0' || !std::isfinite(v)) {
    const std::string& given = table.rows[row][column];
    throw InputError(
        Problem{file, table.lines[row], 0, table.header[column],
                "needs a finite number, got '" + Printable(given.substr(0, 40)) + (given.size() > 40 ? "…" : "") + "'"});
  }
  return v;
}

}  // namespace grove::core
