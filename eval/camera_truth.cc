#include "eval/camera_truth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/pose.h"
#include "core/error.h"
#include "core/ids.h"
#include "core/recording.h"
#include "core/statistics.h"

namespace grove::eval {

std::optional<std::pair<int, int>> PixelOf(const core::Image& image, const Eigen::Vector2d& pixel) {
  const long u = std::lround(pixel.x()), v = std::lround(pixel.y());
  if (!std::isfinite(pixel.x()) || !std::isfinite(pixel.y()) || u < 0 || v < 0 || u >= image.width || v >= image.height) {
    return std::nullopt;
  }
  return std::make_pair(static_cast<int>(u), static_cast<int>(v));
}

std::shared_ptr<const core::Image> CameraTruth::FrameCache::Get(const std::filesystem::path& run_dir,
                                                                const core::RecordingFile& file, int frame) {
  if (const auto it = where_.find(frame); it != where_.end()) {
    recent_.splice(recent_.begin(), recent_, it->second);
    return it->second->second;
  }
  recent_.emplace_front(frame, std::make_shared<const core::Image>(core::ReadFrameImage(run_dir, file, frame)));
  where_[frame] = recent_.begin();
  bytes_ += recent_.front().second->data.size();
  while (bytes_ > kCachedBytes && recent_.size() > 1) {
    bytes_ -= recent_.back().second->data.size();
    where_.erase(recent_.back().first);
    recent_.pop_back();
  }
  return recent_.front().second;
}

CameraTruth::CameraTruth(const std::filesystem::path& run_dir)
    : run_dir_(run_dir),
      camera_(core::ReadIntrinsics(run_dir)),
      poses_(core::ReadPoses(run_dir, core::files::kTrueCameraPoses)) {}

const core::Rigid3d& CameraTruth::WorldFromCamera(int frame) const {
  if (frame < 0 || frame >= frames()) {
    throw core::RuntimeError(std::string(core::files::kTrueCameraPoses.path) + " has no frame " + std::to_string(frame));
  }
  return poses_[static_cast<size_t>(frame)].pose;
}

std::shared_ptr<const core::Image> CameraTruth::DepthImage(int frame) {
  return depth_.Get(run_dir_, core::files::kTrueDepth, frame);
}

std::shared_ptr<const core::Image> CameraTruth::IdImage(int frame) {
  return ids_.Get(run_dir_, core::files::kTrueIdImage, frame);
}

std::optional<Eigen::Vector3d> CameraTruth::PointAt(int frame, const Eigen::Vector2d& pixel) {
  return SurfacePoint(frame, pixel, /*through_pixel=*/false);
}

std::optional<Eigen::Vector3d> CameraTruth::PointThrough(int frame, const Eigen::Vector2d& pixel) {
  return SurfacePoint(frame, pixel, /*through_pixel=*/true);
}

std::optional<Eigen::Vector3d> CameraTruth::SurfacePoint(int frame, const Eigen::Vector2d& pixel, bool through_pixel) {
  const std::shared_ptr<const core::Image> image = depth_.Get(run_dir_, core::files::kTrueDepth, frame);
  const core::Image& depth = *image;
  const auto uv = PixelOf(depth, pixel);
  if (!uv) return std::nullopt;
  const double z = *depth.Pixel16(uv->first, uv->second) / 1000.0;
  // The depth was rendered at the pixel centre; the ray goes through it or through `pixel`.
  const auto ray = camera_.BackProject(through_pixel ? pixel : Eigen::Vector2d(uv->first, uv->second));
  if (z <= 0.0 || !ray || ray->z() <= 0.0) return std::nullopt;
  return WorldFromCamera(frame) * (*ray * (z / ray->z()));
}

std::optional<CameraTruth::Surface> CameraTruth::FrontSurfaceNear(int frame, const Eigen::Vector2d& pixel, int radius) {
  std::optional<Surface> best;
  Eigen::Vector2d best_pixel;
  double best_z = 0.0;
  const Eigen::Vector3d centre = WorldFromCamera(frame).translation;
  const Eigen::Vector2d c = pixel.array().round();
  for (int dv = -radius; dv <= radius; ++dv) {
    for (int du = -radius; du <= radius; ++du) {
      const Eigen::Vector2d at = c + Eigen::Vector2d(du, dv);
      const auto p = PointAt(frame, at);
      if (p && (!best || (*p - centre).norm() < best_z)) best = Surface{*p, 0}, best_pixel = at, best_z = (*p - centre).norm();
    }
  }
  if (best) best->id = IdAt(frame, best_pixel);
  return best;
}

Eigen::Vector3d CameraTruth::Carry(const Eigen::Vector3d& world, std::uint32_t id, int from, int to) {
  if (core::ClassOfId(id) != core::IdClass::kOccluder || from == to) return world;
  const int occluder = static_cast<int>(core::TreeOfId(id));
  return OccluderPose(to, occluder) * (OccluderPose(from, occluder).Inverse() * world);
}

const core::Rigid3d& CameraTruth::OccluderPose(int frame, int occluder) {
  if (!occluder_poses_) {
    occluder_poses_.emplace();
    for (const core::OccluderPose& p : core::ReadOccluderPoses(run_dir_))
      (*occluder_poses_)[{p.frame, p.occluder}] = p.world_from_rest;
  }
  const auto it = occluder_poses_->find({frame, occluder});
  if (it == occluder_poses_->end()) {
    throw core::RuntimeError(core::PathOf(run_dir_, core::files::kTrueOccluderPoses).string() + " has no pose of occluder " +
                             std::to_string(occluder) + " in frame " + std::to_string(frame));
  }
  return it->second;
}

std::uint32_t CameraTruth::IdAt(int frame, const Eigen::Vector2d& pixel) {
  const std::shared_ptr<const core::Image> image = ids_.Get(run_dir_, core::files::kTrueIdImage, frame);
  const core::Image& ids = *image;
  const auto uv = PixelOf(ids, pixel);
  if (!uv) return 0;
  return core::IdFromRgba(ids.Pixel8(uv->first, uv->second));
}

CameraConditions MeasureCameraConditions(CameraTruth& truth) {
  CameraConditions c;
  c.frames = truth.frames();
  std::vector<double> ranges, baselines;
  const core::CameraModel& k = truth.camera();
  for (int f = 0; f < c.frames; ++f) {
    std::vector<double> depths;
    for (int v = 2; v < k.height; v += 4) {  // every 4th pixel: the median does not need them all
      for (int u = 2; u < k.width; u += 4) {
        const Eigen::Vector2d pixel(u, v);
        const core::IdClass what = core::ClassOfId(truth.IdAt(f, pixel));
        if (what != core::IdClass::kLeaf && what != core::IdClass::kFruit) continue;
        if (const auto p = truth.PointAt(f, pixel)) depths.push_back((truth.WorldFromCamera(f).Inverse() * *p).z());
      }
    }
    if (!depths.empty()) ranges.push_back(core::Median(depths));
    if (f > 0) baselines.push_back((truth.WorldFromCamera(f).translation - truth.WorldFromCamera(f - 1).translation).norm());
  }
  c.median_canopy_range_m = core::TryQuantile(ranges, 0.5);
  c.median_baseline_m = core::TryQuantile(baselines, 0.5);
  if (c.median_canopy_range_m && c.median_baseline_m && *c.median_canopy_range_m > 0.0) {
    c.parallax_deg = core::Degrees(std::atan(*c.median_baseline_m / *c.median_canopy_range_m));
    if (*c.median_baseline_m > 0.0 && truth.camera().fx > 0.0) {
      c.depth_per_px_m = *c.median_canopy_range_m * *c.median_canopy_range_m / (truth.camera().fx * *c.median_baseline_m);
    }
  }
  return c;
}

const std::map<std::uint32_t, CameraTruth::Fruit>& CameraTruth::Fruits() {
  if (fruits_) return *fruits_;
  fruits_.emplace();
  for (const core::TrueFruit& f : core::ReadTrueFruits(run_dir_)) (*fruits_)[f.id] = Fruit{f.center, f.radius_m, f.ripe};
  return *fruits_;
}

std::optional<TrueProjection> ProjectTrue(CameraTruth& truth, const Eigen::Vector3d& world, int frame) {
  const core::Rigid3d camera_from_world = truth.WorldFromCamera(frame).Inverse();
  const Eigen::Vector3d in_camera = camera_from_world * world;
  const auto pixel = truth.camera().Project(in_camera);
  if (!pixel || pixel->x() < -0.5 || pixel->y() < -0.5 || pixel->x() > truth.camera().width - 0.5 ||
      pixel->y() > truth.camera().height - 0.5) {
    return std::nullopt;
  }
  // Visible: the depth there is this surface's (16-bit mm, a 1 cm + 2 % band).
  const auto seen = truth.PointAt(frame, *pixel);
  const bool visible = seen && std::abs((camera_from_world * *seen).z() - in_camera.z()) <= 0.01 + 0.02 * in_camera.z();
  return TrueProjection{*pixel, visible};
}

std::vector<core::PixelMatch> TrueMatches(CameraTruth& truth, int frame, const std::vector<Eigen::Vector2d>& candidates) {
  std::vector<core::PixelMatch> out;
  for (const Eigen::Vector2d& c : candidates) {
    const Eigen::Vector2d p1 = c.array().round();
    const auto world = truth.PointAt(frame, p1);
    if (!world) continue;
    const auto p2 = ProjectTrue(truth, truth.Carry(*world, truth.IdAt(frame, p1), frame, frame + 1), frame + 1);
    if (p2 && p2->visible) out.push_back({p1, p2->pixel});
  }
  return out;
}

}  // namespace grove::eval
