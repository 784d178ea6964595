// Reconstruction of a camera Recording pair by pair (frame k with k + 1), by every method side by
// side: the dissertation's Plücker lines and 8-point algorithm, and OpenCV's DLT and 5-point.
// Reads only what the robot logged: frames, intrinsics, reported poses.
#pragma once

#include <Eigen/Core>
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
  std::string features = "sift";       // harris, sift, orb, akaze
  double pixel_noise_px = 0.0;         // Gaussian noise added to the matched feature coordinates
  bool integer_pixels = false;         // round feature coordinates (the dissertation's experiment)
  double ransac_threshold_px = 1.0;    // Sampson distance for the RANSAC variants
  int max_pairs = 0;                   // 0: every consecutive pair
  void Visit(core::FieldVisitor& v);
};

// Keys: plucker, dlt, eight_point, eight_point_ransac, opencv_5pt. Each vertex is tied to its
// pixel in its pair's first frame.
std::map<std::string, core::MethodResult> ReconstructPairs(const core::CameraRecording& recording,
                                                      const ReconstructOptions& options, std::uint64_t seed);

}  // namespace grove::algos
