// The platforms end to end: real-time factor (simulated seconds per wall second) of
// scenarios/scouting_row.yaml and the wall time of scenarios/harvest_zigzag.yaml, with each
// part's share of the wall time (target: scouting_row real-time factor ≥ 2 on 2 cores).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <unistd.h>

#include "app/scenario.h"
#include "scenes/grove.h"
#include "sim/simulate.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

void RunScenario(benchmark::State& state, const char* file) {
  const app::Scenario scenario = app::LoadScenario(fs::path(GROVE_SOURCE_DIR) / "scenarios" / file);
  const scenes::Grove grove = scenes::BuildGrove(scenario.grove, scenario.seed);
  const sim::SimulationInputs in = app::SimulationInputsOf(scenario, grove);
  const fs::path out = fs::temp_directory_path() / ("grove_platform_bench_" + std::to_string(::getpid()));
  sim::SimulationSummary s;
  double wall = 0;
  for (auto _ : state) {
    fs::remove_all(out);
    const auto t0 = std::chrono::steady_clock::now();
    s = sim::Simulate(in, out);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  fs::remove_all(out);
  state.counters["simulated_s"] = s.simulated_s;
  state.counters["wall_s"] = wall;
  state.counters["real_time_factor"] = s.simulated_s / wall;
  state.counters["frames"] = s.frames;
  state.counters["camera_pct"] = 100 * s.camera_s / wall;
  state.counters["ladar_pct"] = 100 * s.ladar_s / wall;
  state.counters["gps_pct"] = 100 * s.gps_s / wall;
  state.counters["platform_pct"] = 100 * s.platform_s / wall;
}

void BM_ScoutingRow(benchmark::State& state) {
  RunScenario(state, "scouting_row.yaml");
}
void BM_HarvestZigzag(benchmark::State& state) {
  RunScenario(state, "harvest_zigzag.yaml");
}

BENCHMARK(BM_ScoutingRow)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_HarvestZigzag)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace grove

BENCHMARK_MAIN();
