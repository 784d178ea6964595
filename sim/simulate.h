// The simulation loop: the platform moves on a fixed-step clock, each sensor samples the true
// pose on its own schedule, and everything is written to the run folder as DESIGN.md's
// Recording (the robot's view) beside truth/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/progress.h"
#include "core/recording.h"
#include "scenes/grove.h"
#include "sensors/sensor_options.h"
#include "sim/platform_options.h"

namespace grove::sim {

// Scans [first, end) of a drive.
struct ScanRange {
  int first = 0, end = 0;
};

// One shard of a vehicle's drive (`grove run --shard`): of its alleys in driving order, the k-th
// of `count` even groups; the LADAR records the scans taken while the vehicle is nearest those
// alleys (the turns between two split at half way), the rest of the Recording in full.
struct Shard {
  int index = 0, count = 1;
};

struct SimulationInputs {
  const scenes::Grove* grove = nullptr;
  PlatformOptions platform;
  sensors::SensorOptions sensors;
  std::uint64_t seed = 1;
  double step_s = 0.01;  // the clock
  // Hears (what, done, total) as frames are rendered; optional.
  core::ProgressFn progress;
  Shard shard;  // a vehicle's; {0, 1}: the whole drive
};

struct LadarCounts {
  int scans = 0;
  long beams = 0;
  long returns = 0;  // beams that hit something within range
};

struct SimulationSummary {
  double simulated_s = 0.0;
  ScanRange ladar_scans;  // which of the drive's scans the LADAR recorded
  int frames = 0;
  LadarCounts ladar;
  int fixes = 0;
  int shots_planned = 0;
  int shots_added = 0;  // of those, put between grid points so that no move exceeds max_step_in
  int shots_unreachable = 0;
  double camera_s = 0.0, ladar_s = 0.0, gps_s = 0.0, platform_s = 0.0;  // wall time per part
};

// A sensor's pose on its carrier (the scenario's *_mount keys): carrier_from_sensor, turned by
// roll, pitch and yaw about x, y, z (a LADAR; the arm's camera site on its flange).
core::Rigid3d SensorMount(const MountOptions& m);
// A carrier-mounted camera's carrier_from_camera: zero angles look along the carrier's x, level.
core::Rigid3d CameraMount(const MountOptions& m);

// Runs the platform of inputs.platform (not "none") into `run_dir`.
SimulationSummary Simulate(const SimulationInputs& inputs, const std::filesystem::path& run_dir);

// The reported pose: true ⊕ (a bias drawn once per run from the seed's "sim.reported_pose.bias"
// stream, then noise drawn per frame).
class ReportedPoseModel {
 public:
  ReportedPoseModel(const ReportedPoseErrorOptions& options, std::uint64_t seed);
  core::Rigid3d Report(const core::Rigid3d& true_world_from_camera, std::uint64_t frame) const;
  // What the robot states of its per-frame error (camera/pose_uncertainty.yaml), σ per axis: a
  // ball of radius r has r/√5; the bias is not stated.
  core::PoseUncertainty Stated() const;

 private:
  ReportedPoseErrorOptions options_;
  std::uint64_t seed_;
  core::Rigid3d bias_;  // applied in the camera frame
};

}  // namespace grove::sim
