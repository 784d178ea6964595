// `grove sweep`: every point of a scenario's sweep, here or as a Slurm job array, into summary.csv.
#include "app/cli.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/scenario.h"
#include "app/slurm.h"
#include "app/sweep.h"
#include "core/error.h"
#include "core/memory.h"
#include "core/file_io.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSweepHelp = R"(usage: grove sweep FILE [-j N] [--out DIR] [--memory-budget SIZE]
       grove sweep FILE --slurm [--submit] [--partition P] [--time T] [--array-max N]
                        [--max-running N] [--cpus-per-task N] [--out DIR]

Runs the cartesian product of the scenario's sweep: section (dotted keys to lists of values),
each point as 'grove run' would, in up to N parallel processes (default: the number of cores).
The sweep folder (default results/<name>/sweep) holds
  <id>/          one run folder per point, named by the hash of its resolved scenario
  summary.csv    point, status, the swept parameters and every metric, one row per point
  logs/<id>.log  each point's output
A point counts as done when its metrics.json exists; running the sweep again skips those and
redoes the rest, so an interrupted (even kill -9'd) sweep resumes where it stopped. Each point
runs under a claim (a lock in .claims/ held by the point's process): runners started on the
same folder share its points, and each waits for the others' before it writes summary.csv.
Exit 1 if a point failed. Every point's estimated peak memory must fit the budget (as for
`grove run`; --memory-budget is handed to the points); fewer than N processes run at once
when N of the largest point would not fit.

On a Slurm cluster (the sweep folder on a file system the nodes share):
  --slurm           write slurm/array.sbatch, merge.sbatch and blocks.txt for the points not
                    done yet: array task K runs line K of blocks.txt with the same per-point
                    command and claims, one point at a time; merge.sbatch writes summary.csv
  --submit          also submit them (sbatch; the merge job after the whole array)
  --partition P     the partition (default: the cluster's default)
  --time T          the limit of one array task (default 1:00:00)
  --array-max N     at most N array tasks (default 1000): points are grouped into blocks
  --max-running N   at most N array tasks at once (sbatch --array=...%N)
  --cpus-per-task N cores per task for the renderer (default 1)
What the scripts run: --array-task K (one task's block, no summary) and --merge (the summary
alone; exit 1 if a point is missing).
)";

}  // namespace

int SweepCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("sweep", args,
                     {{"--out", "a folder"},
                      {"--jobs", "a number", "-j"},
                      {"--slurm"},
                      {"--submit"},
                      {"--partition", "a partition"},
                      {"--time", "a time limit"},
                      {"--array-max", "a number"},
                      {"--max-running", "a number"},
                      {"--cpus-per-task", "a number"},
                      {"--array-task", "a number"},
                      {"--merge"},
                      {"--memory-budget", "a size"}});
  if (a.help()) {
    std::cout << kSweepHelp;
    return 0;
  }
  if (a.positional().size() > 1) throw UsageError("sweep takes one FILE");
  if (a.positional().empty()) throw UsageError("sweep takes a FILE");
  const std::string file = a.positional()[0];
  const std::optional<fs::path> out = a.OutPath("--out");
  const int jobs =
      a.Int("--jobs", 1, 256, "a number of processes", static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const bool slurm = a.Has("--slurm"), submit = a.Has("--submit"), merge = a.Has("--merge");
  std::optional<int> array_task;
  if (a.Has("--array-task")) array_task = a.Int("--array-task", 0, 99999, "the array task's index ($SLURM_ARRAY_TASK_ID)", 0);
  SlurmOptions so;
  so.partition = a.Value("--partition").value_or(so.partition);
  so.time = a.Value("--time").value_or(so.time);
  so.array_max = a.Int("--array-max", 1, 100000, "a number of array tasks", so.array_max);
  so.max_running = a.Int("--max-running", 0, 100000, "a number of tasks at once (0: no limit)", so.max_running);
  so.cpus_per_task = a.Int("--cpus-per-task", 1, 256, "a number of cores", so.cpus_per_task);
  if (submit && !slurm) throw UsageError("--submit goes with --slurm");
  if (!slurm && (!so.partition.empty() || so.time != SlurmOptions().time || so.array_max != SlurmOptions().array_max ||
                 so.max_running != 0 || so.cpus_per_task != 1)) {
    throw UsageError("--partition, --time, --array-max, --max-running and --cpus-per-task go with --slurm");
  }
  if (static_cast<int>(slurm) + static_cast<int>(array_task.has_value()) + static_cast<int>(merge) > 1) {
    throw UsageError("--slurm, --array-task and --merge exclude each other");
  }
  if (const std::string problem = SlurmOptionsProblem(so); !problem.empty()) throw UsageError(problem);
  const auto start = std::chrono::steady_clock::now();
  const MemoryBudget budget = MemoryBudget::Given(a.Value("--memory-budget"));
  // The points' processes inherit the budget.
  if (const auto given = a.Value("--memory-budget")) ::setenv("GROVE_MEMORY_BUDGET", given->c_str(), 1);
  const std::vector<SweepPoint> points = ExpandSweep(file, budget);
  const Scenario scenario = LoadScenario(file, budget);
  const fs::path dir = out ? fs::path(*out) : fs::path("results") / scenario.name / "sweep";
  const std::string program = fs::read_symlink("/proc/self/exe").string();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  AdoptSweepFolder(dir, scenario, points);

  if (slurm) {
    const SlurmScripts s = WriteSlurmScripts(points, scenario.name, file, dir, program, so);
    if (s.pending == 0) {
      WriteSweepSummary(points, dir);
      std::fprintf(stderr, "grove sweep: %s: all %zu points are done; nothing to submit\n", scenario.name.c_str(), points.size());
      std::cout << (dir / "summary.csv").string() << std::endl;
      return 0;
    }
    std::fprintf(stderr, "grove sweep: %s: %d of %zu points not done: %d array task%s of up to %d point%s\n",
                 scenario.name.c_str(), s.pending, points.size(), s.tasks, s.tasks == 1 ? "" : "s", s.block,
                 s.block == 1 ? "" : "s");
    if (!submit) {
      std::cout << s.array.string() << "\n" << s.merge.string() << std::endl;
      return 0;
    }
    const SlurmJobs jobs = SubmitSlurm(s);
    std::fprintf(stderr, "grove sweep: submitted array job %s and merge job %s (after the array)\n", jobs.array_job.c_str(),
                 jobs.merge_job.c_str());
    std::cout << (dir / "summary.csv").string() << std::endl;
    return 0;
  }
  if (merge) {
    WriteSweepSummary(points, dir);
    int missing = 0;
    for (const SweepPoint& p : points) missing += PointDone(dir / p.id, p.pipeline) ? 0 : 1;
    std::fprintf(stderr, "grove sweep: %s: summary of %zu points, %d missing\n", scenario.name.c_str(), points.size(), missing);
    std::cout << (dir / "summary.csv").string() << std::endl;
    return missing > 0 ? 1 : 0;
  }
  const std::vector<SweepPoint> mine = array_task ? ArrayTaskPoints(points, dir, *array_task) : points;
  // As many processes at once as the budget holds of the largest point.
  double largest = 0.0;
  for (const SweepPoint& p : mine) largest = std::max(largest, p.memory_bytes);
  int processes = jobs;
  if (largest > 0.0 && processes * largest > budget.bytes) {
    processes = std::max(1, static_cast<int>(budget.bytes / largest));
    std::fprintf(stderr, "grove sweep: %d processes at once, not %d: the largest point needs an estimated %s of the %s budget\n",
                 processes, jobs, core::FormatBytes(largest).c_str(), core::FormatBytes(budget.bytes).c_str());
  }
  const SweepReport r = RunSweep(mine, dir, processes, program, /*write_summary=*/!array_task);
  for (const std::string& f : r.failures) std::fprintf(stderr, "grove sweep: point %s\n", f.c_str());
  const std::string what = array_task ? scenario.name + " array task " + std::to_string(*array_task) : scenario.name;
  const std::string others = r.by_others > 0 ? ", " + std::to_string(r.by_others) + " by another runner" : "";
  std::fprintf(stderr, "grove sweep: %s: %d points: %d already done, %d run%s, %d failed; %d at a time; %.2f s\n", what.c_str(),
               r.points, r.already_done, r.ran, others.c_str(), r.failed, processes, seconds());
  if (!array_task) std::cout << (dir / "summary.csv").string() << std::endl;
  return r.failed > 0 ? 1 : 0;
}

}  // namespace grove::app
