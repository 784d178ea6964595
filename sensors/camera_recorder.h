// Writes camera frames into a run folder as DESIGN.md lays them out: camera/NNNNNN.png,
// camera/intrinsics.yaml, camera/poses.tum (as reported), truth/depth/, truth/ids/ and
// truth/camera_poses.tum.
#pragma once

#include <filesystem>
#include <string>

#include "core/camera_model.h"
#include "core/pose.h"
#include "sensors/camera.h"

namespace grove::sensors {

class CameraRecorder {
 public:
  CameraRecorder(std::filesystem::path run_dir, const core::CameraModel& model);
  // Frame files for frame `index` (numbered from 0) taken at `t_s`.
  void Add(int index, double t_s, const CameraFrame& frame, const core::Rigid3d& true_world_from_camera,
           const core::Rigid3d& reported_world_from_camera);
  // The pose files and intrinsics.yaml.
  void Finish() const;

 private:
  std::filesystem::path dir_;
  core::CameraModel model_;
  std::string true_poses_, reported_poses_;
};

}  // namespace grove::sensors
