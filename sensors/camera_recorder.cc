#include "sensors/camera_recorder.h"

#include <cstdio>

#include "core/recording.h"
#include "core/file_io.h"
#include "core/tum.h"

namespace grove::sensors {
namespace {

std::string FrameName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", index);
  return name;
}

}  // namespace

CameraRecorder::CameraRecorder(std::filesystem::path run_dir, const core::CameraModel& model)
    : dir_(std::move(run_dir)), model_(model) {
  true_poses_ = "# true world_from_camera per frame: t tx ty tz qx qy qz qw\n";
  reported_poses_ = "# world_from_camera as the robot reports it: t tx ty tz qx qy qz qw\n";
}

CameraRecorder::~CameraRecorder() {
  if (writing_.valid()) writing_.wait();
}

void CameraRecorder::Add(int index, double t_s, CameraFrame frame, const core::Rigid3d& true_pose,
                         const core::Rigid3d& reported_pose) {
  WaitForWriting();  // one frame in flight
  true_poses_ += core::TumLine(t_s, true_pose);
  reported_poses_ += core::TumLine(t_s, reported_pose);
  writing_ = std::async(std::launch::async, [this, name = FrameName(index), frame = std::move(frame)] {
    core::WriteFileAtomic(dir_ / "camera" / name, core::EncodePng(frame.rgb));
    core::WriteFileAtomic(dir_ / "truth/depth" / name,
                          core::EncodePng(DepthToMillimetres(frame.depth_m, model_.width, model_.height)));
    core::WriteFileAtomic(dir_ / "truth/ids" / name, core::EncodePng(IdsToRgba(frame.ids, model_.width, model_.height)));
  });
}

void CameraRecorder::WaitForWriting() {
  if (writing_.valid()) writing_.get();
}

void CameraRecorder::Finish() {
  WaitForWriting();
  core::WriteFileAtomic(dir_ / "camera/intrinsics.yaml", core::IntrinsicsYaml(model_));
  core::WriteFileAtomic(dir_ / "camera/poses.tum", reported_poses_);
  core::WriteFileAtomic(dir_ / "truth/camera_poses.tum", true_poses_);
}

}  // namespace grove::sensors
