// Two-view bundle adjustment (Ceres): the pair's points and the second camera's rotation and
// direction of travel refined together by minimising the reprojection error in both views (a
// Huber loss in px), the first camera held as the gauge and the baseline kept at its reported
// length (two views cannot tell the scale). The state of the art beside the dissertation's
// one-correspondence-at-a-time Plücker triangulation, started from it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/pose.h"

namespace grove::algos {

struct BundleAdjustOptions {
  double huber_px = 1.0;     // where the loss turns linear
  double focal_px = 1000.0;  // converts normalized residuals to px (the camera's fx)
  int max_iterations = 30;
  bool refine_pose = true;  // false: points only, poses as reported
};

struct BundleAdjustResult {
  bool ok = false;                      // false: the solver failed or the problem was empty
  std::vector<Eigen::Vector3d> points;  // world frame, one per input (valid where in_front)
  std::vector<char> in_front;           // in front of both cameras after the refinement
  core::Rigid3d world_from_camera2;     // refined
  double initial_rms_px = 0.0, final_rms_px = 0.0;
  int iterations = 0;
};

// `xn1`, `xn2`: ideal normalized coordinates; `points`: the starting points (world frame).
BundleAdjustResult BundleAdjustPair(const core::Rigid3d& world_from_camera1, const core::Rigid3d& world_from_camera2,
                                    const std::vector<Eigen::Vector2d>& xn1, const std::vector<Eigen::Vector2d>& xn2,
                                    const std::vector<Eigen::Vector3d>& points, const BundleAdjustOptions& options);

}  // namespace grove::algos
