#include "app/pipeline.h"

#include <cstdio>

#include "algos/recon/surface_grid.h"
#include "core/file_io.h"
#include "core/ply.h"
#include "core/recording.h"
#include "eval/camera_truth.h"
#include "eval/recon_score.h"

namespace grove::app {

std::string RunPipeline(const Scenario& scenario, const std::filesystem::path& run_dir) {
  const algos::ReconstructOptions& options = scenario.pipeline.reconstruct;
  if (!options.enabled || !std::filesystem::exists(run_dir / "camera/poses.tum")) return "";
  const core::CameraRecording recording = core::LoadCameraRecording(run_dir);
  eval::CameraTruth truth(run_dir);
  algos::PairMatcher matcher;
  if (options.features == "truth") {
    // Pixels on a grid, each matched by the true geometry instead of a tracker.
    std::vector<Eigen::Vector2d> grid;
    const int step = options.truth_grid_px;
    for (int v = step / 2; v < recording.intrinsics.height; v += step) {
      for (int u = step / 2; u < recording.intrinsics.width; u += step) grid.emplace_back(u, v);
    }
    matcher = [&truth, grid](int k, const core::Image&, const core::Image&) { return eval::TrueMatches(truth, k, grid); };
  }
  std::map<std::string, int> events;
  const auto results = algos::ReconstructPairs(recording, options, scenario.seed, matcher, &events);
  const auto scores = eval::ScoreReconstruction(results, truth);
  std::filesystem::create_directories(run_dir / "recon");
  eval::WriteReconVertices(scores, run_dir / "recon/vertices.csv");
  for (const auto& [method, result] : results) {
    if (result.surface.nu == 0) continue;
    std::vector<Eigen::Vector3d> vertices;
    const auto triangles = algos::GridTriangles(result.surface, &vertices);
    core::WritePlyMesh(run_dir / "recon" / ("surface_" + method + ".ply"), vertices, triangles);
  }
  eval::WriteReconMetrics(scores, run_dir / "metrics.json", events);
  char text[200];
  std::snprintf(text, sizeof(text), "; recon (%s) median error plucker %.4f m, 8-point %.4f m over %d / %d vertices",
                options.features.c_str(), scores.at("plucker").median_error_m,
                scores.at("eight_point_ransac").median_error_m, scores.at("plucker").points,
                scores.at("eight_point_ransac").points);
  return text;
}

}  // namespace grove::app
