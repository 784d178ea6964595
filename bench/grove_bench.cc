// Grove generation and glTF export for groves of 1, 10 and 100 trees: time, triangles, the
// grove's memory and the process's peak RSS. The export is compared with its floor measured in
// the same run: copying the same vertex and index bytes into one buffer.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

#include "scenes/gltf_export.h"
#include "scenes/grove.h"

namespace grove::scenes {
namespace {

GroveOptions GroveOf(int trees) {
  GroveOptions o;
  o.rows = trees >= 10 ? trees / 10 : 1;
  o.trees_per_row = trees >= 10 ? 10 : trees;
  return o;
}

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

size_t MeshBytes(const Grove& g) {
  size_t bytes = 0;
  for (const Part& p : g.parts) {
    const Mesh& m = p.mesh;
    bytes += m.positions.size() * 12 + m.normals.size() * 12 + m.uvs.size() * 8 + m.ids.size() * 4 + m.triangles.size() * 12;
  }
  return bytes;
}

const Grove& CachedGrove(int trees) {
  static std::map<int, std::unique_ptr<Grove>> cache;
  auto& slot = cache[trees];
  if (!slot) slot = std::make_unique<Grove>(BuildGrove(GroveOf(trees), 7));
  return *slot;
}

void BM_BuildGrove(benchmark::State& state) {
  const int trees = static_cast<int>(state.range(0));
  size_t triangles = 0, bytes = 0;
  for (auto _ : state) {
    const Grove g = BuildGrove(GroveOf(trees), 7);
    triangles = g.TriangleCount();
    bytes = MeshBytes(g);
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["trees"] = trees;
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["grove_MiB"] = bytes / 1048576.0;
  state.counters["peak_rss_MiB"] = PeakRssMiB();
  state.counters["triangles_per_s"] =
      benchmark::Counter(static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ExportGlb(benchmark::State& state) {
  const Grove& g = CachedGrove(static_cast<int>(state.range(0)));
  double export_s = 0, copy_s = 0;
  size_t glb_bytes = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string glb = ExportGlb(g);
    const auto t1 = std::chrono::steady_clock::now();
    // The floor: the same vertex and index bytes copied into one contiguous buffer.
    std::vector<std::uint8_t> flat;
    flat.reserve(MeshBytes(g));
    for (const Part& p : g.parts) {
      const Mesh& m = p.mesh;
      auto append = [&](const void* data, size_t n) {
        const auto* b = static_cast<const std::uint8_t*>(data);
        flat.insert(flat.end(), b, b + n);
      };
      append(m.positions.data(), m.positions.size() * 12);
      append(m.normals.data(), m.normals.size() * 12);
      append(m.uvs.data(), m.uvs.size() * 8);
      append(m.ids.data(), m.ids.size() * 4);
      append(m.triangles.data(), m.triangles.size() * 12);
    }
    benchmark::DoNotOptimize(flat.data());
    const auto t2 = std::chrono::steady_clock::now();
    export_s += std::chrono::duration<double>(t1 - t0).count();
    copy_s += std::chrono::duration<double>(t2 - t1).count();
    glb_bytes = glb.size();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  state.counters["triangles"] = static_cast<double>(g.TriangleCount());
  state.counters["glb_MiB"] = glb_bytes / 1048576.0;
  state.counters["export_vs_copy"] = export_s / copy_s;  // how many times the raw copy
  state.counters["peak_rss_MiB"] = PeakRssMiB();
}

BENCHMARK(BM_BuildGrove)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ExportGlb)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(2);

}  // namespace
}  // namespace grove::scenes

BENCHMARK_MAIN();
