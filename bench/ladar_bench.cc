// LADAR rays/s on a grove of ≥ 1M triangles with 2 threads, for the 2D line scanner and 16- and
// 64-channel spinning scanners, each against the raw Embree stream rate for the same rays in
// the same run (target ≥ 0.5×); and the dissertation's Plücker reference against Embree on a
// ~100k-triangle grove (target Embree ≥ 1000× faster).
#include <benchmark/benchmark.h>

#include <chrono>
#include <atomic>
#include <map>
#include <memory>

#include "core/parallel.h"
#include "scenes/grove.h"
#include "sensors/embree_caster.h"
#include "sensors/ladar.h"
#include "sensors/plucker_caster.h"

namespace grove::sensors {
namespace {

using Clock = std::chrono::steady_clock;

struct World {
  scenes::Grove grove;
  RayGeometry geometry;
  std::unique_ptr<EmbreeCaster> caster;
};

// Two rows; trees_per_row 17 gives ~1.05M triangles (fruit are spheres), 1 gives ~86k.
const World& GetWorld(int trees_per_row) {
  static std::map<int, std::unique_ptr<World>> worlds;
  auto& w = worlds[trees_per_row];
  if (!w) {
    w = std::make_unique<World>();
    scenes::GroveOptions o;
    o.rows = 2;
    o.trees_per_row = trees_per_row;
    w->grove = scenes::BuildGrove(o, 3);
    w->geometry = RayGeometry::FromGrove(w->grove);
    w->caster = std::make_unique<EmbreeCaster>(w->geometry);
  }
  return *w;
}

LadarOptions Pattern(int channels) {
  LadarOptions o;
  o.threads = 2;
  if (channels > 0) {
    o.pattern = ScanPattern::kSpinning3d;
    o.channels = channels;
    o.rate_hz = 10;
  }
  return o;
}

// Down the alley between the rows at 0.15 m/s: 2000 line scans at 5 Hz cover the 68 m row.
core::Rigid3d Pose(double t) {
  return core::Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1.0 + 0.15 * t, 2.0, 1.2));
}

std::vector<Ray> RaysOf(const LadarOptions& o, int scans) {
  const BeamPattern p = MakeBeamPattern(o);
  std::vector<Ray> rays;
  for (int s = 0; s < scans; ++s) {
    for (size_t b = 0; b < p.directions.size(); ++b) {
      const core::Rigid3d pose = Pose(s / o.rate_hz + p.time_offsets_s[b]);
      rays.push_back({pose.translation, pose.rotation * p.directions[b], o.max_range_m});
    }
  }
  return rays;
}

void BM_Ladar(benchmark::State& state) {
  const int channels = static_cast<int>(state.range(0));  // 0: the 2D line scanner
  const World& w = GetWorld(17);
  const LadarOptions o = Pattern(channels);
  const int scans = channels == 0 ? 2000 : channels == 16 ? 12 : 3;
  const std::vector<Ray> rays = RaysOf(o, scans);
  double ours_s = 0, raw_s = 0;
  long returns = 0;
  // One untimed pass first: the first touch of the simulator's buffers (page faults) is a
  // one-off cost per run, not a per-ray one.
  SimulateLadar(o, *w.caster, 1, Pose, 0.0, 1, [](std::span<const BeamRecord>) {});
  for (auto _ : state) {
    const auto t0 = Clock::now();
    returns = 0;
    SimulateLadar(o, *w.caster, 1, Pose, 0.0, scans, [&](std::span<const BeamRecord> scan) {
      for (const BeamRecord& b : scan) returns += b.id != 0;
    });
    const auto t1 = Clock::now();
    std::atomic<size_t> hits{0};
    core::ParallelFor(rays.size(), 512, 2, [&](size_t begin, size_t end) {
      hits += w.caster->TraceRaw(std::span<const Ray>(rays.data() + begin, end - begin));
    });
    const auto t2 = Clock::now();
    ours_s += std::chrono::duration<double>(t1 - t0).count();
    raw_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  const double n = static_cast<double>(rays.size()) * state.iterations();
  state.counters["triangles"] = static_cast<double>(w.geometry.TriangleCount());
  state.counters["rays_per_s"] = n / ours_s;
  state.counters["raw_rays_per_s"] = n / raw_s;
  state.counters["vs_raw"] = raw_s / ours_s;  // our rate as a share of the raw rate
  state.counters["return_pct"] = 100.0 * returns / rays.size();
}

void BM_PluckerReference(benchmark::State& state) {
  const World& w = GetWorld(1);
  const PluckerCaster reference(w.geometry);
  const LadarOptions o = Pattern(0);
  const std::vector<Ray> rays = RaysOf(o, 2);
  std::vector<RayHit> hits(rays.size());
  double plucker_s = 0, embree_s = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int s = 0; s < 2; ++s) {
      const size_t n = rays.size() / 2;
      reference.Trace(std::span<const Ray>(rays.data() + s * n, n), std::span<RayHit>(hits.data() + s * n, n),
                      Eigen::Vector3d::UnitX());
    }
    const auto t1 = Clock::now();
    for (int repeat = 0; repeat < 100; ++repeat) w.caster->Trace(rays, hits);  // one thread, like the reference
    const auto t2 = Clock::now();
    plucker_s += std::chrono::duration<double>(t1 - t0).count();
    embree_s += std::chrono::duration<double>(t2 - t1).count() / 100.0;
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  const double n = static_cast<double>(rays.size()) * state.iterations();
  state.counters["triangles"] = static_cast<double>(w.geometry.TriangleCount());
  state.counters["plucker_rays_per_s"] = n / plucker_s;
  state.counters["embree_rays_per_s"] = n / embree_s;
  state.counters["embree_vs_plucker"] = plucker_s / embree_s;
}

BENCHMARK(BM_Ladar)->Arg(0)->Arg(16)->Arg(64)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PluckerReference)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace grove::sensors

BENCHMARK_MAIN();
