// scenarios/block_1ha.yaml stage by stage, as `grove run` runs it, in one process: each stage's
// wall time and peak resident memory (the peak reset before it, /proc/self/clear_refs), beside
// the memory model's estimate for that stage (app/memory_model.h) and their ratio. Arg: rows of
// the block (25: the whole hectare; 3: a slice of it, with as many alleys as rows + 1).
// Targets (#27): the whole block at peak ≤ 8 GB and ≤ 30 min on 2 cores.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "app/memory_model.h"
#include "app/pipeline.h"
#include "app/scenario.h"
#include "core/memory.h"
#include "scenes/grove.h"
#include "scenes/truth_writer.h"
#include "sim/simulate.h"

namespace grove {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The stage's wall time and peak, into counters "<name>_s" and "<name>_peak_GB", and the
// estimate's peak for `estimated` with the ratio measured / estimated.
template <class F>
double Stage(benchmark::State& state, const std::string& name, const app::MemoryStage* estimated, F&& run) {
  core::ResetPeakRss();
  const auto t0 = Clock::now();
  run();
  state.counters[name + "_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  const double peak = static_cast<double>(core::PeakRssBytes());
  state.counters[name + "_peak_GB"] = peak / 1e9;
  if (estimated) {
    state.counters[name + "_estimate_GB"] = estimated->bytes() / 1e9;
    state.counters[name + "_measured_vs_estimate"] = peak / estimated->bytes();
  }
  return peak;
}

const app::MemoryStage* Find(const app::MemoryEstimate& e, const std::string& name) {
  for (const app::MemoryStage& s : e.stages) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

void BM_Block(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0));
  app::Scenario scenario = app::LoadScenario(fs::path(GROVE_SOURCE_DIR) / "scenarios" / "block_1ha.yaml");
  scenario.grove.rows = rows;
  scenario.platform.vehicle.alleys = rows + 1;
  const app::MemoryEstimate estimate = app::EstimateMemory(scenario, scenes::EstimateGroveSize(scenario.grove, scenario.seed));
  const fs::path out = fs::temp_directory_path() / ("grove_block_bench_" + std::to_string(::getpid()));
  const auto start = Clock::now();
  double peak = 0.0;
  for (auto _ : state) {
    fs::remove_all(out);
    fs::create_directories(out);
    std::unique_ptr<scenes::Grove> grove;
    peak = Stage(state, "grove", Find(estimate, "building the grove"),
                 [&] { grove = std::make_unique<scenes::Grove>(scenes::BuildGrove(scenario.grove, scenario.seed)); });
    peak = std::max(peak, Stage(state, "truth", nullptr, [&] { scenes::WriteGroveTruth(*grove, out); }));
    peak = std::max(peak, Stage(state, "ladar_gps", Find(estimate, "the LADAR"),
                                [&] { sim::Simulate(app::SimulationInputsOf(scenario, *grove), out); }));
    state.counters["trees"] = static_cast<double>(grove->trees.size());
    state.counters["triangles"] = static_cast<double>(grove->TriangleCount());
    grove.reset();
    ::malloc_trim(0);  // as `grove run` does
    peak = std::max(peak,
                    Stage(state, "pipeline", Find(estimate, "the pipeline"), [&] { app::RunPipeline(scenario, out, nullptr); }));
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  fs::remove_all(out);
  state.counters["wall_s"] = wall;
  state.counters["estimated_peak_GB"] = estimate.peak_bytes() / 1e9;
  state.counters["peak_GB"] = peak / 1e9;
  state.counters["peak_vs_8GB_goal"] = peak / 8e9;
  state.counters["wall_vs_30min_goal"] = wall / 1800.0;
}

BENCHMARK(BM_Block)->Arg(3)->Arg(25)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace grove

BENCHMARK_MAIN();
