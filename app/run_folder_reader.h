// The one reader of run and sweep folders that `grove report`, `grove figures` and `grove merge`
// share: what it reads it checks whole, so that a damaged folder is refused with its place (file,
// line, key) and exit code 2 — never a crash, a signal or a Python traceback.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grove::app {

// summary.csv or summary_by_seed.csv of a sweep, as `grove sweep` writes it.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<int> lines;                      // each row's line in the file
};

// Reads a sweep's table; InputError FILE:LINE when it is not UTF-8 text, holds a control byte, is
// empty, has a row of another length than its header (ragged), or a NaN or infinity (a value not
// measured is an empty field). `summary`: the header must open with point,status.
SweepTable ReadSweepTable(const std::filesystem::path& file, bool summary);
SweepTable ParseSweepTable(const std::string& text, const std::string& file, bool summary);  // the same of its text

// Everything `grove figures` will read from `dir`, through the readers `grove report` uses,
// before Python starts: summary.csv and summary_by_seed.csv, or metrics.json (eval::FlattenMetrics)
// and the camera frames it draws (the first, middle and last, with their true depth and ids,
// decoded whole); and DIR/figures must be a folder or absent. InputError naming the file.
void CheckFiguresInputs(const std::filesystem::path& dir);

}  // namespace grove::app
