#include "sim/recorders.h"

#include <algorithm>
#include <cmath>

#include "core/file_io.h"
#include "core/geodesy.h"
#include "core/tum.h"
#include "sensors/camera_recorder.h"
#include "sensors/embree_caster.h"
#include "sensors/occluder_caster.h"
#include "sensors/ray_geometry.h"

namespace grove::sim {

LadarCounts RecordLadar(const sensors::LadarOptions& ladar, const scenes::Grove& grove, std::uint64_t seed,
                        const sensors::PoseAtTime& world_from_ladar, double duration_s,
                        const std::filesystem::path& run_dir) {
  const sensors::RayGeometry geometry = sensors::RayGeometry::FromGrove(grove);
  const sensors::EmbreeCaster caster(geometry);
  const sensors::OccluderCaster occluders(grove);
  sensors::LadarRecorder recorder(ladar);
  LadarCounts counts;
  counts.scans = static_cast<int>(std::floor(duration_s * ladar.rate_hz + 1e-9));
  sensors::SimulateLadar(ladar, caster, seed, world_from_ladar, 0.0, counts.scans,
                         [&](std::span<const sensors::BeamRecord> beams) {
                           recorder.Add(beams, world_from_ladar(beams.front().t_s));
                           for (const auto& b : beams) counts.returns += b.id != 0;
                           counts.beams += static_cast<long>(beams.size());
                         },
                         &occluders);
  core::WriteFileAtomic(run_dir / "ladar/scans.csv", recorder.scans_csv());
  core::WriteFileAtomic(run_dir / "truth/ladar_clean.csv", recorder.clean_csv());
  core::WriteFileAtomic(run_dir / "truth/ladar_poses.tum", recorder.poses_tum());
  return counts;
}

int RecordGps(const sensors::GpsOptions& gps, const scenes::Grove& grove, std::uint64_t seed,
              const sensors::PositionAtTime& antenna_enu, double duration_s, const std::filesystem::path& run_dir) {
  const scenes::OriginOptions& origin = grove.options.origin;
  const core::LocalFrame frame(core::Geodetic{origin.lat_deg, origin.lon_deg, origin.alt_m});
  const auto fixes = sensors::SimulateGps(gps, frame, antenna_enu, 0.0, duration_s, seed);
  core::WriteFileAtomic(run_dir / "gps/fixes.nmea", sensors::FormatNmea(fixes));
  return static_cast<int>(fixes.size());
}

int RecordCamera(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                 const std::vector<double>& times, const std::function<core::Rigid3d(double)>& pose_at,
                 const ReportedPoseModel* reported, const std::filesystem::path& run_dir,
                 const std::function<void(const char*, int, int)>& progress) {
  sensors::CameraRenderer renderer(grove, camera);
  sensors::CameraRecorder recorder(run_dir, renderer.model());
  std::vector<core::Rigid3d> exposure;
  std::string occluder_poses = "frame,occluder,t_s,tx,ty,tz,qx,qy,qz,qw\n";  // world_from_rest
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    exposure.clear();
    if (camera.motion_blur) {
      for (int k = 0; k < camera.blur_samples; ++k) {
        exposure.push_back(pose_at(t + camera.exposure_s * ((k + 0.5) / camera.blur_samples - 0.5)));
      }
    }
    const core::Rigid3d truth = pose_at(t);
    if (progress) progress("camera frames", static_cast<int>(i), static_cast<int>(times.size()));
    const sensors::CameraFrame frame = renderer.Render(truth, seed, i, exposure, t);
    recorder.Add(static_cast<int>(i), t, frame, truth, reported ? reported->Report(truth, i) : truth);
    for (const scenes::OccluderTruth& o : grove.occluders) {
      std::string line = core::TumLine(t, scenes::OccluderPose(o, t));
      std::replace(line.begin(), line.end(), ' ', ',');
      occluder_poses += std::to_string(i) + ',' + std::to_string(o.number) + ',' + line;
    }
  }
  recorder.Finish();
  if (!grove.occluders.empty()) core::WriteFileAtomic(run_dir / "truth/occluder_poses.csv", occluder_poses);
  return static_cast<int>(times.size());
}

std::vector<double> ScheduleTimes(double rate_hz, double duration_s) {
  std::vector<double> times;
  for (long k = 0; k / rate_hz <= duration_s + 1e-9; ++k) times.push_back(k / rate_hz);
  return times;
}

void WritePoseTrack(const std::filesystem::path& file, const std::string& header,
                    const std::function<core::Rigid3d(double)>& pose_at, double duration_s, double step_s) {
  std::string text = "# " + header + ": t tx ty tz qx qy qz qw\n";
  for (long k = 0; k * step_s <= duration_s + 1e-9; ++k) text += core::TumLine(k * step_s, pose_at(k * step_s));
  core::WriteFileAtomic(file, text);
}

}  // namespace grove::sim
