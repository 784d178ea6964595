// `grove scan` (and a scenario's scan: section): the LADAR and the GPS carried along a straight
// line at constant speed, without a platform's kinematics — a sensor's own test bench beside the
// simulated vehicle (sim/vehicle.h), which drives real alleys.
#pragma once

#include <filesystem>
#include <string>

#include "core/config.h"
#include "scenes/grove.h"
#include "sensors/sensor_options.h"
#include "sim/recorders.h"

namespace grove::app {

// The sensor carrier: ladar x along the travel direction, z up, from `start` at constant speed.
struct ScanOptions {
  bool enabled = false;  // `grove run` makes the pass only when true; `grove scan` always
  double start_x_m = -2.0;
  double start_y_m = -2.0;
  double start_z_m = 0.8;
  double yaw_deg = 0.0;    // travel direction, counter-clockwise from east (x)
  double speed_mps = 0.4;  // below 1 mile/h, as in the dissertation's field runs
  double duration_s = 10.0;
  bool camera = false;                // also frames at sensors.camera.fps, the camera looking left of the travel
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

struct ScanSummary {
  sim::LadarCounts ladar;
  int fixes = 0;
  int frames = 0;
};

// Writes ladar/scans.csv, gps/fixes.nmea, truth/ladar_clean.csv, truth/ladar_poses.tum,
// truth/vehicle_path.tum and, with scan.camera, the camera's files under `run_dir`.
ScanSummary RunScanPass(const ScanOptions& scan, const sensors::SensorOptions& sensors, const scenes::Grove& grove,
                        std::uint64_t seed, const std::filesystem::path& run_dir);

// Renders stills from the given true poses (the robot reports them exactly) into `run_dir`.
void RenderStills(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                  const std::vector<core::Rigid3d>& world_from_camera, const std::filesystem::path& run_dir);

}  // namespace grove::app
