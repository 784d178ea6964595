#include "app/scan_pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/pose.h"
#include "sim/recorders.h"

namespace grove::app {

void ScanOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Real("start_x_m", start_x_m, -10000.0, 10000.0);
  v.Real("start_y_m", start_y_m, -10000.0, 10000.0);
  v.Real("start_z_m", start_z_m, 0.0, 100.0);
  v.Real("yaw_deg", yaw_deg, -360.0, 360.0);
  v.Real("speed_mps", speed_mps, 0.0, 30.0);
  v.Real("duration_s", duration_s, 0.0, 3600.0);
  v.Boolean("camera", camera);
}

void ScanOptions::Validate() const {
  core::ValidateOptions(*this, "scan");
}

ScanSummary RunScanPass(const ScanOptions& scan, const sensors::SensorOptions& sensors, const scenes::Grove& grove,
                        std::uint64_t seed, const std::filesystem::path& run_dir) {
  scan.Validate();
  const double yaw = core::Radians(scan.yaw_deg);
  const Eigen::Vector3d start(scan.start_x_m, scan.start_y_m, scan.start_z_m);
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const core::PoseAtTime world_from_ladar = [&](double t) {
    return core::Rigid3d::FromRollPitchYaw(0.0, 0.0, yaw, start + scan.speed_mps * t * heading);
  };
  ScanSummary summary;
  summary.ladar = sim::RecordLadar(sensors.ladar, grove, seed, world_from_ladar, scan.duration_s, run_dir);
  summary.fixes = sim::RecordGps(
      sensors.gps, grove, seed, [&](double t) { return world_from_ladar(t).translation; }, scan.duration_s, run_dir);
  sim::WritePoseTrack(run_dir, core::files::kTrueVehiclePath, "true carrier path (the ladar)", world_from_ladar, scan.duration_s,
                      0.05);
  if (scan.camera) {  // looking left of the travel, reported exactly
    const auto camera_at = [&](double t) {
      return core::WorldFromCameraLooking(world_from_ladar(t).translation, 0.0, 0.0, yaw + std::numbers::pi / 2);
    };
    summary.frames = sim::RecordCamera(sensors.camera, grove, seed, sim::ScheduleTimes(sensors.camera.fps, scan.duration_s),
                                       camera_at, nullptr, run_dir);
  }
  return summary;
}

void RenderStills(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                  const std::vector<core::Rigid3d>& world_from_camera, const std::filesystem::path& run_dir) {
  // Stills 1/fps apart, the camera standing still at each (so no blur), reported exactly.
  std::vector<double> times;
  for (size_t i = 0; i < world_from_camera.size(); ++i) times.push_back(i / camera.fps);
  const auto pose_at = [&](double t) {
    const long i = std::clamp(std::lround(t * camera.fps), 0L, static_cast<long>(world_from_camera.size()) - 1);
    return world_from_camera[static_cast<size_t>(i)];
  };
  sim::RecordCamera(camera, grove, seed, times, pose_at, nullptr, run_dir);
}

}  // namespace grove::app
