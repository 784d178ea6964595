// Trackers' own cost per frame (the image measurement left out): the active mesh against the
// multilayered active tree for 100, 500 and 2000 features moving along the Fig 6-3 sinusoid with
// 1 px noise, in the same run. The dissertation's target: the tree ≥ 10× faster than the mesh,
// and real time (33 ms) at 30 fps with 500 features. Building each model is timed once, apart.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "algos/tracking/active_mesh.h"
#include "algos/tracking/active_tree.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<Eigen::Vector2d> Scatter(int n, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(rng.Uniform(0, 640), rng.Uniform(0, 480));
  return p;
}

// Steps `model` over 20 frames of noisy flow; returns seconds per frame.
template <class Model>
double SecondsPerFrame(Model& model, core::Rng& rng) {
  const auto start = Clock::now();
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector2d flow(3.0, 40.0 * (std::sin(2 * M_PI * k / 20.0) - std::sin(2 * M_PI * (k - 1) / 20.0)));
    std::vector<std::optional<Eigen::Vector2d>> measured;
    for (const Eigen::Vector2d& p : model.positions()) measured.emplace_back(p + flow + Eigen::Vector2d(rng.Normal(), rng.Normal()));
    model.Step(measured);
  }
  return std::chrono::duration<double>(Clock::now() - start).count() / 20.0;
}

void BM_ActiveTreeVsActiveMesh(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  // The tree's layers as a pyramid gives them: n, n/4, n/16 features.
  const std::vector<std::vector<Eigen::Vector2d>> layers = {Scatter(n, 1), Scatter(std::max(1, n / 4), 2),
                                                            Scatter(std::max(1, n / 16), 3)};
  std::vector<Eigen::Vector2d> all;
  for (const auto& l : layers) all.insert(all.end(), l.begin(), l.end());
  core::Rng rng(4);
  double mesh_s = 0.0, tree_s = 0.0;
  int rounds = 0;
  for (auto _ : state) {
    ActiveMesh mesh(all);
    ActiveTree tree(layers);
    mesh_s += SecondsPerFrame(mesh, rng);
    tree_s += SecondsPerFrame(tree, rng);
    ++rounds;
    state.SetIterationTime(tree_s / rounds);
  }
  state.counters["mesh_ms_per_frame"] = 1e3 * mesh_s / rounds;
  state.counters["tree_ms_per_frame"] = 1e3 * tree_s / rounds;
  state.counters["tree_vs_mesh"] = mesh_s / tree_s;
  state.counters["nodes"] = static_cast<double>(all.size());
}
BENCHMARK(BM_ActiveTreeVsActiveMesh)->Arg(100)->Arg(500)->Arg(2000)->Iterations(20)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grove::algos

BENCHMARK_MAIN();
