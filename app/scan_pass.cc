#include "app/scan_pass.h"

#include <cmath>
#include <numbers>

#include "core/file_io.h"
#include "core/tum.h"
#include "sensors/camera_recorder.h"
#include "sensors/embree_caster.h"
#include "sensors/ray_geometry.h"

namespace grove::app {
namespace {

// Frames from true poses, `frame_period_s` apart; the robot reports the true poses here.
void RenderFrames(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                  const std::vector<core::Rigid3d>& world_from_camera, double frame_period_s,
                  const std::filesystem::path& run_dir);

}  // namespace

void SensorsOptions::Visit(core::FieldVisitor& v) {
  v.Section("camera", [&](core::FieldVisitor& s) { camera.Visit(s); });
  v.Section("ladar", [&](core::FieldVisitor& s) { ladar.Visit(s); });
  v.Section("gps", [&](core::FieldVisitor& s) { gps.Visit(s); });
}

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

ScanSummary RunScanPass(const ScanOptions& scan, const SensorsOptions& sensors, const scenes::Grove& grove,
                        std::uint64_t seed, const std::filesystem::path& run_dir) {
  const double yaw = scan.yaw_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d start(scan.start_x_m, scan.start_y_m, scan.start_z_m);
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const sensors::PoseAtTime world_from_ladar = [&](double t) {
    return core::Rigid3d::FromRollPitchYaw(0.0, 0.0, yaw, start + scan.speed_mps * t * heading);
  };

  const sensors::RayGeometry geometry = sensors::RayGeometry::FromGrove(grove);
  const sensors::EmbreeCaster caster(geometry);
  ScanSummary summary;
  sensors::LadarRecorder recorder(sensors.ladar);
  summary.scans = static_cast<int>(std::floor(scan.duration_s * sensors.ladar.rate_hz + 1e-9));
  sensors::SimulateLadar(sensors.ladar, caster, seed, world_from_ladar, 0.0, summary.scans,
                         [&](std::span<const sensors::BeamRecord> beams) {
                           recorder.Add(beams, world_from_ladar(beams.front().t_s));
                           for (const auto& b : beams) summary.returns += b.id != 0;
                           summary.beams += static_cast<long>(beams.size());
                         });

  const core::LocalFrame frame(core::Geodetic{grove.options.origin.lat_deg, grove.options.origin.lon_deg,
                                              grove.options.origin.alt_m});
  const auto fixes = sensors::SimulateGps(
      sensors.gps, frame, [&](double t) { return world_from_ladar(t).translation; }, 0.0, scan.duration_s, seed);
  summary.fixes = static_cast<int>(fixes.size());

  std::string path = "# true carrier path (the ladar): t tx ty tz qx qy qz qw\n";
  for (long k = 0; k * 0.05 <= scan.duration_s + 1e-9; ++k) path += core::TumLine(k * 0.05, world_from_ladar(k * 0.05));

  core::WriteFileAtomic(run_dir / "ladar/scans.csv", recorder.scans_csv());
  core::WriteFileAtomic(run_dir / "truth/ladar_clean.csv", recorder.clean_csv());
  core::WriteFileAtomic(run_dir / "truth/ladar_poses.tum", recorder.poses_tum());
  core::WriteFileAtomic(run_dir / "gps/fixes.nmea", sensors::FormatNmea(fixes));
  core::WriteFileAtomic(run_dir / "truth/vehicle_path.tum", path);

  if (scan.camera) {
    std::vector<core::Rigid3d> poses;
    for (long k = 0; k / sensors.camera.fps <= scan.duration_s + 1e-9; ++k) {
      const core::Rigid3d carrier = world_from_ladar(k / sensors.camera.fps);
      poses.push_back(core::WorldFromCameraLooking(carrier.translation, 0.0, 0.0, yaw + std::numbers::pi / 2));
    }
    RenderFrames(sensors.camera, grove, seed, poses, 1.0 / sensors.camera.fps, run_dir);
    summary.frames = static_cast<int>(poses.size());
  }
  return summary;
}

namespace {

void RenderFrames(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                  const std::vector<core::Rigid3d>& world_from_camera, double frame_period_s,
                  const std::filesystem::path& run_dir) {
  sensors::CameraRenderer renderer(grove, camera);
  sensors::CameraRecorder recorder(run_dir, renderer.model());
  for (size_t i = 0; i < world_from_camera.size(); ++i) {
    const sensors::CameraFrame frame = renderer.Render(world_from_camera[i], seed, i);
    recorder.Add(static_cast<int>(i), i * frame_period_s, frame, world_from_camera[i], world_from_camera[i]);
  }
  recorder.Finish();
}

}  // namespace

void RenderStills(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                  const std::vector<core::Rigid3d>& world_from_camera, const std::filesystem::path& run_dir) {
  RenderFrames(camera, grove, seed, world_from_camera, 1.0 / camera.fps, run_dir);
}

}  // namespace grove::app
