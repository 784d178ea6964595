// Correspondences between two frames: Harris corners (count and minimum distance, the
// dissertation's default) tracked by pyramidal Lucas–Kanade, or SIFT / ORB / AKAZE descriptors
// matched with Lowe's ratio test; then the dissertation's outlier rule (ch. 8): optical-flow
// vectors that differ greatly from the dominant flow are discarded. SURF, which the dissertation
// preferred, is absent from Debian's OpenCV (no xfeatures2d).
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera_model.h"
#include "core/config.h"
#include "core/png.h"
#include "core/reconstruction.h"

namespace grove::algos {

enum class Detector { kHarris, kSift, kOrb, kAkaze };
constexpr std::array<std::string_view, 4> ChoiceNames(Detector) {
  return {"harris", "sift", "orb", "akaze"};
}

struct MatchingOptions {
  Detector features = Detector::kHarris;
  int max_features = 1500;
  double harris_quality = 0.01;  // relative to the strongest corner
  double harris_min_distance_px = 8.0;
  bool use_harris = true;  // false: Shi–Tomasi's smallest eigenvalue
  double ratio = 0.8;      // Lowe's ratio test for descriptors
  int lk_window_px = 21;   // Harris: Lucas–Kanade window
  // No corners where the frame shows sky (HSV: blue hue, bright) nor within sky_margin_px of it:
  // a leaf's silhouette against the sky is a strong corner with no surface behind it.
  bool mask_sky = false;
  int sky_margin_px = 4;
};

using Match = core::PixelMatch;  // pixel coordinates in each frame (as delivered: distorted)

// Harris corners of one frame (count, quality and minimum distance of the options), off the sky
// when mask_sky is set.
std::vector<Eigen::Vector2d> DetectCorners(const core::Image& frame, const MatchingOptions& options);

// Pyramidal Lucas–Kanade from frame1 to frame2 for each point; nullopt where the tracker lost it.
// `residuals`, when given, gets each tracked point's patch residual: the mean absolute grey-level
// difference between its window in frame1 and where it landed in frame2 (0–255; NaN where lost).
std::vector<std::optional<Eigen::Vector2d>> TrackPoints(const core::Image& frame1, const core::Image& frame2,
                                                        const std::vector<Eigen::Vector2d>& points,
                                                        const MatchingOptions& options, std::vector<double>* residuals = nullptr);

// Harris corners on each layer of a Gaussian pyramid (layer l at 1/2^l resolution, max_features /
// 4^l of them), in full-resolution pixels; layer 0 first.
std::vector<std::vector<Eigen::Vector2d>> PyramidCorners(const core::Image& frame, const MatchingOptions& options, int layers);

// 255 where an RGB8 frame shows sky-like colour (hue 180–270°, value > 47 %), else 0.
core::Image SkyMask(const core::Image& frame);

// Frames as RGB8 or grey images of the same size.
std::vector<Match> MatchFrames(const core::Image& frame1, const core::Image& frame2, const MatchingOptions& options);

// Why a candidate got no match, counted by cause.
using RejectCounts = std::map<std::string, int>;

// Correspondences from the images alone, for the methods that recover the motion themselves:
// SIFT descriptors matched both ways with Lowe's ratio test, kept when each is the other's best
// (the mutual check), then gated by a robust fundamental matrix (MAGSAC++) on the undistorted
// pixels, so that what no rigid motion explains is dropped. Rejects: ratio, not_mutual, fundamental;
// `keypoints1`: every keypoint detected in frame 1.
struct UnguidedMatchingOptions {
  int max_features = 4000;
  double contrast_threshold = 0.01;  // SIFT's (OpenCV's default 0.04 finds little in a backlit canopy)
  double ratio = 0.8;
  double fundamental_threshold_px = 1.0;  // MAGSAC++'s largest inlier distance
  // Then, as COLMAP's guided matching: the motion that the fundamental matrix implies (E = KᵀFK,
  // unit baseline) guides a search of frame 1's corners as GuidedMatches does, over the depths its
  // inliers span, so the methods get as many matches as the images support.
  bool densify = true;
  int min_seed_matches = 15;  // fewer inliers than this: no matches (too few to trust)
  void Visit(core::FieldVisitor& v);
};
// `essential`: the gate's fundamental matrix in ideal normalized coordinates, E = KᵀFK
// (x2ᵀ E x1 = 0), zero where there is none.
std::vector<Match> UnguidedMatches(const core::Image& frame1, const core::Image& frame2, const core::CameraModel& camera,
                                   const UnguidedMatchingOptions& options, RejectCounts* rejects = nullptr,
                                   std::vector<Eigen::Vector2d>* keypoints1 = nullptr, Eigen::Matrix3d* essential = nullptr);

// The dominant flow is the component-wise median of p2 − p1; a match is kept when its flow lies
// within max(min_px, k · median deviation) of it.
std::vector<char> DominantFlowInliers(const std::vector<Match>& matches, double k = 3.0, double min_px = 3.0);

}  // namespace grove::algos
