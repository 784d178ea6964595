#include "sim/recorders.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/file_io.h"
#include "core/geodesy.h"
#include "core/ids.h"
#include "core/recording.h"
#include "core/tum.h"
#include "sensors/camera_recorder.h"
#include "sensors/embree_caster.h"
#include "sensors/occluder_caster.h"
#include "sensors/ray_geometry.h"

namespace grove::sim {

LadarCounts RecordLadar(const sensors::LadarOptions& ladar, const scenes::Grove& grove, std::uint64_t seed,
                        const core::PoseAtTime& world_from_ladar, double duration_s, const std::filesystem::path& run_dir,
                        const std::optional<ScanRange>& range) {
  const sensors::RayGeometry geometry = sensors::RayGeometry::FromGrove(grove);
  const sensors::EmbreeCaster caster(geometry);
  const sensors::OccluderCaster occluders(grove);
  sensors::LadarRecorder recorder(ladar, run_dir);  // streamed: a long drive holds a MiB of text
  LadarCounts counts;
  const int all = static_cast<int>(std::floor(duration_s * ladar.rate_hz + 1e-9));
  const int first = range ? std::clamp(range->first, 0, all) : 0, end = range ? std::clamp(range->end, first, all) : all;
  counts.scans = end - first;
  sensors::SimulateLadar(
      ladar, caster, seed, world_from_ladar, 0.0, end,
      [&](std::span<const sensors::BeamRecord> beams) {
        recorder.Add(beams, world_from_ladar(beams.front().t_s));
        for (const auto& b : beams) counts.returns += b.id != 0;
        counts.beams += static_cast<long>(beams.size());
      },
      &occluders, first);
  recorder.Write(run_dir);
  return counts;
}

int RecordGps(const sensors::GpsOptions& gps, const scenes::Grove& grove, std::uint64_t seed,
              const sensors::PositionAtTime& antenna_enu, double duration_s, const std::filesystem::path& run_dir) {
  const scenes::OriginOptions& origin = grove.options.origin;
  const core::LocalFrame frame(core::Geodetic{origin.lat_deg, origin.lon_deg, origin.alt_m});
  const auto fixes = sensors::SimulateGps(gps, frame, antenna_enu, 0.0, duration_s, seed);
  std::vector<core::GnssFix> nmea;
  for (const sensors::GpsSample& s : fixes) nmea.push_back(s.fix);
  core::WriteGpsFixes(run_dir, nmea);
  return static_cast<int>(fixes.size());
}

int RecordCamera(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                 const std::vector<double>& times, const core::PoseAtTime& pose_at, const ReportedPoseModel* reported,
                 const std::filesystem::path& run_dir, const core::ProgressFn& progress, bool panorama) {
  sensors::CameraRenderer renderer(grove, camera);
  std::vector<core::Rigid3d> true_poses;
  std::vector<float> canopy_depths;  // a sample of every frame's, for the panorama's scale
  sensors::CameraRecorder recorder(run_dir, renderer.model());
  std::vector<core::Rigid3d> exposure;
  core::OccluderPosesWriter occluder_poses;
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
    sensors::CameraFrame frame = renderer.Render(truth, seed, i, exposure, t);
    for (size_t p = 0; panorama && p < frame.ids.size(); p += 7) {
      if (core::IsCanopyId(frame.ids[p])) canopy_depths.push_back(frame.depth_m[p]);
    }
    recorder.Add(static_cast<int>(i), t, std::move(frame), truth, reported ? reported->Report(truth, i) : truth);
    true_poses.push_back(truth);
    for (const scenes::OccluderTruth& o : grove.occluders) {
      occluder_poses.Add({static_cast<int>(i), o.number, t, scenes::OccluderPose(o, t)});
    }
  }
  recorder.Finish();
  if (progress) progress("whole-tree views", 0, 1);
  RecordTreeViews(renderer, grove, run_dir);
  if (reported) core::WritePoseUncertainty(run_dir, reported->Stated());
  if (panorama && !canopy_depths.empty()) {
    const auto mid = canopy_depths.begin() + canopy_depths.size() / 2;
    std::nth_element(canopy_depths.begin(), mid, canopy_depths.end());
    if (const auto view = PanoramaAlongPath(true_poses, renderer.model(), *mid)) {
      if (progress) progress("true panorama", 0, 1);
      const sensors::CameraFrame pano = renderer.RenderPanorama(*view);
      core::WriteTruePanorama(run_dir, {*view, pano.rgb, sensors::IdsToRgba(pano.ids, view->width, view->height)});
    }
  }
  if (!grove.occluders.empty()) occluder_poses.Write(run_dir);
  return static_cast<int>(times.size());
}

