// Sweeps: the cartesian product of a scenario's sweep: keys, one run folder per point named by
// the hash of its resolved scenario, run in parallel processes and resumable, summarised into
// summary.csv (one row per point: its parameters and every metric).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario.h"

namespace grove::app {

struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> params;  // sweep key → value (YAML text)
  std::string scenario_yaml;                                // the point as a scenario file, without sweep:
  std::string id;                                           // 16 hex digits of the resolved scenario's hash: the folder's name
  PipelineOptions pipeline;                                 // which stages it runs (PointDone)
  double memory_bytes = 0.0;                                // its estimated peak (app/memory_model.h)
};

// The points of `file`'s sweep (first key slowest), each validated as a scenario; a scenario
// without sweep: is one point. Throws InputError naming the sweep key and value at fault. Each
// point is held to `budget` as the one process that runs it.
std::vector<SweepPoint> ExpandSweep(const std::filesystem::path& file, const MemoryBudget& budget = MemoryBudget::Default());
// Same, from the scenario read from `text` (as `file` holds it): its points, at most kMaxSweepPoints.
inline constexpr size_t kMaxSweepPoints = 100000;
std::vector<SweepPoint> ExpandSweep(const Scenario& base, const std::string& text, const std::filesystem::path& file,
                                    const MemoryBudget& budget = MemoryBudget::Default());

// Whether a point's folder holds a finished run. A run folder is written under a staging name and
// renamed into place whole, metrics.json last: a killed run leaves no folder that looks done.
// Makes `sweep_dir` this sweep's folder, or refuses (InputError) one that holds something else: a
// sweep of another scenario (naming the first key that differs), of other sweep keys, or without
// a value it had (a sweep may grow; it never drops points), or a folder that holds no sweep.
// Records the sweep there (.inputs/base.yaml, .inputs/axes.yaml) for the next time.
void AdoptSweepFolder(const std::filesystem::path& sweep_dir, const Scenario& scenario, const std::vector<SweepPoint>& points);

// Done means: metrics.json as a run writes it, with a section from each stage that `pipeline`
// runs on the Recording there (StageSections).
bool PointDone(const std::filesystem::path& point_dir, const PipelineOptions& pipeline);

// summary.csv of the points under `sweep_dir`: point, status, the parameters, then every metric
// (dotted JSON keys) in first-seen order; a point without metrics has empty metric cells. A sweep
// with a `seed` axis also gets summary_by_seed.csv (SeedSummaryCsv).
void WriteSweepSummary(const std::vector<SweepPoint>& points, const std::filesystem::path& sweep_dir);

// Over a `seed` axis: one row per combination of the other parameters (first-seen order), with
// `seeds` (the finished points in it) and, per numeric metric, `<metric>.mean`, `<metric>.ci95`
// (the half-width of the 95 % Student-t interval of the mean; empty below 2 samples) and
// `<metric>.n`. `rows[i]` holds point i's metrics (empty when not done). Empty without the axis.
std::string SeedSummaryCsv(const std::vector<SweepPoint>& points, const std::vector<std::map<std::string, std::string>>& rows,
                           const std::vector<std::string>& metric_keys);

struct SweepReport {
  int points = 0, already_done = 0, ran = 0, failed = 0;
  int by_others = 0;                  // finished meanwhile by another runner on the same folder
  std::vector<std::string> failures;  // "id: why (see logs/id.log)"
};

// Runs every point not done yet as `program run sweep_dir/.inputs/ID.yaml --out sweep_dir/ID`
// (the per-point command, the same on a cluster), at most `jobs` at a time, then writes
// summary.csv unless `write_summary` is false. A point is run under its claim, an exclusive
// lock on sweep_dir/.claims/ID.lock that the point's process holds until it ends, however it
// ends: runners started on the same folder share the points, each point run by one of them, and
// a runner waits for the points another holds before it summarises.
SweepReport RunSweep(const std::vector<SweepPoint>& points, const std::filesystem::path& sweep_dir, int jobs,
                     const std::string& program, bool write_summary = true);

// The per-point command line: `program run INPUT --out POINT_DIR`.
std::vector<std::string> PointCommand(const std::string& program, const std::filesystem::path& sweep_dir, const std::string& id);

}  // namespace grove::app
