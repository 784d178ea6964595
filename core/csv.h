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

}  // namespace grove::core
