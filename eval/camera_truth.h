// The camera side of a Recording's truth/: true poses, depth and ids per frame, loaded on demand.
// What only a simulator knows about each pixel: the surface point it sees and what that is.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <list>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "core/camera_model.h"
#include "core/png.h"
#include "core/reconstruction.h"
#include "core/tum.h"

namespace grove::core {
struct RecordingFile;
}  // namespace grove::core

namespace grove::eval {

// The nearest pixel centre of an image to a pixel position, or nullopt outside it (or not finite).
std::optional<std::pair<int, int>> PixelOf(const core::Image& image, const Eigen::Vector2d& pixel);

class CameraTruth {
 public:
  // Reads camera/intrinsics.yaml and truth/camera_poses.tum under `run_dir`; depth and ids later.
  explicit CameraTruth(const std::filesystem::path& run_dir);

  const core::CameraModel& camera() const { return camera_; }
  int frames() const { return static_cast<int>(poses_.size()); }
  const core::Rigid3d& WorldFromCamera(int frame) const;
  // The world point seen at the nearest pixel centre, or nullopt for sky / outside the image.
  std::optional<Eigen::Vector3d> PointAt(int frame, const Eigen::Vector2d& pixel);
  // The same depth on the ray through `pixel` itself rather than its pixel centre: where a
  // sub-pixel feature's surface point is (the depth is taken as constant across the pixel).
  std::optional<Eigen::Vector3d> PointThrough(int frame, const Eigen::Vector2d& pixel);
  // The nearest surface (smallest depth) among the pixel centres within `radius` px: a corner on
  // a silhouette belongs to the surface in front, which is what a tracker follows.
  struct Surface {
    Eigen::Vector3d world;
    std::uint32_t id = 0;
  };
  std::optional<Surface> FrontSurfaceNear(int frame, const Eigen::Vector2d& pixel, int radius = 1);
  // Where the surface point `world` of object `id`, seen in frame `from`, is in frame `to`: the
  // same point for the grove, moved with its occluder's pose (truth/occluder_poses.csv) for a
  // swaying occluder.
  Eigen::Vector3d Carry(const Eigen::Vector3d& world, std::uint32_t id, int from, int to);
  // The 32-bit id at the nearest pixel centre (0 = sky or outside).
  std::uint32_t IdAt(int frame, const Eigen::Vector2d& pixel);
  // The frame's whole truth/depth (16-bit mm) and truth/ids (RGBA8) images, as cached here.
  std::shared_ptr<const core::Image> DepthImage(int frame);
  std::shared_ptr<const core::Image> IdImage(int frame);

  struct Fruit {
    Eigen::Vector3d center;
    double radius_m = 0.0;
    bool ripe = true;
  };
  // truth/fruits.csv by id, read on first use (InputError naming file and line if malformed).
  const std::map<std::uint32_t, Fruit>& Fruits();

 private:
  std::optional<Eigen::Vector3d> SurfacePoint(int frame, const Eigen::Vector2d& pixel, bool through_pixel);

  std::filesystem::path run_dir_;
  core::CameraModel camera_;
  std::vector<core::StampedPose> poses_;
  // The depth and id images read last, up to kCachedBytes of each kind: a long sequence holds its
  // last few hundred frames, not all (one older is read again from its PNG when it is needed).
  class FrameCache {
   public:
    static constexpr size_t kCachedBytes = 256 << 20;
    std::shared_ptr<const core::Image> Get(const std::filesystem::path& run_dir, const core::RecordingFile& file, int frame);

   private:
    std::list<std::pair<int, std::shared_ptr<const core::Image>>> recent_;  // the most recent first
    std::map<int, std::list<std::pair<int, std::shared_ptr<const core::Image>>>::iterator> where_;
    size_t bytes_ = 0;
  };
  FrameCache depth_, ids_;
  std::optional<std::map<std::uint32_t, Fruit>> fruits_;
  std::optional<std::map<std::pair<int, int>, core::Rigid3d>> occluder_poses_;  // (frame, occluder)
  const core::Rigid3d& OccluderPose(int frame, int occluder);
};

// What drives a camera run's reconstruction: how far the canopy was and how far the camera moved
// between frames (true poses and depth; nullopt where nothing was seen or there is one frame).
struct CameraConditions {
  int frames = 0;
  std::optional<double> median_canopy_range_m;  // over frames, each the median depth of its leaf and fruit pixels
  std::optional<double> median_baseline_m;      // between consecutive true camera positions
  std::optional<double> parallax_deg;           // atan(baseline / range): the angle a point subtends between frames
  // How far one pixel of matching error along the motion moves a point in depth at that range
  // and baseline: range² / (fx · baseline), the two-view triangulation's first-order sensitivity.
  std::optional<double> depth_per_px_m;
};
CameraConditions MeasureCameraConditions(CameraTruth& truth);

// Where a world point appears in `frame` (nullopt: behind the camera or outside the image), and
// whether it is visible there or hidden behind something nearer (the true depth, 1 cm + 2 %).
struct TrueProjection {
  Eigen::Vector2d pixel;
  bool visible = false;
};
std::optional<TrueProjection> ProjectTrue(CameraTruth& truth, const Eigen::Vector3d& world, int frame);

// The truth-correspondence control: each candidate pixel of `frame` (rounded to its pixel centre)
// that sees a surface, carried by the true depth and poses (its occluder's too) into `frame + 1`
// where that surface is
// visible there too (not occluded, inside the image). The algorithms get these as matches, so a
// sweep can separate the reconstruction method from the matcher.
std::vector<core::PixelMatch> TrueMatches(CameraTruth& truth, int frame, const std::vector<Eigen::Vector2d>& candidates);

}  // namespace grove::eval
