// Scoring reconstructed vertices against the truth only a simulator has: each vertex's true
// point is where its source pixel's ray meets the true depth, seen from the true camera pose.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/reconstruction.h"

namespace grove::eval {

class CameraTruth;

struct ScoredVertex {
  int frame = 0;
  std::uint32_t id = 0;   // what the source pixel sees (core/ids.h)
  Eigen::Vector3d estimate, truth;
  double error_m = 0.0;
};

struct ReconScore {
  int points = 0;                   // vertices scored
  int attempted = 0;                // matches offered to the method
  int no_truth = 0;                 // vertices whose pixel shows sky in the true depth
  double rms_error_m = 0.0;
  double median_error_m = 0.0;
  double p95_error_m = 0.0;
  // Each pair's vertices after the similarity (Umeyama) that best maps them onto their truth:
  // the shape error alone, without the scale and pose the method got wrong.
  double aligned_rms_error_m = 0.0;
  double aligned_median_error_m = 0.0;
  int aligned_pairs = 0;            // pairs with ≥ 4 vertices, aligned
  // Vertices projected by the true cameras into both frames of their pair, against the pixels as
  // detected and matched: image-space error in px.
  double reprojection_rms_px = 0.0;
  double reprojection_median_px = 0.0;
  int behind_true_camera = 0;       // vertices with no reprojection (behind a true camera)
  // The method's surface grid against the same grid of the true points of its vertices: the
  // depth difference in every cell both define.
  double surface_rms_error_m = 0.0;
  double surface_median_error_m = 0.0;
  int surface_cells = 0;
  int fruit_points = 0;             // vertices whose pixel sees fruit
  double fruit_median_error_m = 0.0;
  int fruits_reconstructed = 0;     // distinct fruit with a vertex
  double fruit_sphere_median_error_m = 0.0;  // those vertices' distance to their fruit's sphere (fruits.csv)
  double reconstructed_fraction = 0.0;  // points / attempted
  std::map<std::string, int> failures;
  std::vector<ScoredVertex> vertices;
};

std::map<std::string, ReconScore> ScoreReconstruction(const std::map<std::string, core::MethodResult>& results,
                                                      CameraTruth& truth);
// Reads camera/intrinsics.yaml, truth/camera_poses.tum, truth/depth/ and truth/ids/ under `run_dir`.
std::map<std::string, ReconScore> ScoreReconstruction(const std::map<std::string, core::MethodResult>& results,
                                                      const std::filesystem::path& run_dir);

// Writes metrics.json: {"recon": {method: {…_m, …}}} with every key carrying its unit, and the
// interest-point manager's event counts as {"interest_points": {event: n}} when there are any.
void WriteReconMetrics(const std::map<std::string, ReconScore>& scores, const std::filesystem::path& file,
                       const std::map<std::string, int>& interest_point_events = {});
// Writes every scored vertex: method, frame, id, estimate, truth, error (recon/vertices.csv).
void WriteReconVertices(const std::map<std::string, ReconScore>& scores, const std::filesystem::path& file);

}  // namespace grove::eval
