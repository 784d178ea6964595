// Checks of a georeferenced point cloud that need no truth, so that a real log and a simulated one
// can be judged side by side: how flat the fitted ground is, and how well the log's first and
// second half (by time) agree where they see the same surfaces — the number that tells whether the
// GNSS/LiDAR fusion works (a wrong offset, heading or clock shears the halves apart).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace grove::eval {

struct CloudChecks {
  int ground_points = 0;            // within ±band of the fitted plane
  double ground_rms_m = 0.0;        // their RMS distance to it
  double ground_tilt_deg = 0.0;     // the plane's normal against the vertical
  int compared_points = 0;          // of the first half, with a surface of the second half near
  std::optional<double> halves_agreement_m;  // median point-to-surface distance; none when < 50
};

// `points` with their times; the ground plane as normal · p = d (unit normal).
CloudChecks CheckCloud(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& times,
                       const Eigen::Vector3d& ground_normal, double ground_d, double ground_band_m = 0.15);

}  // namespace grove::eval
