// The standard methods beside the dissertation's, from OpenCV: the 5-point essential matrix in
// RANSAC with recoverPose and triangulatePoints, and linear (DLT) triangulation from known poses.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/pose.h"

namespace grove::algos {

struct FivePointResult {
  bool ok = false;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // x2 = R x1 + T
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // scaled by the baseline (unit without)
  std::vector<char> inlier_mask;
  std::vector<Eigen::Vector3d> points_in_camera1;  // of the inliers kept by recoverPose; others zero
};

// cv::findEssentialMat (Nistér's 5-point, RANSAC, threshold in normalized units) then
// cv::recoverPose and cv::triangulatePoints. OpenCV's RANSAC draws from cv::theRNG(), reseeded
// from `seed` first so results repeat.
FivePointResult FivePointOpenCv(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2, double threshold,
                                std::optional<double> baseline_m, int seed = 1);

// cv::triangulatePoints from two known poses for many correspondences (normalized coordinates);
// nullopt where the homogeneous solution is at infinity.
std::vector<std::optional<Eigen::Vector3d>> TriangulateDlt(const core::Rigid3d& world_from_camera1,
                                                           const std::vector<Eigen::Vector2d>& xn1,
                                                           const core::Rigid3d& world_from_camera2,
                                                           const std::vector<Eigen::Vector2d>& xn2);

}  // namespace grove::algos
