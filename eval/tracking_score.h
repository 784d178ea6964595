// Scoring trackers against the true motion of each feature: the world point under its first
// sub-pixel position, at the depth of the front-most surface within a pixel (a corner on a
// silhouette is the front leaf's), carried with its body (a swaying occluder moves), projected
// into every later frame with its visibility there. Per tracker: endpoint error (px) over every
// tracked frame, its growth with a track's age, the drift at the end of each track, feature
// lifetimes, and how many occluded frames a feature was held through within 3 px.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/camera_truth.h"

namespace grove::eval {

struct TrackToScore {
  int first_frame = 0;
  std::vector<Eigen::Vector2d> positions;  // one per frame from first_frame
};

// A feature's truth: the world point under its first sub-pixel position, on the front-most
// surface within a pixel, and that surface's id (so a swaying occluder's point moves with it).
struct TrueFeature {
  int first_frame = 0;
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
  std::uint32_t id = 0;
};
std::optional<TrueFeature> TrueFeatureAt(CameraTruth& truth, int frame, const Eigen::Vector2d& pixel);
// Where that point is in `frame` and whether it is visible there (nullopt: outside the image).
std::optional<TrueProjection> TrueFeatureIn(CameraTruth& truth, const TrueFeature& feature, int frame);

struct TrackingScore {
  int features = 0;  // tracks scored (their first pixel sees a surface)
  int no_truth = 0;  // tracks that start on the sky
  // Errors over every (feature, frame) with the point in view and visible; absent without one.
  std::optional<double> endpoint_error_px;  // mean
  std::optional<double> median_error_px;
  std::optional<double> p95_error_px;
  std::optional<double> drift_px;  // mean error at each track's last scored frame
  // Growth with age: the least-squares slope of those errors against the frames since each
  // track's start (px per frame), pooled over the tracks, so which tracks live long mixes in
  // with accumulation; absent with fewer than two ages.
  std::optional<double> error_growth_px_per_frame;
  double mean_lifetime_frames = 0.0;
  int occluded_frames = 0;             // (feature, frame) pairs where the point is hidden
  int held_through_occlusion = 0;      // … and the tracker's estimate is within 3 px of it
  int hidden_by_occluder = 0;          // occluded frames where a swaying occluder is what hides it
  int held_through_occluder = 0;       // … and the estimate is within 3 px
  int on_occluder = 0;                 // tracks that start on a swaying occluder (scored as it moves)
  std::vector<int> lifetimes;          // per track, frames alive (the Fig 6-1 histogram)
  std::map<std::string, int> rejects;  // the tracker's gated measurements by cause (set by the caller)
  // Mean endpoint error k frames after a track's start (k = index) and its sample count; an age
  // no track reached has no error (nullopt), not 0.
  std::vector<std::optional<double>> error_by_age;
  std::vector<int> samples_by_age;
};

TrackingScore ScoreTracks(const std::vector<TrackToScore>& tracks, CameraTruth& truth);

}  // namespace grove::eval