int RecordTreeViews(sensors::CameraRenderer& renderer, const scenes::Grove& grove, const std::filesystem::path& run_dir) {
  const int n = static_cast<int>(grove.trees.size());
  if (n == 0) return 0;
  const core::CameraModel& m = renderer.model();
  const double tan_across = (0.5 * m.width) / m.fx, tan_up = (0.5 * m.height) / m.fy;
  std::vector<core::TreeView> views;
  std::vector<core::Image> ids;
  const int trees = std::min(n, kTreeViewTrees);
  for (int k = 0; k < trees; ++k) {
    const scenes::TreeTruth& t = grove.trees[static_cast<size_t>(k * n / trees + n / (2 * trees))];
    const double radius = t.footprint.radius_m, height = t.crown->TopZ() - t.base.z();
    // The nearest distance from which the tree's box lies wholly in the frame: its near face a
    // half-height up or a reach aside.
    double distance = radius + std::max(0.5 * height / tan_up, radius / tan_across);
    if (grove.options.rows > 1) distance = std::min(distance, 0.5 * grove.options.row_spacing_m);
    for (const double north : {1.0, -1.0}) {  // from the south looking north, then from the north
      core::TreeView v;
      v.view = static_cast<int>(views.size());
      v.tree = t.tree;
      v.side = north > 0 ? "south" : "north";
      Eigen::Matrix3d r;  // columns: the camera's x (right), y (down), z (the view) in the world
      r.col(2) = Eigen::Vector3d(0.0, north, 0.0);
      r.col(1) = -Eigen::Vector3d::UnitZ();
      r.col(0) = r.col(1).cross(r.col(2));
      v.world_from_camera = core::Rigid3d(Eigen::Quaterniond(r), t.base + Eigen::Vector3d(0.0, -north * distance, 0.5 * height));
      const sensors::CameraFrame frame = renderer.Render(v.world_from_camera, grove.seed, static_cast<std::uint64_t>(v.view));
      ids.push_back(sensors::IdsToRgba(frame.ids, m.width, m.height));
      views.push_back(v);
    }
  }
  core::WriteTreeViews(run_dir, views, ids);
  return static_cast<int>(views.size());
}

std::optional<core::PanoramaView> PanoramaAlongPath(const std::vector<core::Rigid3d>& poses, const core::CameraModel& model,
                                                    double depth_m) {
  if (poses.size() < 2 || !(depth_m > 0.0)) return std::nullopt;
  const Eigen::Vector3d p0 = poses.front().translation, travel = poses.back().translation - p0;
  if (travel.norm() < 0.05) return std::nullopt;
  // The travel: the positions' principal direction (vibration at the ends does not tilt it), signed
  // from the first to the last.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const core::Rigid3d& p : poses) mean += p.translation;
  mean /= static_cast<double>(poses.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const core::Rigid3d& p : poses) scatter += (p.translation - mean) * (p.translation - mean).transpose();
  Eigen::Vector3d x = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  if (x.dot(travel) < 0.0) x = -x;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  for (const core::Rigid3d& p : poses) {
    const Eigen::Vector3d d = p.translation - p0;
    if ((d - x * x.dot(d)).norm() > std::max(0.25, 0.05 * travel.norm())) return std::nullopt;  // not a straight pass
    axis += p.rotation * Eigen::Vector3d::UnitZ();
  }
  if (axis.norm() < 0.9 * static_cast<double>(poses.size())) return std::nullopt;  // the camera turned on the way
  axis -= x * x.dot(axis);
  if (axis.norm() < 1e-6) return std::nullopt;  // looking along the travel: no face to unroll
  const Eigen::Vector3d z = axis.normalized(), y = z.cross(x);
  Eigen::Matrix3d r;
  r << x, y, z;
  core::PanoramaView view;
  view.world_from_view = core::Rigid3d(Eigen::Quaterniond(r), p0);
  view.depth_m = depth_m;
  view.px_per_m = model.fx / depth_m;
  const double s = view.px_per_m;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const core::Rigid3d& p : poses) {
    const Eigen::Vector3d d = p.translation - p0;
    x0 = std::min(x0, x.dot(d) - (model.cx + 0.5) / s), x1 = std::max(x1, x.dot(d) + (model.width - model.cx - 0.5) / s);
    y0 = std::min(y0, y.dot(d) - (model.cy + 0.5) / s), y1 = std::max(y1, y.dot(d) + (model.height - model.cy - 0.5) / s);
  }
  view.x0_m = x0, view.y0_m = y0;
  view.width = static_cast<int>(std::ceil((x1 - x0) * s));
  view.height = static_cast<int>(std::ceil((y1 - y0) * s));
  if (view.width > (1 << 20) || view.height > 4096) return std::nullopt;  // beyond what one PNG strip holds
  return view;
}

std::vector<double> ScheduleTimes(double rate_hz, double duration_s) {
  std::vector<double> times;
  for (long k = 0; k / rate_hz <= duration_s + 1e-9; ++k) times.push_back(k / rate_hz);
  return times;
}

void WritePoseTrack(const std::filesystem::path& run_dir, const core::RecordingFile& file, std::string_view what,
                    const core::PoseAtTime& pose_at, double duration_s, double step_s) {
  std::vector<core::StampedPose> poses;
  for (long k = 0; k * step_s <= duration_s + 1e-9; ++k) poses.push_back({k * step_s, pose_at(k * step_s)});
  core::WritePoses(run_dir, file, what, poses);
}

}  // namespace grove::sim
