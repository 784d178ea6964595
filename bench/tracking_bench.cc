// Trackers' cost per frame. BM_ActiveTreeVsActiveMesh: the models alone (the image measurement
// left out), the active mesh against the multilayered active tree for 100, 500 and 2000 features
// moving along the Fig 6-3 sinusoid with 1 px noise, in the same run; and the mesh as the
// dissertation's Appendix code steps it (a dense n × n matrix of edge lengths each frame). BM_TrackersEndToEnd: on
// rendered canopy frames, each tracker's gated Lucas–Kanade measurement of its nodes plus its
// model, and the model alone, for 100 and 300 corners. The dissertation's target: the tree ≥ 10×
// faster than the mesh, and real time (33 ms) at 30 fps with 500 features.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "algos/features/matching.h"
#include "algos/tracking/active_mesh.h"
#include "algos/tracking/active_tree.h"
#include "algos/tracking/sequence_tracking.h"
#include "core/rng.h"
#include "scenes/grove.h"
#include "sensors/camera.h"

namespace grove::algos {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<Eigen::Vector2d> Scatter(int n, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(rng.Uniform(0, 640), rng.Uniform(0, 480));
  return p;
}

// The active mesh as the dissertation's code steps it (Appendix, mesh_track): the Delaunay mesh
// built once, as here, but each frame the edges' previous lengths go into a dense n × n matrix
// (`Lprev(i, nj)`, grown from empty every frame) before the forces of 6-1 … 6-9 are summed. This
// is ActiveMesh's step plus that matrix, zero-filled and filled: the least the printed code did.
class DissertationMesh {
 public:
  explicit DissertationMesh(const std::vector<Eigen::Vector2d>& initial) : mesh_(initial) {}
  const std::vector<Eigen::Vector2d>& positions() const { return mesh_.positions(); }
  void Step(const std::vector<std::optional<Eigen::Vector2d>>& measured) {
    const size_t n = mesh_.positions().size();
    std::vector<double> lprev(n * n, 0.0);
    for (size_t i = 0; i < n; ++i) {
      for (int j : mesh_.neighbours()[i]) lprev[i * n + j] = (mesh_.positions()[j] - mesh_.positions()[i]).norm();
    }
    benchmark::DoNotOptimize(lprev.data());
    mesh_.Step(measured);
  }

