// What a scenario will allocate, estimated before any work from its options and its trees'
// layouts, stage by stage; and the budget `grove validate`, `run` and `sweep` hold it to.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/grove.h"

namespace grove::app {

struct Scenario;

// How much memory a run may take: --memory-budget, else $GROVE_MEMORY_BUDGET (which a sweep
// hands its points), else 80 % of the machine's (or the cgroup's) memory.
struct MemoryBudget {
  double bytes = 0.0;
  std::string source;  // how it was set, for messages: "80 % of this machine's 24.1 GB"

  static MemoryBudget Default();  // $GROVE_MEMORY_BUDGET, else 80 %
  // --memory-budget's value when given, else Default().
  static MemoryBudget Given(const std::optional<std::string>& option);
  // A size with a unit (k, M, G, T: powers of 1000, "B" optional, "i" for powers of 1024; at
  // least 1 MB) or a share of the machine's memory ("60%"). UsageError naming `what` otherwise.
  static MemoryBudget Parse(std::string_view text, const std::string& what = "--memory-budget");
};

// How long the platform records, s, the key that sets it, and the path's length.
struct Drive {
  double seconds = 0.0;
  std::string key;
  double length_m = 0.0;
};

// What a run makes, counted from its options: the basis of the memory, disk and time estimates.
struct RunCounts {
  bool vehicle = false, arm = false;
  Drive drive;
  double ladar_s = 0.0, per_scan = 0.0, beams = 0.0;
  std::string beams_key;  // what sets the beams' count
  double pixels = 0.0;
  double frames = 0.0;  // a vehicle's and the scan pass's exactly; an arm's at most about (twice its shots)
  std::string frames_key;
};
RunCounts CountRun(const Scenario& scenario);

// One thing held in memory, with the scenario key that drives its size.
struct MemoryPart {
  std::string what;  // "the grove's meshes (600 trees, 8.80M leaves)"
  std::string key;   // "grove.rows"
  double bytes = 0.0;
};

// What is held at once while one stage runs.
struct MemoryStage {
  std::string name;  // "the LADAR"
  std::vector<MemoryPart> parts;
  double bytes() const;
};

struct MemoryEstimate {
  std::vector<MemoryStage> stages;   // in the order they run
  const MemoryStage& peak() const;   // the stage that holds the most
  const MemoryPart& driver() const;  // the peak stage's largest part
  double peak_bytes() const { return peak().bytes(); }
  // "4.1 GB at the LADAR: the grove's meshes 2.0 GB, Embree's copy and tree 1.6 GB, …"
  std::string Describe() const;
};

// The estimate for `scenario` over a grove of `grove`'s size (scenes::EstimateGroveSize).
MemoryEstimate EstimateMemory(const Scenario& scenario, const scenes::GroveSize& grove);
// The same, the grove's size from up to `sample_trees` trees' layouts: well under a second for
// any grove the options allow.
MemoryEstimate EstimateMemory(const Scenario& scenario, int sample_trees = 32);

// InputError at the driving part's key when the estimate's peak is over the budget (unlocated:
// CheckRunnable places it in the file).
void CheckMemoryBudget(const MemoryEstimate& estimate, const MemoryBudget& budget);

// What a run will write, file family by family (at their largest: PNGs and CSVs as if they did
// not compress), and about how long it will take at the development machine's rates, from the
// same counts as the memory. A real log's own size is not counted.
struct DiskEstimate {
  std::vector<MemoryPart> parts;
  double seconds = 0.0;
  double bytes() const;
  const MemoryPart& driver() const;
  std::string Describe() const;  // "2.35 GB: the LADAR's 12.70M beams 2.35 GB, …"
  std::string Duration() const;  // "3 min", "2.5 h", "1.2e+05 days"
};
DiskEstimate EstimateDisk(const Scenario& scenario, const scenes::GroveSize& grove);
DiskEstimate EstimateDisk(const Scenario& scenario, int sample_trees = 32);

// How much a run may write: --disk-budget (a size, as --memory-budget's but no share), else the
// space free on the file system of the output folder's nearest existing parent.
struct DiskBudget {
  double bytes = 0.0;
  std::string source;  // "the space free at /work/results"
  static DiskBudget For(const std::filesystem::path& out, const std::optional<std::string>& option);
};

// InputError at the driving part's key when the estimate is over the budget.
void CheckDiskBudget(const DiskEstimate& estimate, const DiskBudget& budget);

}  // namespace grove::app
