// `grove validate FILE`: the scenario (and every point of its sweep) checked, nothing run.
#include "app/cli.h"

#include <filesystem>
#include <iostream>
#include <optional>

#include "app/scenario.h"
#include "app/sweep.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/memory.h"

namespace grove::app {
namespace {

constexpr const char* kValidateHelp =
    R"(usage: grove validate FILE [--out DIR] [--memory-budget SIZE] [--disk-budget SIZE] [--memory]

Checks a scenario file as `grove run` does before any work: the file (a regular file of at most
1 MiB, UTF-8 YAML with each key once), its keys (unknown ones get a "did you mean"), types and
ranges, the real log's files, and each tree's layout (leaves per tree); with a sweep: every point,
and no two values that make one point. Prints nothing and exits 0 when it is valid; prints every
problem as FILE:LINE:COL: key.path: message and exits 2 otherwise. --out DIR checks, as
`grove run --out DIR` would, that a new run folder can be made there.

The memory check: what the run will hold at its peak is estimated from the options and a sample
of the trees' layouts (docs/tasks.md, "A farm"); over the budget (--memory-budget 8G, 512M or 60%; else
$GROVE_MEMORY_BUDGET; else 80 % of this machine's memory) it is refused at the key that drives it.
The disk check: what the run will write (frames, beams, the grove's truth, at their largest) must
fit the space free where its folder will be made (--out's, else results/'s file system), or
--disk-budget SIZE (50G, 2T). --memory prints both estimates, stage by stage and file by file, and
the run's time at the development machine's rates, when the scenario is valid.
)";

}  // namespace

int ValidateCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("validate", args,
                     {{"--out", "a folder"}, {"--memory-budget", "a size"}, {"--disk-budget", "a size"}, {"--memory"}});
  if (a.help()) {
    std::cout << kValidateHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError("validate takes exactly one FILE");
  const std::string& file = a.positional()[0];
  const MemoryBudget budget = MemoryBudget::Given(a.Value("--memory-budget"));
  const std::optional<std::filesystem::path> out = a.OutPath("--out");
  if (out) core::CheckNewRunFolder(*out);
  const DiskBudget disk = DiskBudget::For(out.value_or("results"), a.Value("--disk-budget"));
  const Scenario scenario = LoadScenario(file, budget, &disk);
  if (!scenario.sweep.empty()) ExpandSweep(file, budget);  // every point a valid scenario
  if (a.Has("--memory")) {
    const MemoryEstimate e = EstimateMemory(scenario);
    std::cout << "estimated peak: " << e.Describe() << "\nbudget: " << core::FormatBytes(budget.bytes) << " (" << budget.source
              << ")\n";
    const auto part = [](const MemoryPart& p) {
      return p.what + ": " + core::FormatBytes(p.bytes) + (p.key.empty() ? "" : " (" + p.key + ")");
    };
    for (const MemoryStage& stage : e.stages) {
      std::cout << "  " << stage.name << ": " << core::FormatBytes(stage.bytes()) << "\n";
      for (const MemoryPart& p : stage.parts) std::cout << "    " << part(p) << "\n";
    }
    const DiskEstimate d = EstimateDisk(scenario);
    std::cout << "estimated writes: " << core::FormatBytes(d.bytes()) << "\ndisk budget: " << core::FormatBytes(disk.bytes)
              << " (" << disk.source << ")\n";
    for (const MemoryPart& p : d.parts) std::cout << "    " << part(p) << "\n";
    std::cout << "estimated time: about " << d.Duration() << " (at the development machine's rates, 2 cores)\n";
  }
  return 0;
}

}  // namespace grove::app
