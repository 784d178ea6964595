// Reconstruction of a camera Recording pair by pair (frame k with k + 1), by every method side by
// side: the dissertation's Plücker lines and 8-point algorithm, and OpenCV's DLT and 5-point.
// Reads only what the robot logged: frames, intrinsics, reported poses.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "algos/features/matching.h"
#include "core/config.h"
#include "core/reconstruction.h"
#include "core/recording.h"

namespace grove::algos {

struct ReconstructOptions {
  bool enabled = false;
  std::string features = "sift";       // harris, sift, orb, akaze, or truth (matches from the caller)
  double pixel_noise_px = 0.0;         // noise added to the matched feature coordinates: σ, or the
  std::string pixel_noise = "gaussian";  // half-width for uniform (the dissertation's ±4 px)
  bool integer_pixels = false;         // round feature coordinates (the dissertation's experiment)
  bool mask_sky = true;                // harris: no corners on or beside the sky
  double ransac_threshold_px = 1.0;    // Sampson distance for the RANSAC variants
  int max_pairs = 0;                   // 0: every consecutive pair
  int truth_grid_px = 12;              // features: truth — candidate pixels on a grid this fine
  // features: harris — track one managed point set through the sequence (the dissertation's
  // interest-point manager, Fig 8-3) instead of detecting afresh in every pair.
  bool manage_points = false;
  double max_reprojection_px = 4.84;   // manage_points: its removal threshold (0.015 in on the CCD)
  double surface_cell_m = 0.02;        // each method's vertices resampled on a grid (Fig 8-29); 0: none
  bool bundle_adjust = true;           // also bundle_adjusted: Ceres from the Plücker points
  void Visit(core::FieldVisitor& v);
};

// Where pair k's correspondences (frame k with k + 1) come from when they are not matched here:
// the truth-correspondence control is wired in by the app, since algos never read truth/.
using PairMatcher = std::function<std::vector<Match>(int k, const core::Image& frame_k, const core::Image& frame_k1)>;

// Keys: plucker, dlt, eight_point, eight_point_ransac, opencv_5pt (and bundle_adjusted). Each vertex is tied to its
// pixels in its pair. `matcher` replaces MatchFrames (required for features: truth). With
// manage_points, `interest_point_events` (if given) receives the manager's event counts by name.
std::map<std::string, core::MethodResult> ReconstructPairs(const core::CameraRecording& recording,
                                                      const ReconstructOptions& options, std::uint64_t seed,
                                                      const PairMatcher& matcher = {},
                                                      std::map<std::string, int>* interest_point_events = nullptr);

}  // namespace grove::algos
