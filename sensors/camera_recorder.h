// Writes camera frames into a run folder (core/recording.h): camera/NNNNNN.png,
// camera/intrinsics.yaml, camera/poses.tum (as reported), truth/depth/, truth/ids/ and
// truth/camera_poses.tum. A frame's three PNGs are encoded and written on a thread of the
// recorder's own while the caller renders the next frame.
#pragma once

#include <filesystem>
#include <future>
#include <vector>

#include "core/camera_model.h"
#include "core/pose.h"
#include "core/tum.h"
#include "sensors/camera.h"

namespace grove::sensors {

class CameraRecorder {
 public:
  CameraRecorder(std::filesystem::path run_dir, const core::CameraModel& model);
  ~CameraRecorder();  // waits for the frame being written; drops what it threw
  CameraRecorder(const CameraRecorder&) = delete;
  CameraRecorder& operator=(const CameraRecorder&) = delete;

  // Frame files for frame `index` (numbered from 0) taken at `t_s`, written after the call
  // returns; rethrows what writing the frame before it threw.
  void Add(int index, double t_s, CameraFrame frame, const core::Rigid3d& true_world_from_camera,
           const core::Rigid3d& reported_world_from_camera);
  // Waits for every frame's files (rethrowing what writing them threw), then writes the pose
  // files and intrinsics.yaml.
  void Finish();

 private:
  std::filesystem::path dir_;
  core::CameraModel model_;
  std::vector<core::StampedPose> true_poses_, reported_poses_;
  void WaitForWriting();       // rethrows what writing the frame in flight threw
  std::future<void> writing_;  // the frame whose files are being written
};

}  // namespace grove::sensors
