#include "sensors/camera_recorder.h"

#include "core/recording.h"

namespace grove::sensors {

CameraRecorder::CameraRecorder(std::filesystem::path run_dir, const core::CameraModel& model)
    : dir_(std::move(run_dir)), model_(model) {}

CameraRecorder::~CameraRecorder() {
  if (writing_.valid()) writing_.wait();
}

void CameraRecorder::Add(int index, double t_s, CameraFrame frame, const core::Rigid3d& true_pose,
                         const core::Rigid3d& reported_pose) {
  WaitForWriting();  // one frame in flight
  true_poses_.push_back({t_s, true_pose});
  reported_poses_.push_back({t_s, reported_pose});
  writing_ = std::async(std::launch::async, [this, index, frame = std::move(frame)] {
    namespace files = core::files;
    core::WriteFrameImage(dir_, files::kCameraFrame, index, frame.rgb);
    core::WriteFrameImage(dir_, files::kTrueDepth, index, DepthToMillimetres(frame.depth_m, model_.width, model_.height));
    core::WriteFrameImage(dir_, files::kTrueIdImage, index, IdsToRgba(frame.ids, model_.width, model_.height));
  });
}

void CameraRecorder::WaitForWriting() {
  if (writing_.valid()) writing_.get();
}

void CameraRecorder::Finish() {
  WaitForWriting();
  core::WriteIntrinsics(dir_, model_);
  core::WritePoses(dir_, core::files::kCameraPoses, "world_from_camera as the robot reports it", reported_poses_);
  core::WritePoses(dir_, core::files::kTrueCameraPoses, "true world_from_camera per frame", true_poses_);
}

}  // namespace grove::sensors
