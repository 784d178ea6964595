// `grove shard FILE --shards N`: a vehicle's drive as a Slurm job array of N shards and a merge
// job (app/slurm.h), written and, with --submit, submitted.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/scenario.h"
#include "app/slurm.h"
#include "core/error.h"
#include "core/memory.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kShardHelp = R"(usage: grove shard FILE --shards N [--out DIR] [--submit] [--partition P] [--time T]
                   [--max-running N] [--cpus-per-task N] [--memory-budget SIZE]

Cuts a vehicle's drive (platform.type: vehicle, camera off) into N shards by alley
(docs/tasks.md, "A farm") and writes the Slurm jobs that run them: DIR/slurm/array.sbatch, whose
array task K runs
  grove run FILE --shard K/N --out DIR/shard_K
(skipped when that shard is done, so a resubmission redoes the rest), and merge.sbatch, after the
array, which runs
  grove merge DIR/shard_* --out DIR/block
into the run folder the unsharded `grove run FILE` makes, byte for byte. DIR defaults to
results/<name>/shards. Each shard's estimated peak memory (`grove validate --memory`) is the
whole grove's: a shard holds the grove, and the LADAR of its alleys.
  --submit          also submit them (sbatch; the merge job after the whole array)
  --partition P, --time T (of one task; default 1:00:00), --max-running N, --cpus-per-task N
                    as for `grove sweep --slurm`
)";

}  // namespace

int ShardCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("shard", args,
                     {{"--shards", "a number"},
                      {"--out", "a folder"},
                      {"--submit"},
                      {"--partition", "a partition"},
                      {"--time", "a time limit"},
                      {"--max-running", "a number"},
                      {"--cpus-per-task", "a number"},
                      {"--memory-budget", "a size"}});
  if (a.help()) {
    std::cout << kShardHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError("shard takes one FILE");
  if (!a.Has("--shards")) throw UsageError("shard needs --shards N");
  const int shards = a.Int("--shards", 2, 64, "a number of shards", 2);
  SlurmOptions so;
  so.partition = a.Value("--partition").value_or(so.partition);
  so.time = a.Value("--time").value_or(so.time);
  so.max_running = a.Int("--max-running", 0, 100000, "a number of tasks at once (0: no limit)", so.max_running);
  so.cpus_per_task = a.Int("--cpus-per-task", 1, 256, "a number of cores", so.cpus_per_task);
  if (const std::string problem = SlurmOptionsProblem(so); !problem.empty()) throw UsageError(problem);
  const fs::path file = a.positional()[0];
  const MemoryBudget budget = MemoryBudget::Given(a.Value("--memory-budget"));
  const Scenario scenario = LoadScenario(file, budget);
  if (const std::string problem = ShardProblem(scenario, shards); !problem.empty()) {
    throw UsageError("--shards " + std::to_string(shards) + ": " + problem);
  }
  const fs::path dir = a.OutPath("--out").value_or(fs::path("results") / scenario.name / "shards");
  const std::string program = fs::read_symlink("/proc/self/exe").string();
  const SlurmScripts s = WriteShardScripts(scenario.name, file, dir, shards, program, so);
  std::fprintf(stderr, "grove shard: %s: %d shards, each estimated at %s: %s and %s\n", scenario.name.c_str(), shards,
               core::FormatBytes(EstimateMemory(scenario).peak_bytes()).c_str(), s.array.string().c_str(),
               s.merge.string().c_str());
  if (a.Has("--submit")) {
    const SlurmJobs jobs = SubmitSlurm(s);
    std::fprintf(stderr, "grove shard: submitted array job %s and merge job %s (after the array)\n", jobs.array_job.c_str(),
                 jobs.merge_job.c_str());
  }
  std::cout << fs::absolute(dir).lexically_normal().string() << std::endl;
  return 0;
}

}  // namespace grove::app
