// Scoring reconstructed vertices against the truth only a simulator has: each vertex's true
// point is where its source pixel's ray meets the true depth, seen from the true camera pose.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "core/reconstruction.h"

namespace grove::eval {

struct ReconScore {
  int points = 0;                   // vertices scored
  int attempted = 0;                // matches offered to the method
  int no_truth = 0;                 // vertices whose pixel shows sky in the true depth
  double rms_error_m = 0.0;
  double median_error_m = 0.0;
  double p95_error_m = 0.0;
  double reconstructed_fraction = 0.0;  // points / attempted
  std::map<std::string, int> failures;
};

// Reads truth/camera_poses.tum, truth/depth/ and camera/intrinsics.yaml under `run_dir`.
std::map<std::string, ReconScore> ScoreReconstruction(const std::map<std::string, core::MethodResult>& results,
                                                      const std::filesystem::path& run_dir);

// Writes metrics.json: {"recon": {method: {…_m, …}}} with every key carrying its unit.
void WriteReconMetrics(const std::map<std::string, ReconScore>& scores, const std::filesystem::path& file);

}  // namespace grove::eval
