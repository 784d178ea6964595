// Comma-separated tables as the project writes them (RFC 4180 quoting, a header line first).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grove::core {

// The fields of one line; "a ""b""" is a quoted field holding a "b".
std::vector<std::string> CsvFields(std::string_view line);

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header (short rows padded)
  std::vector<int> lines;                      // each row's line in the file

  // The column's index, or nullopt.
  std::optional<size_t> Column(const std::string& name) const;
};

// Reads a CSV file; throws InputError naming the file (missing, empty, or a row longer than
// its header, with the line).
CsvTable ReadCsv(const std::filesystem::path& file);
// The same of a file's text, `file` naming it in errors.
CsvTable ParseCsv(const std::string& text, const std::string& file);

// A field without the spaces round it.
std::string CsvTrimmed(std::string_view text);
// A header name as readers made elsewhere match it: trimmed, lower case.
std::string CsvName(std::string_view text);

// InputError naming the file's first line when two columns of the header share a name.
void RefuseRepeatedColumns(const CsvTable& table, const std::string& file);

// Row `row`'s cell of column `column` as a finite number (spaces round it allowed); InputError
// naming the file, the row's line and the column's name when it is not one.
double CsvNumber(const CsvTable& table, size_t row, size_t column, const std::string& file);

}  // namespace grove::core
