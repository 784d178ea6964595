// Checks of a georeferenced point cloud that need no truth, so that a real log and a simulated one
// can be judged side by side: how flat the fitted ground is, how upright the trunks stand, and how
// well the path's passes over the same trees — and the log's first and second half by time — agree
// where they see the same surfaces: the numbers that tell whether the GNSS/LiDAR fusion works (a
// wrong offset, heading or clock shears the passes and the halves apart).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace grove::eval {

struct CloudCheckOptions {
  double ground_band_m = 0.15;  // a ground point lies within ±this of the fitted plane
  // Off for a line scanner: its scans lie farther apart along the travel than a trunk is thick, so
  // any face's profile in one scan would pass for a trunk.
  bool trunks = true;
  // Trunks: the returns between these heights above the ground, grouped by touching cells of a
  // horizontal grid; a group that is narrow (every return within max_radius of its centre) and
  // tall (spanning min_span) is a trunk, its axis the least-squares line of x and y over z.
  double trunk_low_m = 0.2, trunk_high_m = 0.8;
  double trunk_cell_m = 0.04;
  int trunk_min_points = 20;
  double trunk_max_radius_m = 0.2;
  double trunk_min_span_m = 0.3;
};

struct CloudChecks {
  int ground_points = 0;  // within ±band of the fitted plane
  // Their RMS distance to it, and its normal against the vertical: none without a ground point
  // (the plane was not seen, not level).
  std::optional<double> ground_rms_m, ground_tilt_deg;
  std::optional<double> path_above_ground_m;  // the sensor path's median height over the plane
  std::optional<int> trunks;                  // trunks found (none when not looked for)
  std::optional<double> trunk_tilt_deg;       // median of their axes' angle to the vertical (z)
  int compared_points = 0;                    // of the first half, with a surface of the second half near
  std::optional<double> halves_agreement_m;   // median point-to-surface distance; none when < 50
  int passes = 0;                             // passes of the path (see SplitPasses) that hold returns
  int pass_compared_points = 0;               // of every pass, with a surface of another pass near
  std::optional<double> pass_agreement_m;     // median point-to-surface distance between passes
};

// A pass: a stretch of the path in one direction, as a span of time.
struct Pass {
  double t0_s = 0.0, t1_s = 0.0;
};

// The passes of a path given as timed positions: the stretches that keep within 60° of the
// heading they began with and are at least min_length_m long; the turns between belong to none.
// A path that moves but has no such stretch is one pass; one that stands still has none.
std::vector<Pass> SplitPasses(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& xyz, double min_length_m = 5.0);

// `points` with their times; the ground plane as normal · p = d (unit normal); the path's passes
// (two or more give the pass agreement: how well the passes over the same trees agree).
CloudChecks CheckCloud(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& times,
                       const Eigen::Vector3d& ground_normal, double ground_d, const CloudCheckOptions& options = {},
                       const std::vector<Pass>& passes = {});

// The median signed height of `points` over the plane normal · p = d (its normal turned up);
// none for no points.
std::optional<double> MedianHeightAbove(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal, double d);

// The trunks of `points` (see CloudCheckOptions): each one's tilt from the vertical (deg), in the
// order of their first grid cell (by x, then y).
std::vector<double> TrunkTilts(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& ground_normal, double ground_d,
                               const CloudCheckOptions& options = {});

}  // namespace grove::eval
