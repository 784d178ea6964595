// A sweep as a Slurm job array: sbatch scripts whose array tasks each run a block of the points
// not done yet with the local runner's per-point command and claims, and a merge job, started
// after the array, that writes summary.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/sweep.h"

namespace grove::app {

struct SlurmOptions {
  std::string partition;         // empty: the cluster's default partition
  std::string time = "1:00:00";  // wall-clock limit of one array task (one block of points)
  int array_max = 1000;          // at most this many array tasks: points are grouped into blocks
  int max_running = 0;           // at most this many tasks at once (sbatch --array=…%N); 0: no limit
  int cpus_per_task = 1;         // the renderer's threads in each task
};

// What is wrong with the options for sbatch ("--time: …"), or "" when nothing is.
std::string SlurmOptionsProblem(const SlurmOptions& options);

struct SlurmScripts {
  std::filesystem::path array, merge, blocks;  // under sweep_dir/slurm/
  int pending = 0;                             // points not done yet, in the array
  int tasks = 0, block = 0;                    // array tasks, points per task (the last may have fewer)
};

// Writes sweep_dir/slurm/blocks.txt (line K: the ids of array task K), array.sbatch and
// merge.sbatch for the points of `scenario_file` not done yet; with none pending, writes nothing
// and returns pending = 0. `program` is the grove binary the tasks run.
SlurmScripts WriteSlurmScripts(const std::vector<SweepPoint>& points, const std::string& sweep_name,
                               const std::filesystem::path& scenario_file, const std::filesystem::path& sweep_dir,
                               const std::string& program, const SlurmOptions& options);

// The points of array task `task`: line `task` of sweep_dir/slurm/blocks.txt, each looked up in
// `points`. Throws InputError when the line is missing or names a point `points` lacks (the
// scenario changed since the scripts were written).
std::vector<SweepPoint> ArrayTaskPoints(const std::vector<SweepPoint>& points, const std::filesystem::path& sweep_dir, int task);

// A vehicle's drive (`scenario_file`) as a Slurm job array of `shards` tasks, task K running
// `grove run FILE --shard K/N --out DIR/shard_K` (skipped when that shard is done), and a merge
// job after it, `grove merge DIR/shard_* --out DIR/block`: DIR/slurm/array.sbatch and
// merge.sbatch (`blocks` left empty).
SlurmScripts WriteShardScripts(const std::string& name, const std::filesystem::path& scenario_file,
                               const std::filesystem::path& dir, int shards, const std::string& program,
                               const SlurmOptions& options);

struct SlurmJobs {
  std::string array_job, merge_job;
};

// sbatch --parsable ARRAY, then sbatch --parsable --dependency=afterany:<array> MERGE. Throws
// RuntimeError with sbatch's own message when it refuses.
SlurmJobs SubmitSlurm(const SlurmScripts& scripts);

}  // namespace grove::app
