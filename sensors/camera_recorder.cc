#include "sensors/camera_recorder.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "core/config.h"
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

std::string IntrinsicsYaml(const core::CameraModel& m) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << "pinhole with Bouguet (OpenCV) distortion";
  out << YAML::Key << "width" << YAML::Value << m.width << YAML::Key << "height" << YAML::Value << m.height;
  for (const auto& [key, value] : {std::pair{"fx", m.fx}, {"fy", m.fy}, {"cx", m.cx}, {"cy", m.cy}, {"skew", m.skew}}) {
    out << YAML::Key << key << YAML::Value << core::FormatReal(value);
  }
  out << YAML::Key << "distortion" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double k : m.distortion) out << core::FormatReal(k);
  out << YAML::EndSeq << YAML::Comment("k1 k2 p1 p2 k3");
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

CameraRecorder::CameraRecorder(std::filesystem::path run_dir, const core::CameraModel& model)
    : dir_(std::move(run_dir)), model_(model) {
  true_poses_ = "# true world_from_camera per frame: t tx ty tz qx qy qz qw\n";
  reported_poses_ = "# world_from_camera as the robot reports it: t tx ty tz qx qy qz qw\n";
}

void CameraRecorder::Add(int index, double t_s, const CameraFrame& frame, const core::Rigid3d& true_pose,
                         const core::Rigid3d& reported_pose) {
  const std::string name = FrameName(index);
  core::WriteFileAtomic(dir_ / "camera" / name, core::EncodePng(frame.rgb));
  core::WriteFileAtomic(dir_ / "truth/depth" / name, core::EncodePng(DepthToMillimetres(frame.depth_m, model_.width, model_.height)));
  core::WriteFileAtomic(dir_ / "truth/ids" / name, core::EncodePng(IdsToRgba(frame.ids, model_.width, model_.height)));
  true_poses_ += core::TumLine(t_s, true_pose);
  reported_poses_ += core::TumLine(t_s, reported_pose);
}

void CameraRecorder::Finish() const {
  core::WriteFileAtomic(dir_ / "camera/intrinsics.yaml", IntrinsicsYaml(model_));
  core::WriteFileAtomic(dir_ / "camera/poses.tum", reported_poses_);
  core::WriteFileAtomic(dir_ / "truth/camera_poses.tum", true_poses_);
}

}  // namespace grove::sensors
