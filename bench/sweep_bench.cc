// Sweep throughput with 1 and 2 processes, each rendering on one thread (LP_NUM_THREADS=1), of
// tests/data/sweep/tiny_sweep.yaml widened to twelve points: the scaling against the 1-process
// run measured in the same run (target: each added core adds at least 0.9 of the first one's
// throughput); and the Slurm overhead per point on a one-node cluster on localhost
// (tests/slurm/local_cluster.sh; needs root and Debian's Slurm packages) against the local runner
// with as many processes as the node has cores, measured in the same run.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;

constexpr int kPoints = 12;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("grove-sweep-bench-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

int Shell(const std::string& command) {
  return std::system(command.c_str());
}

// The tiny sweep with twelve pixel-noise values instead of six.
const std::string& Scenario() {
  static const std::string file = [] {
    const fs::path f = Scratch("scenario") / "bench_sweep.yaml";
    fs::create_directories(f.parent_path());
    Shell("sed 's/pixel_noise_px: \\[.*\\]/pixel_noise_px: [0, 0.25, 0.5, 0.75, 1, 1.5, 2, 3, 4, 5, 6, 8]/' '" GROVE_SOURCE_DIR
          "/tests/data/sweep/tiny_sweep.yaml' >'" +
          f.string() + "'");
    return f.string();
  }();
  return file;
}

// The seconds each point's 'grove run' took by its own count (its summary line ends "; S s").
double PointSeconds(const fs::path& sweep) {
  double total = 0.0;
  for (const auto& entry : fs::directory_iterator(sweep / "logs")) {
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      const size_t at = line.rfind("; ");
      if (line.rfind("grove run: ", 0) == 0 && at != std::string::npos) total += std::atof(line.c_str() + at + 2);
    }
  }
  return total;
}

struct LocalTimes {
  double elapsed_s = -1.0, points_s = 0.0;  // the sweep's wall time; its points' times added up
};

// One whole local sweep into a fresh folder.
LocalTimes LocalSweep(int jobs) {
  const fs::path out = Scratch("local-j" + std::to_string(jobs));
  const auto start = std::chrono::steady_clock::now();
  const int code = Shell("LP_NUM_THREADS=1 '" GROVE_BINARY "' sweep '" + Scenario() + "' -j " + std::to_string(jobs) +
                         " --out '" + out.string() + "' >/dev/null 2>&1");
  LocalTimes t;
  if (code == 0) {
    t.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    t.points_s = PointSeconds(out);
  }
  fs::remove_all(out);
  return t;
}

LocalTimes& OneProcess() {
  static LocalTimes t;
  return t;
}

void BM_SweepLocal(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  LocalTimes t;
  for (auto _ : state) {
    t = LocalSweep(jobs);
    if (t.elapsed_s < 0) {
      state.SkipWithError("grove sweep failed");
      return;
    }
    state.SetIterationTime(t.elapsed_s);
  }
  if (jobs == 1) OneProcess() = t;
  state.counters["points_per_s"] = kPoints / t.elapsed_s;
  // How busy the runner kept its processes: 1.0 when none ever waited for a point.
  state.counters["busy"] = t.points_s / (jobs * t.elapsed_s);
  if (jobs > 1 && OneProcess().elapsed_s > 0) {
    const double speedup = OneProcess().elapsed_s / t.elapsed_s;
    state.counters["speedup_vs_1"] = speedup;
    state.counters["per_added_core"] = (speedup - 1.0) / (jobs - 1);  // 1.0: perfect scaling
    state.counters["efficiency"] = speedup / jobs;                    // the usual parallel efficiency
    // What running side by side costs each point (memory, caches), the runner aside.
    state.counters["point_slowdown"] = t.points_s / OneProcess().points_s;
  }
}
BENCHMARK(BM_SweepLocal)->Arg(1)->Arg(2)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

void BM_SweepSlurm(benchmark::State& state) {
  if (::geteuid() != 0 || !fs::exists("/usr/sbin/slurmctld") || !fs::exists("/usr/sbin/munged")) {
    state.SkipWithError("needs root and Debian's slurmctld, slurmd, slurm-client, munge");
    return;
  }
  const fs::path cluster = Scratch("cluster"), out = Scratch("slurm");
  const std::string helper = "source '" GROVE_SOURCE_DIR "/tests/slurm/local_cluster.sh'; ";
  const std::string conf = "SLURM_CONF='" + (cluster / "slurm.conf").string() + "' ";
  if (Shell("bash -c \"" + helper + "cluster_start '" + cluster.string() + "'\" >/dev/null") != 0) {
    state.SkipWithError("the local cluster did not start");
    return;
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double slurm_s = 0.0, local_s = 0.0;
  for (auto _ : state) {
    local_s = LocalSweep(cores).elapsed_s;
    fs::remove_all(out);
    const auto start = std::chrono::steady_clock::now();
    // One array task per point; done when the merge job has left the queue.
    Shell(conf + "'" GROVE_BINARY "' sweep '" + Scenario() + "' --slurm --submit --out '" + out.string() + "' >/dev/null 2>&1");
    while (Shell(conf + "squeue -h -o %i 2>/dev/null | grep -q .") == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    slurm_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(slurm_s);
    if (!fs::exists(out / "summary.csv")) state.SkipWithError("the Slurm sweep wrote no summary.csv");
  }
  Shell("bash -c \"" + helper + "cluster_stop '" + cluster.string() + "'\"");
  fs::remove_all(cluster.parent_path());
  state.counters["local_s"] = local_s;
  state.counters["slurm_s"] = slurm_s;
  state.counters["overhead_s_per_point"] = (slurm_s - local_s) / kPoints;
  state.counters["slurm_vs_local"] = slurm_s / local_s;
}
BENCHMARK(BM_SweepSlurm)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
