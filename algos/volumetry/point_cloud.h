// LADAR returns into the world (eq 9-4: each beam from the LADAR's pose on the GPS path at its own
// time), then the ground taken out: the dissertation's 20 cm height cut above a ground plane fitted
// by RANSAC to the lowest returns (a flat plane at z = 0 when too few returns look like ground).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algos/volumetry/gps_path.h"
#include "core/recording.h"

namespace grove::algos {

struct CloudPoint {
  Eigen::Vector3d world;
  double t_s = 0.0;
  int scan = 0, beam = 0;
};

// Every beam that returned (range below max_range_m). `spinning`: beams by azimuth and elevation
// about the LADAR's z (3D scanners); else the line scanner's angle from +y towards +z.
std::vector<CloudPoint> Georeference(const std::vector<core::LadarBeam>& beams, const GpsPath& path,
                                     const Eigen::Matrix3d& vehicle_from_ladar_rotation, double max_range_m, bool spinning);

// The ground as a plane n·p = d with n up. A line scanner on the axle that scans sideways and up
// never sees the ground: then the ground is where the LADAR's known mounting height puts it
// (the dissertation's flat grove), below the GPS path.
struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  int inliers = 0;  // returns within the RANSAC threshold (0: the default plane z = 0)
  double Height(const Eigen::Vector3d& p) const { return normal.dot(p) - d; }
};

struct GroundOptions {
  double cut_m = 0.2;  // the dissertation's height cut
  double ransac_threshold_m = 0.05;
  int ransac_iterations = 500;
  double max_tilt_deg = 15.0;  // planes steeper than this are not ground
  std::uint64_t seed = 1;
};

// RANSAC over the returns in the lowest 30 % of heights (of the whole cloud), refined by least
// squares on the inliers.
GroundPlane FitGround(const std::vector<CloudPoint>& cloud, const GroundOptions& options);

// The level plane `ladar_height_m` below the path's median height.
GroundPlane GroundBelowPath(const std::vector<double>& path_z, double ladar_height_m);

// The indices of the returns more than cut_m above the ground, in the cloud's order.
std::vector<int> AboveGround(const std::vector<CloudPoint>& cloud, const GroundPlane& ground, double cut_m);

}  // namespace grove::algos
