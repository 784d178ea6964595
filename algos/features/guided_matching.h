// Correspondences between two frames whose relative motion the robot reports (the harvest arm's
// stop-and-shoot pairs): each corner of frame 1 can only be seen in frame 2 on the segment of its
// epipolar curve between the scene's near and far depth. The segment (widened by what the stated
// pose uncertainty allows) is searched by normalized cross-correlation, the best unambiguous peak
// refined by Lucas–Kanade, then kept only when tracking it back lands on the corner again
// (forward–backward) and it lies within the epipolar gate that the pose uncertainty and the
// refinement's own error allow. Occlusion edges are handled from the images alone: a corner on a
// leaf's silhouette correlates poorly, is ambiguous, or does not track back.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "algos/features/matching.h"
#include "core/camera_model.h"
#include "core/config.h"
#include "core/png.h"
#include "core/pose.h"
#include "core/reconstruction.h"
#include "core/recording.h"

namespace grove::algos {

struct GuidedMatchingOptions {
  // The corners searched for: Shi–Tomasi (or Harris) corners of frame 1.
  int max_corners = 3000;
  double corner_quality = 0.005;  // relative to the strongest
  double corner_min_distance_px = 6.0;
  bool harris = false;   // Harris' response instead of the smallest eigenvalue
  double near_m = 0.15;  // the scene's depth range in front of the first camera
  double far_m = 5.0;
  int patch_px = 11;         // NCC template side (odd)
  double min_ncc = 0.8;      // the peak's correlation
  double uniqueness = 0.05;  // the best peak farther than peak_separation_px must be this much lower
  double peak_separation_px = 3.0;
  int lk_window_px = 15;
  double max_refinement_px = 3.0;  // Lucas–Kanade may move the NCC peak this far
  double max_forward_backward_px = 0.5;
  // A patch that straddles a depth edge matches on one side only: after the refinement, the RMS
  // residual of each quadrant of the patch (gain and offset matched) may exceed the pair's median
  // patch residual at most this many times.
  double max_quadrant_residual = 2.5;
  double match_sigma_px = 0.5;  // σ of a refined match's own error (the gate's floor)
  double gate_sigmas = 3.0;     // the epipolar gate's half-width in σ
  double max_band_px = 24.0;    // the search band's half-width across the curve is capped here
  int threads = 0;              // for the corners' searches; 0: every core (results do not depend on it)
  void Visit(core::FieldVisitor& v);
};

// Half-width (px) of the epipolar gate for a point at `depth_m`: gate_sigmas · √(σ_match² +
// (fx·√2·σ_position / depth)² + (fx·√2·σ_rotation)²), the √2 because both poses of the pair carry
// the per-frame error.
double EpipolarGatePx(const GuidedMatchingOptions& options, const core::PoseUncertainty& sigma, double fx, double depth_m);

// The corners of `frame` that GuidedMatches searches for (off the sky and its margin, as
// DetectCorners' options say).
std::vector<Eigen::Vector2d> GuidedCorners(const core::Image& frame, const GuidedMatchingOptions& options,
                                           const MatchingOptions& sky);

// Frames as RGB8 or grey images of the camera's size; `corners` in frame 1's delivered pixels.
// Rejects by cause: outside_segment, low_ncc, ambiguous, lost_by_lk, refinement_jump,
// forward_backward, depth_edge, epipolar_gate. `corner_of_match`, when given: the index in
// `corners` of each match (what chains matches into tracks).
std::vector<core::PixelMatch> GuidedMatches(const core::Image& frame1, const core::Image& frame2, const core::CameraModel& camera,
                                            const core::Rigid3d& world_from_1, const core::Rigid3d& world_from_2,
                                            const core::PoseUncertainty& sigma, const std::vector<Eigen::Vector2d>& corners,
                                            const GuidedMatchingOptions& options, RejectCounts* rejects = nullptr,
                                            std::vector<size_t>* corner_of_match = nullptr);

}  // namespace grove::algos
