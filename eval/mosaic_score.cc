#include "eval/mosaic_score.h"

#include <Eigen/Geometry>

#include <cmath>

#include "core/ids.h"
#include "core/statistics.h"
#include "eval/camera_truth.h"

namespace grove::eval {
namespace {

constexpr int kGridStep_px = 8;

// Least-squares slope of y against x through the origin (both start at 0), per 10 m.
double SlopePer10m(const std::vector<double>& x, const std::vector<double>& y) {
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < x.size(); ++i) sxy += x[i] * y[i], sxx += x[i] * x[i];
  return sxx > 0.0 ? 10.0 * sxy / sxx : 0.0;
}

}  // namespace

TrueImagePath TrueImagePathOf(CameraTruth& truth, const std::vector<int>& frames) {
  TrueImagePath path;
  if (frames.empty()) return path;
  const core::CameraModel& cam = truth.camera();
  const Eigen::Vector2d centre((cam.width - 1) / 2.0, (cam.height - 1) / 2.0);
  std::vector<Eigen::Vector2d> grid;
  for (int v = kGridStep_px / 2; v < cam.height; v += kGridStep_px) {
    for (int u = kGridStep_px / 2; u < cam.width; u += kGridStep_px) grid.emplace_back(u, v);
  }
  std::vector<double> depths;
  double travel = 0.0;
  Eigen::Vector2d at = centre, last_flow = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < frames.size(); ++k) {
    if (k > 0) {
      travel += (truth.WorldFromCamera(frames[k]).translation - truth.WorldFromCamera(frames[k - 1]).translation).norm();
      std::vector<Eigen::Vector2d> canopy;  // the canopy face: not the ground, not an occluder
      for (const Eigen::Vector2d& g : grid) {
        if (core::IsCanopyId(truth.IdAt(frames[k - 1], g))) canopy.push_back(g);
      }
      const std::vector<core::PixelMatch> matches = TrueMatches(truth, frames[k - 1], canopy);
      std::vector<double> dx, dy;
      for (const core::PixelMatch& m : matches) dx.push_back(m.p2.x() - m.p1.x()), dy.push_back(m.p2.y() - m.p1.y());
      if (!dx.empty()) last_flow = {core::Median(dx), core::Median(dy)};  // none: the sky; keep the last
      at -= last_flow;
    }
    path.centres.push_back(at);
    path.travel_m.push_back(travel);
    if (const auto p = truth.PointAt(frames[k], centre)) {
      depths.push_back((truth.WorldFromCamera(frames[k]).Inverse() * *p).z());
    }
  }
  path.depth_m = depths.empty() ? 0.0 : core::Median(depths);
  return path;
}

MosaicScore ScoreMosaicPath(const std::vector<Eigen::Vector2d>& centres, const TrueImagePath& path, double fx, double level_rad) {
  MosaicScore s;
  s.frames = static_cast<int>(path.centres.size());
  if (centres.size() != path.centres.size() || centres.empty()) return s;
  s.has_path = true;
  const Eigen::Matrix2d unturn = Eigen::Rotation2Dd(level_rad).toRotationMatrix();
  std::vector<double> vertical_error, vertical;
  double sum = 0.0;
  for (size_t k = 0; k < centres.size(); ++k) {
    const Eigen::Vector2d est = path.centres[0] + unturn * (centres[k] - centres[0]);
    const double e = (est - path.centres[k]).norm();
    sum += e;
    s.final_path_error_px = e;
    vertical_error.push_back(est.y() - path.centres[k].y());
    vertical.push_back(centres[k].y() - centres[0].y());
  }
  s.path_error_px = sum / static_cast<double>(centres.size());
  s.path_error_m = fx > 0.0 ? s.path_error_px * path.depth_m / fx : 0.0;
  s.drift_px_per_10m = SlopePer10m(path.travel_m, vertical_error);
  s.vertical_deviation_px_per_10m = SlopePer10m(path.travel_m, vertical);
  return s;
}

}  // namespace grove::eval
