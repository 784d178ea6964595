// Reconstruction of a camera Recording pair by pair (frame k with k + 1), by every method side by
// side: the dissertation's Plücker lines and 8-point algorithm, and OpenCV's DLT and 5-point.
// Reads only what the robot logged: frames, intrinsics, reported poses.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "algos/features/guided_matching.h"
#include "algos/features/matching.h"
#include "core/progress.h"
#include "core/config.h"
#include "core/reconstruction.h"
#include "core/recording.h"

namespace grove::algos {

// Where each method's correspondences come from. per_method, the real front end: guided matching
// (the reported motion predicts where a corner can go) for the methods given that motion —
// Plücker, DLT, bundle adjustment — and unguided matching (the images alone) for those that
// recover it — the 8-point algorithm and the 5-point. guided, unguided: every method the same
// matches (the shared control). harris, sift, orb, akaze: the earlier detect-and-track front end
// with the dissertation's dominant-flow rule. truth: matches from the caller (the control).
enum class FrontEnd { kPerMethod, kGuided, kUnguided, kHarris, kSift, kOrb, kAkaze, kTruth };
constexpr std::array<std::string_view, 8> ChoiceNames(FrontEnd) {
  return {"per_method", "guided", "unguided", "harris", "sift", "orb", "akaze", "truth"};
}

enum class PixelNoise { kGaussian, kUniform };
constexpr std::array<std::string_view, 2> ChoiceNames(PixelNoise) {
  return {"gaussian", "uniform"};
}

struct ReconstructOptions {
  bool enabled = false;
  FrontEnd features = FrontEnd::kPerMethod;
  GuidedMatchingOptions guided;
  UnguidedMatchingOptions unguided;
  double pixel_noise_px = 0.0;                     // noise added to the matched feature coordinates: σ, or the
  PixelNoise pixel_noise = PixelNoise::kGaussian;  // half-width for uniform (the dissertation's ±4 px)
  bool integer_pixels = false;                     // round feature coordinates (the dissertation's experiment)
  bool mask_sky = true;                            // no corners on or beside the sky (Harris and guided)
  // The RANSAC variants' inlier threshold (Sampson distance): this, or 3σ of the added pixel
  // noise where that is larger, so that the threshold follows the noise.
  double ransac_threshold_px = 1.0;
  // The 8-point variants refuse a pair that a homography explains as well (GRIC); false: the
  // algorithm as the dissertation ran it, which has no such check.
  bool eight_point_model_selection = true;
  int max_pairs = 0;  // 0: every consecutive pair
  // At most this many of each pair's matches for the pair methods (a random subset, the same for
  // every method of a front end): the correspondences-per-pair experiment; 0: all. Tracks keep all.
  int max_matches_per_pair = 0;
  int truth_grid_px = 12;  // features: truth — candidate pixels on a grid this fine
  // features: harris — track one managed point set through the sequence (the dissertation's
  // interest-point manager, Fig 8-3) instead of detecting afresh in every pair.
  bool manage_points = false;
  double max_reprojection_px = 4.84;  // manage_points: its removal threshold (0.015 in on the CCD)
  double surface_cell_m = 0.02;       // each method's vertices resampled on a grid (Fig 8-29); 0: none
  bool bundle_adjust = true;          // also bundle_adjusted: Ceres from the Plücker points
  // Bundle adjustment drops the points whose reprojection in either view stays above this after
  // the solve (counted as reprojection_above_bound), or above 3σ of the added noise where larger.
  double ba_max_reprojection_px = 2.0;
  bool truth_control = false;  // also every method on the truth correspondences (recon_control)
  // Also plucker_tracks: the guided matches chained through the interest-point manager (Fig 8-3)
  // from frame to frame, each track triangulated from all its views (N Plücker lines). The
  // guided matcher then searches the followed points and the manager's new corners.
  bool tracks = false;
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

// σ per axis of the noise the experiment adds to the feature coordinates (px): the Gaussian's σ,
// or a uniform ±h's h/√3; 0 without noise.
double AddedNoiseSigmaPx(const ReconstructOptions& options);

// The front end whose matches `method` gets: `features`, or under per_method guided for the
// methods given the reported motion (plucker, plucker_tracks, dlt, bundle_adjusted) and unguided
// for those that recover it.
FrontEnd FrontEndOf(const ReconstructOptions& options, std::string_view method);

// The matcher's detector: the detect-and-track front end's own, else harris (where the guided and
// unguided matchers start).
Detector DetectorOf(FrontEnd front_end);

// Where pair k's correspondences (frame k with k + 1) come from when they are not matched here:
// the truth-correspondence control is wired in by the app, since algos never read truth/.
using PairMatcher = std::function<std::vector<Match>(int k, const core::Image& frame_k, const core::Image& frame_k1)>;

// One front end's output for pair k, for scoring the matcher on its own.
struct FrontEndPair {
  int frame = 0;                         // k: the pair is frame k with k + 1
  std::vector<Eigen::Vector2d> corners;  // what it tried to match in frame k (empty where unknown)
  std::vector<Match> matches;            // what it accepted
  RejectCounts rejects;
};

struct Reconstruction {
  // Keys: plucker, dlt, eight_point, eight_point_ransac, opencv_5pt (and bundle_adjusted,
  // plucker_tracks). Each
  // vertex is tied to its pixels in its pair; `matches` names the front end it was given.
  std::map<std::string, core::MethodResult> methods;
  std::map<std::string, std::vector<FrontEndPair>> front_ends;  // by front end, pair by pair
  std::map<std::string, int> interest_point_events;             // with manage_points, by event
  // Wall seconds (not deterministic, so never in metrics.json): each front end's matching and
  // delivery, and each method's own solve (bundle_adjusted's after Plücker's).
  std::map<std::string, double> matching_seconds, solve_seconds;
};

// `matcher` replaces the front end (required for features: truth); `progress` hears of each
// pair before it is matched (pairs done, pairs in all).
Reconstruction ReconstructPairs(const core::CameraRecording& recording, const ReconstructOptions& options, std::uint64_t seed,
                                const PairMatcher& matcher = {}, const core::ProgressFn& progress = {});

}  // namespace grove::algos
