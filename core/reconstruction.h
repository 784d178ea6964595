// What a reconstruction method hands to scoring: vertices tied to the pixel they came from.
// Vocabulary shared by algos/ (which makes them) and eval/ (which scores them against truth).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace grove::core {

struct ReconstructedPoint {
  int frame = 0;                                   // the frame the pixel belongs to
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero(); // as delivered (distorted)
  Eigen::Vector3d world = Eigen::Vector3d::Zero(); // the estimate, world frame
};

struct MethodResult {
  std::vector<ReconstructedPoint> points;
  int attempted = 0;                    // correspondences offered to the method
  std::map<std::string, int> failures;  // by cause, e.g. near_parallel, degenerate
};

}  // namespace grove::core
