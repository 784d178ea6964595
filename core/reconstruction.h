// What a reconstruction method hands to scoring: vertices tied to the pixel they came from.
// Vocabulary shared by algos/ (which makes them) and eval/ (which scores them against truth).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace grove::core {

// A correspondence between a frame and the next, in delivered (distorted) pixel coordinates.
struct PixelMatch {
  Eigen::Vector2d p1, p2;
};

struct ReconstructedPoint {
  int frame = 0;                                    // the pair's first frame (the second is frame + 1)
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // the feature as detected in `frame` (before any
  Eigen::Vector2d pixel2 = Eigen::Vector2d::Zero(); //   experiment noise) and its match in frame + 1
  Eigen::Vector3d world = Eigen::Vector3d::Zero();  // the estimate, world frame
};

struct MethodResult {
  std::vector<ReconstructedPoint> points;
  int attempted = 0;                    // correspondences offered to the method
  std::map<std::string, int> failures;  // by cause, e.g. near_parallel, degenerate
};

}  // namespace grove::core
