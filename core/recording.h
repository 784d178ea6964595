// Reading a Recording's sensor side — what a real robot would have logged — for the algorithms:
// the camera's intrinsics, frame files and reported poses. Never truth/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/camera_model.h"
#include "core/png.h"
#include "core/tum.h"

namespace grove::core {

// What the robot states about the error of each reported pose: σ per axis of the per-frame noise
// (a constant bias, unknown to the robot, is not stated). Zero where the log states nothing.
struct PoseUncertainty {
  double position_m = 0.0;
  double rotation_deg = 0.0;
};

struct CameraRecording {
  CameraModel intrinsics;                     // camera/intrinsics.yaml
  std::vector<std::filesystem::path> frames;  // camera/NNNNNN.png in order
  std::vector<StampedPose> reported_poses;    // camera/poses.tum, one per frame
  PoseUncertainty pose_uncertainty;           // camera/pose_uncertainty.yaml, when the log has one
};

// Throws InputError naming the file and key for a missing or malformed part.
CameraRecording LoadCameraRecording(const std::filesystem::path& run_dir);

// Frames [first, first + count) decoded (count 0: to the end; fewer where the Recording ends).
std::vector<Image> LoadFrames(const CameraRecording& recording, int first, int count);

// One row of ladar/scans.csv.
struct LadarBeam {
  double t_s = 0.0;
  int scan = 0, beam = 0;
  double angle_rad = 0.0, elevation_rad = 0.0, range_m = 0.0;
};

// ladar/scans.csv (t_s, scan, beam, angle_rad, range_m [, elevation_rad]). Throws InputError
// naming the file and line of a malformed row.
std::vector<LadarBeam> LoadLadarScans(const std::filesystem::path& file);
std::vector<LadarBeam> ParseLadarScans(const std::string& text, const std::string& file);

// camera/pose_uncertainty.yaml (position_sigma_m, rotation_sigma_deg): written by the simulated
// platform, read back here; InputError naming file, line and key for a missing, non-finite or
// negative value.
std::string PoseUncertaintyYaml(const PoseUncertainty& sigma);
PoseUncertainty ParsePoseUncertainty(const std::string& text, const std::string& file);

// camera/intrinsics.yaml: written by the camera, read back here.
std::string IntrinsicsYaml(const CameraModel& model);
CameraModel ReadIntrinsics(const std::filesystem::path& file);
CameraModel ParseIntrinsics(const std::string& text, const std::string& file);

}  // namespace grove::core
