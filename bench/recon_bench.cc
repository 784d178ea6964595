// Reconstruction: Plücker triangulation points/s against cv::triangulatePoints on the same
// correspondences (target ≥ 10× faster), and the 8-point algorithm with its structure for 8,
// 100 and 1000 correspondences against OpenCV's 5-point RANSAC + recoverPose in the same run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <Eigen/Geometry>

#include "algos/recon/eight_point.h"
#include "algos/recon/opencv_baselines.h"
#include "algos/recon/plucker_triangulation.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

using Clock = std::chrono::steady_clock;

struct Problem {
  core::Rigid3d c1, c2;
  std::vector<Eigen::Vector2d> x1, x2;
};

// A generator of two views of random points with 1 px-like noise (1e-3 normalized).
Problem MakeProblem(int n, std::uint64_t seed) {
  core::Rng rng(seed);
  Problem p;
  p.c1 = core::Rigid3d();
  p.c2 = core::Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.2, 1, 0.1).normalized())),
                       Eigen::Vector3d(0.25, 0.02, 0.03));
  while (static_cast<int>(p.x1.size()) < n) {
    const Eigen::Vector3d w(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(0.8, 1.6));
    const Eigen::Vector3d q = p.c2.Inverse() * w;
    if (q.z() < 0.2) continue;
    p.x1.push_back(w.hnormalized() + 1e-3 * Eigen::Vector2d(rng.Normal(), rng.Normal()));
    p.x2.push_back(q.hnormalized() + 1e-3 * Eigen::Vector2d(rng.Normal(), rng.Normal()));
  }
  return p;
}

void BM_PluckerVsDlt(benchmark::State& state) {
  const Problem p = MakeProblem(static_cast<int>(state.range(0)), 1);
  double plucker_s = 0, dlt_s = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (size_t i = 0; i < p.x1.size(); ++i) benchmark::DoNotOptimize(TriangulatePlucker(p.c1, p.x1[i], p.c2, p.x2[i]));
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(TriangulateDlt(p.c1, p.x1, p.c2, p.x2));
    const auto t2 = Clock::now();
    plucker_s += std::chrono::duration<double>(t1 - t0).count();
    dlt_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  const double n = static_cast<double>(p.x1.size()) * state.iterations();
  state.counters["plucker_points_per_s"] = n / plucker_s;
  state.counters["dlt_points_per_s"] = n / dlt_s;
  state.counters["plucker_vs_dlt"] = dlt_s / plucker_s;
}

void BM_EightPointVsFivePoint(benchmark::State& state) {
  const Problem p = MakeProblem(static_cast<int>(state.range(0)), 2);
  EightPointOptions o;
  o.baseline_m = p.c2.translation.norm();
  double eight_s = 0, five_s = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(EightPoint(p.x1, p.x2, o));
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(FivePointOpenCv(p.x1, p.x2, 3e-3, o.baseline_m));
    const auto t2 = Clock::now();
    eight_s += std::chrono::duration<double>(t1 - t0).count();
    five_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["eight_point_us"] = 1e6 * eight_s / n;
  state.counters["opencv_5pt_ransac_us"] = 1e6 * five_s / n;
  state.counters["eight_vs_5pt"] = five_s / eight_s;
}

BENCHMARK(BM_PluckerVsDlt)->Arg(10000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EightPointVsFivePoint)->Arg(8)->Arg(100)->Arg(1000)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace grove::algos

BENCHMARK_MAIN();
