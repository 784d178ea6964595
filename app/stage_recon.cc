// The reconstruction stage: every method on the real front ends, the truth control beside them.
#include "app/stages.h"

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "algos/features/matching.h"
#include "algos/recon/surface_grid.h"
#include "algos/recon/two_view_pipeline.h"
#include "core/ply.h"

namespace grove::app {
namespace {

// Pixels on a grid, each matched by the true geometry instead of a front end.
algos::PairMatcher TruthMatcher(const core::CameraModel& camera, int step, eval::CameraTruth& truth) {
  std::vector<Eigen::Vector2d> grid;
  for (int v = step / 2; v < camera.height; v += step) {
    for (int u = step / 2; u < camera.width; u += step) grid.emplace_back(u, v);
  }
  return [&truth, grid](int k, const core::Image&, const core::Image&) { return eval::TrueMatches(truth, k, grid); };
}

}  // namespace

ReconStage Reconstruct(const Scenario& scenario, const std::filesystem::path& run_dir, CameraSide& camera, Progress* progress) {
  const algos::ReconstructOptions& options = scenario.pipeline.reconstruct;
  const core::CameraRecording& recording = camera.recording;
  eval::CameraTruth& truth = camera.truth;
  const algos::PairMatcher truth_matcher = TruthMatcher(recording.intrinsics, options.truth_grid_px, truth);
  ReconStage stage;
  const algos::Reconstruction r = algos::ReconstructPairs(
      recording, options, scenario.seed, options.features == algos::FrontEnd::kTruth ? truth_matcher : algos::PairMatcher{},
      [&](const char*, int done, int total) {
        if (progress) progress->Update("reconstruction: frame pairs", done, total);
      });
  stage.events = r.interest_point_events;
  stage.scores = eval::ScoreReconstruction(r.methods, truth);
  for (const auto& [name, pairs] : r.front_ends) {
    if (name == "truth") continue;  // exact by construction
    std::vector<eval::PairMatchesToScore> scored;
    for (const algos::FrontEndPair& p : pairs) scored.push_back({p.frame, p.corners, p.matches});
    eval::MatchScore& m = stage.matches[name] = eval::ScoreMatches(scored, truth, options.truth_grid_px);
    for (const algos::FrontEndPair& p : pairs) {
      for (const auto& [cause, n] : p.rejects) m.rejects[cause] += n;
    }
  }
  if (options.truth_control) {
    algos::ReconstructOptions control = options;
    control.features = algos::FrontEnd::kTruth;
    control.truth_control = false;  // it is the control
    control.manage_points = false;
    control.tracks = false;  // the truth matcher gives pairs, not chains: no track control (yet)
    const algos::Reconstruction c =
        algos::ReconstructPairs(recording, control, scenario.seed, truth_matcher, [&](const char*, int done, int total) {
          if (progress) progress->Update("reconstruction: truth-control pairs", done, total);
        });
    stage.control = eval::ScoreReconstruction(c.methods, truth);
  }
  eval::WriteReconVertices(stage.scores, core::PathOf(run_dir, core::files::kReconVertices));
  // Wall time: not in metrics.json (same scenario and seed give the same bytes there).
  std::string timing = "method,front_end,matching_s,solve_s,total_s\n";
  for (const auto& [method, result] : r.methods) {
    const auto seconds = [](const std::map<std::string, double>& by, const std::string& key) {
      const auto it = by.find(key);
      return it == by.end() ? 0.0 : it->second;
    };
    const double matching = seconds(r.matching_seconds, result.matches), solve = seconds(r.solve_seconds, method);
    const double total = matching + solve + (method == "bundle_adjusted" ? seconds(r.solve_seconds, "plucker") : 0.0);
    char line[160];
    std::snprintf(line, sizeof line, "%s,%s,%.3f,%.3f,%.3f\n", method.c_str(), result.matches.c_str(), matching, solve, total);
    timing += line;
  }
  core::WriteRecordingFile(run_dir, core::files::kReconTiming, timing);
  for (const auto& [method, result] : r.methods) {
    if (result.surface.nu == 0) continue;
    std::vector<Eigen::Vector3d> vertices;
    const auto triangles = algos::GridTriangles(result.surface, &vertices);
    core::WritePlyMesh(core::PathOf(run_dir, core::files::kReconSurface, method), vertices, triangles);
  }
  return stage;
}

}  // namespace grove::app
