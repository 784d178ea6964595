// The scouting vehicle: a front-steering car (bicycle kinematics) following an alley or a
// serpentine through every second alley by pure pursuit, on the simulation's fixed-step clock,
// with vertical vibration and roll/yaw sway.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "scenes/grove.h"
#include "sim/platform_options.h"
#include "sim/pose_track.h"

namespace grove::sim {

// The planned path's centre line, densely sampled (every 5 cm): straight alleys joined by
// semicircular turns at the headlands. Alley k runs along y = (k − ½) · row_spacing.
std::vector<Eigen::Vector2d> PlanVehiclePath(const VehicleOptions& options, const scenes::GroveOptions& grove);

// The true rear-axle path (world_from_vehicle: x forward, y left, z up) at `step_s`, with the
// vibration on top. Ends at the path's end or at options.duration_s.
PoseTrack DriveVehicle(const VehicleOptions& options, const std::vector<Eigen::Vector2d>& path, double step_s);

}  // namespace grove::sim
