#include "app/run_folder_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string_view>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"
#include "core/recording.h"
#include "eval/metrics_json.h"

namespace grove::app {
namespace fs = std::filesystem;

namespace {

core::InputError At(const std::string& file, int line, const std::string& why) {
  return core::InputError(core::Problem{file, line, 0, "", why});
}

// Whether a field spells a NaN or an infinity, as C, Python and pandas would read it.
bool NotFinite(std::string field) {
  for (char& c : field) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!field.empty() && (field[0] == '+' || field[0] == '-')) field.erase(0, 1);
  return field == "nan" || field == "inf" || field == "infinity";
}

}  // namespace

SweepTable ReadSweepTable(const fs::path& file, bool summary) {
  return ParseSweepTable(core::ReadFile(file, core::kMaxLogBytes), file.string(), summary);
}

SweepTable ParseSweepTable(const std::string& text, const std::string& file, bool summary) {
  // Text first: a binary file is refused at its first bad byte, not read as odd fields.
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u == '\n') ++line;
    const bool end_of_line = u == '\r' && (i + 1 == text.size() || text[i + 1] == '\n');
    if ((u < 0x20 && u != '\n' && !end_of_line) || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "0x%02x", u);
      throw At(file, line, std::string("a control byte (") + hex + "): not a table 'grove sweep' writes");
    }
    if (u >= 0x80) {
      const size_t n = core::Utf8SequenceAt(text, i);
      if (n == 0) throw At(file, line, "bytes that are not UTF-8: not a table 'grove sweep' writes");
      i += n - 1;
    }
  }
  SweepTable t;
  core::LineCursor lines(text);
  std::string_view row;
  while (lines.Next(&row)) {
    if (row.empty()) continue;
    std::vector<std::string> fields = core::CsvFields(row);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw At(file, lines.number(),
               "has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(t.header.size()));
    }
    for (size_t c = 0; c < fields.size(); ++c) {
      if (NotFinite(fields[c])) {
        throw core::InputError(core::Problem{file, lines.number(), 0, t.header[c],
                                             "'" + fields[c] + "' is not a measurement (one not measured is an empty field)"});
      }
    }
    t.rows.push_back(std::move(fields));
    t.lines.push_back(lines.number());
  }
  if (t.header.empty()) throw At(file, 0, "empty: no header line");
  if (summary && (t.header.size() < 2 || t.header[0] != "point" || t.header[1] != "status")) {
    throw At(file, 1, "not a summary.csv of 'grove sweep' (point,status,…)");
  }
  return t;
}

void CheckFiguresInputs(const fs::path& dir) {
  std::error_code ec;
  const fs::path figures = dir / "figures";
  if (fs::exists(fs::symlink_status(figures, ec)) && !fs::is_directory(figures, ec)) {
    throw At(figures.string(), 0, "is not a folder: the figures go into a folder of that name; move it away");
  }
  if (fs::exists(dir / "summary.csv")) {
    ReadSweepTable(dir / "summary.csv", /*summary=*/true);
    if (fs::exists(dir / "summary_by_seed.csv")) ReadSweepTable(dir / "summary_by_seed.csv", /*summary=*/false);
    return;
  }
  const fs::path metrics = core::PathOf(dir, core::files::kMetrics);
  if (fs::exists(metrics)) eval::FlattenMetrics(core::ReadFile(metrics, core::kMaxLogBytes), metrics.string());
  // The frames the figure of what the camera saw draws: the first, middle and last PNG by name.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "camera", ec)) {
    const std::string name = e.path().filename().string();
    const bool numbered =
        name.size() == 10 && std::all_of(name.begin(), name.begin() + 6, [](char c) { return c >= '0' && c <= '9'; });
    if (numbered && name.substr(6) == ".png") names.push_back(name);  // as the script picks them
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) return;
  for (const std::string& name : {names.front(), names[names.size() / 2], names.back()}) {
    for (const fs::path& png : {dir / "camera" / name, dir / "truth/depth" / name, dir / "truth/ids" / name}) {
      if (png.parent_path() == dir / "camera" || fs::exists(png)) core::ReadPng(png);
    }
  }
}

}  // namespace grove::app