 private:
  ActiveMesh mesh_;
};

// Steps `model` over 20 frames of noisy flow; returns seconds per frame.
template <class Model>
double SecondsPerFrame(Model& model, core::Rng& rng) {
  const auto start = Clock::now();
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector2d flow(3.0, 40.0 * (std::sin(2 * M_PI * k / 20.0) - std::sin(2 * M_PI * (k - 1) / 20.0)));
    std::vector<std::optional<Eigen::Vector2d>> measured;
    for (const Eigen::Vector2d& p : model.positions())
      measured.emplace_back(p + flow + Eigen::Vector2d(rng.Normal(), rng.Normal()));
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
  double mesh_s = 0.0, tree_s = 0.0, printed_s = 0.0;
  int rounds = 0;
  for (auto _ : state) {
    ActiveMesh mesh(all);
    ActiveTree tree(layers);
    DissertationMesh printed(all);
    mesh_s += SecondsPerFrame(mesh, rng);
    tree_s += SecondsPerFrame(tree, rng);
    printed_s += SecondsPerFrame(printed, rng);
    ++rounds;
    state.SetIterationTime(tree_s / rounds);
  }
  state.counters["mesh_ms_per_frame"] = 1e3 * mesh_s / rounds;
  state.counters["tree_ms_per_frame"] = 1e3 * tree_s / rounds;
  state.counters["tree_vs_mesh"] = mesh_s / tree_s;
  // Against the dissertation's own per-frame mesh (its dense matrix of edge lengths): its "ten times".
  state.counters["printed_mesh_ms_per_frame"] = 1e3 * printed_s / rounds;
  state.counters["tree_vs_printed_mesh"] = printed_s / tree_s;
  state.counters["nodes"] = static_cast<double>(all.size());
}
BENCHMARK(BM_ActiveTreeVsActiveMesh)
    ->Arg(100)
    ->Arg(500)
    ->Arg(2000)
    ->Iterations(20)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// Eleven frames of a canopy from 1 m as the camera slides 2 cm a frame (the vehicle's view).
const std::vector<core::Image>& Frames() {
  static const std::vector<core::Image> frames = [] {
    scenes::GroveOptions g;
    g.rows = 1, g.trees_per_row = 1;
    g.canopy.height_m = {2.4, 2.4}, g.canopy.radius_m = {1.35, 1.35};
    const scenes::Grove grove = scenes::BuildGrove(g, 3);
    sensors::CameraOptions c;
    c.preset = sensors::CameraPreset::kTable7_1;
    c.ApplyPreset();
    c.image_noise_sigma = 1.0;
    sensors::CameraRenderer renderer(grove, c);
    std::vector<core::Image> out;
    for (int k = 0; k <= 10; ++k) {
      const core::Rigid3d pose =
          core::WorldFromCameraLooking(Eigen::Vector3d(0.02 * k, -2.4, 1.4), 0.0, 0.0, std::numbers::pi / 2);
      out.push_back(renderer.Render(pose, 1, static_cast<std::uint64_t>(k)).rgb);
    }
    return out;
  }();
  return frames;
}

// Over the frames: seconds per frame measuring the model's nodes (gated LK) and stepping it.
template <class Model>
std::pair<double, double> MeasureAndStep(Model& model) {
  const std::vector<core::Image>& frames = Frames();
  TrackingOptions o;
  std::map<std::string, int> rejects;
  double measure_s = 0.0, model_s = 0.0;
  for (size_t k = 1; k < frames.size(); ++k) {
    auto t0 = Clock::now();
    const auto measured = MeasureGated(frames[k - 1], frames[k], model.positions(), o, &rejects);
    auto t1 = Clock::now();
    model.Step(measured);
    auto t2 = Clock::now();
    measure_s += std::chrono::duration<double>(t1 - t0).count();
    model_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double frames_stepped = static_cast<double>(frames.size() - 1);
  return {measure_s / frames_stepped, model_s / frames_stepped};
}

void BM_TrackersEndToEnd(benchmark::State& state) {
  MatchingOptions m;
  m.max_features = static_cast<int>(state.range(0));
  const auto layers = PyramidCorners(Frames()[0], m, 3);  // layer 0: the mesh's nodes
  std::vector<Eigen::Vector2d> all;
  for (const auto& l : layers) all.insert(all.end(), l.begin(), l.end());
  double mesh_measure = 0, mesh_model = 0, tree_measure = 0, tree_model = 0;
  int rounds = 0;
  for (auto _ : state) {
    ActiveMesh mesh(layers[0]);
    ActiveTree tree(layers);
    const auto [mm, ms] = MeasureAndStep(mesh);
    const auto [tm, ts] = MeasureAndStep(tree);
    mesh_measure += mm, mesh_model += ms, tree_measure += tm, tree_model += ts;
    ++rounds;
    state.SetIterationTime((tm + ts));
  }
  state.counters["mesh_model_ms"] = 1e3 * mesh_model / rounds;
  state.counters["tree_model_ms"] = 1e3 * tree_model / rounds;
  state.counters["mesh_end_to_end_ms"] = 1e3 * (mesh_measure + mesh_model) / rounds;
  state.counters["tree_end_to_end_ms"] = 1e3 * (tree_measure + tree_model) / rounds;
  state.counters["model_tree_vs_mesh"] = mesh_model / tree_model;
  state.counters["end_to_end_tree_vs_mesh"] = (mesh_measure + mesh_model) / (tree_measure + tree_model);
  state.counters["mesh_nodes"] = static_cast<double>(layers[0].size());
  state.counters["tree_nodes"] = static_cast<double>(all.size());
}
BENCHMARK(BM_TrackersEndToEnd)->Arg(100)->Arg(300)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grove::algos

BENCHMARK_MAIN();
