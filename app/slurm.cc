#include "app/slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/version.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

// `text` as one word of bash, single-quoted.
std::string ShellWord(const std::string& text) {
  std::string word = "'";
  for (char c : text) word += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return word + "'";
}

struct Captured {
  int exit_code = -1;
  std::string out;  // standard output and standard error together
};

// Runs argv[0] (looked up in PATH) and collects what it prints.
Captured RunCapturing(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw core::RuntimeError("cannot run " + argv[0] + ": no pipe");
  const pid_t pid = ::fork();
  if (pid < 0) throw core::RuntimeError("cannot run " + argv[0] + ": cannot fork");
  if (pid == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO), ::dup2(pipe_fds[1], STDERR_FILENO);
    ::close(pipe_fds[0]), ::close(pipe_fds[1]);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "%s: not found in PATH\n", argv[0].c_str());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  Captured c;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof(buffer))) != 0;) {
    if (n > 0) c.out.append(buffer, static_cast<size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

// sbatch --parsable prints "JOBID" or "JOBID;CLUSTER".
std::string Sbatch(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  const Captured c = RunCapturing(argv);
  std::string id = c.out.substr(0, c.out.find_first_of(";\n"));
  if (c.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw core::RuntimeError("sbatch " + args.back() + " failed (exit " + std::to_string(c.exit_code) + "): " + c.out);
  }
  return id;
}

}  // namespace

std::string SlurmOptionsProblem(const SlurmOptions& o) {
  if (!o.partition.empty() && !std::regex_match(o.partition, std::regex("[A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*"))) {
    return "--partition: '" + o.partition + "' is not a partition name (letters, digits, _ . -; several joined by ,)";
  }
  if (!std::regex_match(o.time, std::regex("[0-9]+(:[0-9]+){0,2}|[0-9]+-[0-9]+(:[0-9]+){0,2}"))) {
    return "--time: '" + o.time + "' is not a Slurm time (MINUTES, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS)";
  }
  if (o.array_max < 1 || o.array_max > 100000) return "--array-max: must be from 1 to 100000";
  if (o.max_running < 0 || o.max_running > 100000) return "--max-running: must be from 0 (no limit) to 100000";
  if (o.cpus_per_task < 1 || o.cpus_per_task > 256) return "--cpus-per-task: must be from 1 to 256";
  return "";
}

SlurmScripts WriteSlurmScripts(const std::vector<SweepPoint>& points, const std::string& sweep_name,
                               const fs::path& scenario_file, const fs::path& sweep_dir, const std::string& program,
                               const SlurmOptions& o) {
  SlurmScripts s;
  const fs::path dir = fs::absolute(sweep_dir).lexically_normal(), slurm = dir / "slurm";
  s.array = slurm / "array.sbatch", s.merge = slurm / "merge.sbatch", s.blocks = slurm / "blocks.txt";
  // #SBATCH lines are not shell words, and Slurm expands % in --output.
  if (dir.string().find_first_of(" \t\n%'\"") != std::string::npos) {
    throw core::InputError(
        core::Problem{dir.string(), 0, 0, "--out", "a sweep folder for Slurm must have no blanks, quotes or % in its path"});
  }
  std::vector<std::string> pending;
  for (const SweepPoint& p : points) {
    if (!PointDone(dir / p.id, p.pipeline) && std::find(pending.begin(), pending.end(), p.id) == pending.end()) {
      pending.push_back(p.id);
    }
  }
  s.pending = static_cast<int>(pending.size());
  if (pending.empty()) return s;
  s.block = (s.pending + o.array_max - 1) / o.array_max;
  s.tasks = (s.pending + s.block - 1) / s.block;
  // The inputs the tasks run, as the local runner writes them.
  for (const SweepPoint& p : points) core::WriteFileAtomic(dir / ".inputs" / (p.id + ".yaml"), p.scenario_yaml);
  fs::create_directories(dir / "logs");
  fs::create_directories(dir / ".claims");

  std::string blocks;
  for (int t = 0; t < s.tasks; ++t) {
    for (int i = t * s.block; i < std::min(s.pending, (t + 1) * s.block); ++i) {
      blocks += (i > t * s.block ? " " : "") + pending[static_cast<size_t>(i)];
    }
    blocks += "\n";
  }
  const std::string grove = ShellWord(program), scenario = ShellWord(fs::absolute(scenario_file).lexically_normal().string());
  const std::string out = ShellWord(dir.string()), logs = dir.string() + "/logs/";
  std::ostringstream array;
  array << "#!/bin/bash\n"
        << "# grove sweep " << sweep_name << ": " << s.pending << " points not done yet, in " << s.tasks
        << " array tasks of up to " << s.block << " (written by grove " << core::kVersion << ")\n"
        << "#SBATCH --job-name=grove-" << sweep_name << "\n"
        << "#SBATCH --array=0-" << s.tasks - 1 << (o.max_running > 0 ? "%" + std::to_string(o.max_running) : "") << "\n"
        << "#SBATCH --time=" << o.time << "\n"
        << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
        << (o.partition.empty() ? "" : "#SBATCH --partition=" + o.partition + "\n") << "#SBATCH --output=" << logs
        << "slurm-%A_%a.out\n"
        << "# Task K runs the points of line K of slurm/blocks.txt one after another, each as\n"
        << "#   grove run SWEEP/.inputs/ID.yaml --out SWEEP/ID\n"
        << "# under the point's claim, as 'grove sweep' does on one machine: a point done meanwhile is\n"
        << "# skipped, one that a killed task left unfinished is redone.\n"
        << "export LP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task << "}\n"
        << "exec " << grove << " sweep " << scenario << " --out " << out << " --array-task \"$SLURM_ARRAY_TASK_ID\" -j 1\n";
  std::ostringstream merge;
  merge << "#!/bin/bash\n"
        << "# grove sweep " << sweep_name << ": summary.csv of every point, once the array has ended\n"
        << "#SBATCH --job-name=grove-" << sweep_name << "-merge\n"
        << "#SBATCH --time=0:10:00\n"
        << "#SBATCH --cpus-per-task=1\n"
        << (o.partition.empty() ? "" : "#SBATCH --partition=" + o.partition + "\n") << "#SBATCH --output=" << logs
        << "slurm-merge-%j.out\n"
        << "exec " << grove << " sweep " << scenario << " --out " << out << " --merge\n";
  core::WriteFileAtomic(s.blocks, blocks);
  core::WriteFileAtomic(s.array, array.str());
  core::WriteFileAtomic(s.merge, merge.str());
  fs::permissions(s.array, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  fs::permissions(s.merge, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return s;
}

std::vector<SweepPoint> ArrayTaskPoints(const std::vector<SweepPoint>& points, const fs::path& sweep_dir, int task) {
  const fs::path blocks = sweep_dir / "slurm" / "blocks.txt";
  const std::string text = core::ReadFile(blocks);
  core::LineCursor lines(text);
  std::string_view line;
  while (lines.Next(&line) && lines.number() <= task) {
  }
  if (lines.number() != task + 1 || line.empty()) {
    throw core::InputError(core::Problem{blocks.string(), 0, 0, "", "has no line for array task " + std::to_string(task)});
  }
  std::vector<SweepPoint> block;
  std::istringstream ids{std::string(line)};
  for (std::string id; ids >> id;) {
    const auto it = std::find_if(points.begin(), points.end(), [&](const SweepPoint& p) { return p.id == id; });
    if (it == points.end()) {
      throw core::InputError(core::Problem{blocks.string(), task + 1, 0, "",
                                           "point " + id + " is not a point of the scenario (it changed since " +
                                               "the scripts were written: write them again with --slurm)"});
    }
    block.push_back(*it);
  }
  return block;
}

SlurmScripts WriteShardScripts(const std::string& name, const fs::path& scenario_file, const fs::path& out_dir, int shards,
                               const std::string& program, const SlurmOptions& o) {
  SlurmScripts s;
  const fs::path dir = fs::absolute(out_dir).lexically_normal(), slurm = dir / "slurm";
  s.array = slurm / "array.sbatch", s.merge = slurm / "merge.sbatch";
  if (dir.string().find_first_of(" \t\n%'\"") != std::string::npos) {
    throw core::InputError(
        core::Problem{dir.string(), 0, 0, "--out", "a folder for Slurm must have no blanks, quotes or % in its path"});
  }
  s.pending = s.tasks = shards, s.block = 1;
  fs::create_directories(dir / "logs");
  const std::string grove = ShellWord(program), scenario = ShellWord(fs::absolute(scenario_file).lexically_normal().string());
  const std::string logs = dir.string() + "/logs/";
  const std::string width = std::to_string(std::to_string(shards - 1).size());
  std::ostringstream array;
  array << "#!/bin/bash\n"
        << "# grove shard " << name << ": the drive in " << shards << " shards, one array task each (written by grove "
        << core::kVersion << ")\n"
        << "#SBATCH --job-name=grove-" << name << "\n"
        << "#SBATCH --array=0-" << shards - 1 << (o.max_running > 0 ? "%" + std::to_string(o.max_running) : "") << "\n"
        << "#SBATCH --time=" << o.time << "\n"
        << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
        << (o.partition.empty() ? "" : "#SBATCH --partition=" + o.partition + "\n") << "#SBATCH --output=" << logs
        << "slurm-%A_%a.out\n"
        << "# A shard done (its run folder in place) is not run again: a resubmission redoes the rest.\n"
        << "shard=" << ShellWord(dir.string()) << "/shard_$(printf %0" << width << "d \"$SLURM_ARRAY_TASK_ID\")\n"
        << "[[ -e $shard/shard.yaml ]] && { echo \"$shard is done\"; exit 0; }\n"
        << "export LP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task << "}\n"
        << "exec " << grove << " run " << scenario << " --shard \"$SLURM_ARRAY_TASK_ID\"/" << shards << " --out \"$shard\"\n";
  std::ostringstream merge;
  merge << "#!/bin/bash\n"
        << "# grove shard " << name << ": the " << shards << " shards joined into one run folder, block/\n"
        << "#SBATCH --job-name=grove-" << name << "-merge\n"
        << "#SBATCH --time=" << o.time << "\n"
        << "#SBATCH --cpus-per-task=1\n"
        << (o.partition.empty() ? "" : "#SBATCH --partition=" + o.partition + "\n") << "#SBATCH --output=" << logs
        << "slurm-merge-%j.out\n"
        << "exec " << grove << " merge " << ShellWord(dir.string()) << "/shard_* --out " << ShellWord((dir / "block").string())
        << "\n";
  core::WriteFileAtomic(s.array, array.str());
  core::WriteFileAtomic(s.merge, merge.str());
  fs::permissions(s.array, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  fs::permissions(s.merge, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return s;
}

SlurmJobs SubmitSlurm(const SlurmScripts& s) {
  SlurmJobs jobs;
  jobs.array_job = Sbatch({s.array.string()});
  jobs.merge_job = Sbatch({"--dependency=afterany:" + jobs.array_job, s.merge.string()});
  return jobs;
}

}  // namespace grove::app
