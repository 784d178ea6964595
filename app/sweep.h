// Sweeps: the cartesian product of a scenario's sweep: keys, one run folder per point named by
// the hash of its resolved scenario, run in parallel processes and resumable, summarised into
// summary.csv (one row per point: its parameters and every metric).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario.h"

namespace grove::app {

struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> params;  // sweep key → value (YAML text)
  std::string scenario_yaml;  // the point as a scenario file, without sweep:
  std::string id;             // 16 hex digits of the resolved scenario's hash: the folder's name
};

// The points of `file`'s sweep (first key slowest), each validated as a scenario; a scenario
// without sweep: is one point. Throws InputError naming the sweep key and value at fault.
std::vector<SweepPoint> ExpandSweep(const std::filesystem::path& file);

// Whether a point's folder holds a finished run (its metrics.json is written last).
bool PointDone(const std::filesystem::path& point_dir);

// summary.csv of the points under `sweep_dir`: point, status, the parameters, then every metric
// (dotted JSON keys) in first-seen order; a point without metrics has empty metric cells.
void WriteSweepSummary(const std::vector<SweepPoint>& points, const std::filesystem::path& sweep_dir);

struct SweepReport {
  int points = 0, already_done = 0, ran = 0, failed = 0;
  std::vector<std::string> failures;  // "id: why (see logs/id.log)"
};

// Runs every point not done yet as `program run POINT --out sweep_dir/ID`, at most `jobs` at a
// time, then writes summary.csv.
SweepReport RunSweep(const std::vector<SweepPoint>& points, const std::filesystem::path& sweep_dir, int jobs,
                     const std::string& program);

}  // namespace grove::app
