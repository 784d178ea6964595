// Reading a Recording's sensor side — what a real robot would have logged — for the algorithms:
// the camera's intrinsics, frame files and reported poses. Never truth/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/camera_model.h"
#include "core/tum.h"

namespace grove::core {

struct CameraRecording {
  CameraModel intrinsics;                       // camera/intrinsics.yaml
  std::vector<std::filesystem::path> frames;    // camera/NNNNNN.png in order
  std::vector<StampedPose> reported_poses;      // camera/poses.tum, one per frame
};

// Throws InputError naming the file and key for a missing or malformed part.
CameraRecording LoadCameraRecording(const std::filesystem::path& run_dir);

// camera/intrinsics.yaml: written by the camera, read back here.
std::string IntrinsicsYaml(const CameraModel& model);
CameraModel ReadIntrinsics(const std::filesystem::path& file);

}  // namespace grove::core
