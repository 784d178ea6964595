#include "algos/recon/two_view_pipeline.h"

#include <array>
#include <cmath>
#include <limits>

#include "algos/recon/bundle_adjustment.h"
#include "algos/recon/eight_point.h"
#include "algos/recon/interest_points.h"
#include "algos/recon/opencv_baselines.h"
#include "algos/recon/plucker_triangulation.h"
#include "algos/recon/surface_grid.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

constexpr std::array<std::string_view, 5> kFeatures = {"harris", "sift", "orb", "akaze", "truth"};
constexpr std::array<std::string_view, 2> kNoise = {"gaussian", "uniform"};

}  // namespace

void ReconstructOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Choice("features", features, kFeatures);
  v.Real("pixel_noise_px", pixel_noise_px, 0.0, 50.0);
  v.Choice("pixel_noise", pixel_noise, kNoise);
  v.Boolean("integer_pixels", integer_pixels);
  v.Boolean("mask_sky", mask_sky);
  v.Real("ransac_threshold_px", ransac_threshold_px, 0.01, 100.0);
  v.Integer("max_pairs", max_pairs, 0, 100000);
  v.Integer("truth_grid_px", truth_grid_px, 2, 256);
  v.Boolean("manage_points", manage_points);
  v.Real("max_reprojection_px", max_reprojection_px, 0.01, 1000.0);
  v.Real("surface_cell_m", surface_cell_m, 0.0, 10.0);
  v.Boolean("bundle_adjust", bundle_adjust);
  v.Require(!manage_points || features == "harris", "manage_points", "needs features: harris (points tracked by Lucas–Kanade)");
}

std::map<std::string, core::MethodResult> ReconstructPairs(const core::CameraRecording& rec, const ReconstructOptions& o,
                                                      std::uint64_t seed, const PairMatcher& matcher,
                                                      std::map<std::string, int>* interest_point_events) {
  if (o.features == "truth" && !matcher) {
    throw core::RuntimeError("ReconstructPairs: features 'truth' needs the caller's matcher");
  }
  std::map<std::string, core::MethodResult> out;
  for (const char* name : {"plucker", "dlt", "eight_point", "eight_point_ransac", "opencv_5pt"}) out[name];
  if (o.bundle_adjust) out["bundle_adjusted"];
  const core::CameraModel& camera = rec.intrinsics;
  const double threshold = o.ransac_threshold_px / camera.fx;  // in normalized units
  MatchingOptions matching;
  matching.features = o.features;
  matching.mask_sky = o.mask_sky;
  const int pairs = static_cast<int>(rec.frames.size()) - 1;
  const bool uniform = o.pixel_noise == "uniform";
  InterestPointOptions managed;
  managed.width = camera.width, managed.height = camera.height;
  managed.min_distance_px = matching.harris_min_distance_px;
  managed.max_reprojection_px = o.max_reprojection_px;
  InterestPointManager manager(managed);
  core::Image next;
  for (int k = 0; k < pairs && (o.max_pairs == 0 || k < o.max_pairs); ++k) {
    const core::Image a = k == 0 ? core::ReadPng(rec.frames[k]) : next;
    next = core::ReadPng(rec.frames[k + 1]);
    std::vector<Match> matches;
    std::vector<int> match_ids;  // the manager's ids, with manage_points
    if (o.manage_points) {
      if (k == 0) manager.Select(0, DetectCorners(a, matching));
      std::vector<int> ids;
      std::vector<Eigen::Vector2d> from;
      for (const auto& [id, p] : manager.interest_points()) ids.push_back(id), from.push_back(p.pixel);
      const auto to = TrackPoints(a, next, from, matching);
      std::map<int, Eigen::Vector2d> tracked;
      for (size_t i = 0; i < ids.size(); ++i) {
        if (to[i]) tracked[ids[i]] = *to[i];
      }
      manager.Track(k + 1, tracked);
      for (size_t i = 0; i < ids.size(); ++i) {
        if (to[i] && manager.interest_points().count(ids[i])) matches.push_back({from[i], *to[i]}), match_ids.push_back(ids[i]);
      }
    } else {
      matches = matcher ? matcher(k, a, next) : MatchFrames(a, next, matching);
    }
    const std::vector<char> keep = DominantFlowInliers(matches);
    // The feature coordinates as the experiment asks: noisy and/or rounded.
    core::Rng rng = core::Rng::Stream(seed, "algos.recon.pixel_noise", static_cast<std::uint64_t>(k));
    std::vector<Match> detected, measured;  // as matched; as the experiment delivers them
    std::vector<int> detected_ids;
    std::vector<Eigen::Vector2d> x1, x2;
    for (size_t i = 0; i < matches.size(); ++i) {
      if (!keep[i]) continue;
      Eigen::Vector2d p = matches[i].p1, q = matches[i].p2;
      if (o.pixel_noise_px > 0) {
        const auto draw = [&] { return uniform ? rng.Uniform(-1.0, 1.0) : rng.Normal(); };
        p += o.pixel_noise_px * Eigen::Vector2d(draw(), draw());
        q += o.pixel_noise_px * Eigen::Vector2d(draw(), draw());
      }
      if (o.integer_pixels) p = p.array().round(), q = q.array().round();
      const auto u = camera.Undistort(camera.PixelToNormalized(p)), w = camera.Undistort(camera.PixelToNormalized(q));
      if (!u || !w) continue;
      detected.push_back(matches[i]);
      measured.push_back({p, q});
      if (o.manage_points) detected_ids.push_back(match_ids[i]);
      x1.push_back(*u);
      x2.push_back(*w);
    }
    const core::Rigid3d& world_from_1 = rec.reported_poses[k].pose;
    const core::Rigid3d& world_from_2 = rec.reported_poses[k + 1].pose;
    const auto add = [&](core::MethodResult& m, size_t i, const Eigen::Vector3d& world) {
      m.points.push_back({k, detected[i].p1, detected[i].p2, world});
    };
    // Plücker lines from the reported poses, one correspondence at a time.
    core::MethodResult& plucker = out["plucker"];
    plucker.attempted += static_cast<int>(x1.size());
    std::vector<size_t> triangulated;  // which correspondences Plücker reconstructed
    std::vector<Eigen::Vector3d> plucker_points;
    std::vector<TriangulatedPoint> lines(x1.size());  // every correspondence's result, for the manager
    for (size_t i = 0; i < x1.size(); ++i) {
      const TriangulatedPoint& t = lines[i] = TriangulatePlucker(world_from_1, x1[i], world_from_2, x2[i]);
      if (t.ok()) {
        add(plucker, i, t.point);
        triangulated.push_back(i), plucker_points.push_back(t.point);
      } else {
        ++plucker.failures[t.status == TriangulationStatus::kNearParallel ? "near_parallel" : "behind_camera"];
      }
    }
    if (o.bundle_adjust) {
      // Bundle adjustment from the Plücker points: points and the second camera's motion refined.
      core::MethodResult& ba = out["bundle_adjusted"];
      ba.attempted += static_cast<int>(x1.size());
      std::vector<Eigen::Vector2d> y1, y2;
      for (size_t i : triangulated) y1.push_back(x1[i]), y2.push_back(x2[i]);
      BundleAdjustOptions bo;
      bo.focal_px = camera.fx;
      const BundleAdjustResult r = BundleAdjustPair(world_from_1, world_from_2, y1, y2, plucker_points, bo);
      if (triangulated.size() < x1.size()) ba.failures["not_triangulated"] += static_cast<int>(x1.size() - triangulated.size());
      if (!r.ok && !triangulated.empty()) {
        ba.failures["solver_failed"] += static_cast<int>(triangulated.size());
      } else {
        for (size_t j = 0; j < triangulated.size(); ++j) {
          if (r.in_front[j]) add(ba, triangulated[j], r.points[j]); else ++ba.failures["behind_camera"];
        }
      }
    }
    if (o.manage_points) {
      // The robot's own check: each Plücker vertex reprojected by the reported poses into both
      // views, against the pixels it was made from; then new points for the ones gone.
      std::map<int, double> reprojection;
      for (size_t i = 0; i < x1.size(); ++i) {
        const TriangulatedPoint& t = lines[i];
        const auto r1 = camera.Project(world_from_1.Inverse() * t.point);
        const auto r2 = camera.Project(world_from_2.Inverse() * t.point);
        reprojection[detected_ids[i]] = t.ok() && r1 && r2 ? std::max((*r1 - measured[i].p1).norm(), (*r2 - measured[i].p2).norm())
                                                           : std::numeric_limits<double>::infinity();
      }
      manager.Reproject(k + 1, reprojection);
      manager.Select(k + 1, DetectCorners(next, matching));
    }
    // DLT from the same poses.
    core::MethodResult& dlt = out["dlt"];
    dlt.attempted += static_cast<int>(x1.size());
    const auto dlt_points = TriangulateDlt(world_from_1, x1, world_from_2, x2);
    for (size_t i = 0; i < x1.size(); ++i) {
      if (dlt_points[i]) add(dlt, i, *dlt_points[i]); else ++dlt.failures["at_infinity"];
    }
    // The 8-point algorithm: motion from the images, scale from the reported baseline.
    const double baseline = (world_from_2.translation - world_from_1.translation).norm();
    EightPointOptions eight;
    eight.baseline_m = baseline;
    RansacOptions ransac;
    ransac.max_residual = threshold;
    ransac.seed = seed + static_cast<std::uint64_t>(k);
    for (const char* name : {"eight_point", "eight_point_ransac"}) {
      core::MethodResult& m = out[name];
      m.attempted += static_cast<int>(x1.size());
      std::vector<char> inliers(x1.size(), 1);
      const EightPointResult r = std::string(name) == "eight_point" ? EightPoint(x1, x2, eight)
                                                                    : EightPointRansac(x1, x2, eight, ransac, &inliers);
      if (!r.ok()) {
        ++m.failures[r.status == EightPointStatus::kTooFewPoints ? "too_few_points"
                     : r.status == EightPointStatus::kDegenerate       ? "degenerate"
                     : r.status == EightPointStatus::kPlanarOrRotation ? "planar_or_rotation"
                                                                       : "no_positive_depth"];
        continue;
      }
      size_t next_point = 0;
      for (size_t i = 0; i < x1.size(); ++i) {
        if (!inliers[i]) continue;
        add(m, i, world_from_1 * r.points_in_camera1[next_point++]);
      }
    }
    // OpenCV's 5-point with the same scale.
    core::MethodResult& five = out["opencv_5pt"];
    five.attempted += static_cast<int>(x1.size());
    const FivePointResult f = FivePointOpenCv(x1, x2, threshold, baseline, static_cast<int>(seed + k));
    if (!f.ok) {
      ++five.failures["no_solution"];
    } else {
      for (size_t i = 0; i < x1.size(); ++i) {
        if (f.inlier_mask[i] && f.points_in_camera1[i].z() > 0) add(five, i, world_from_1 * f.points_in_camera1[i]);
      }
    }
  }
  if (o.surface_cell_m > 0) {
    // The grid faces the way the cameras looked, on average, as reported.
    Eigen::Vector3d view = Eigen::Vector3d::Zero();
    for (const core::StampedPose& p : rec.reported_poses) view += p.pose.rotation * Eigen::Vector3d::UnitZ();
    SurfaceGridOptions grid;
    grid.cell_m = o.surface_cell_m;
    for (auto& [name, m] : out) {
      std::vector<Eigen::Vector3d> world;
      for (const core::ReconstructedPoint& p : m.points) world.push_back(p.world);
      m.surface = FitSurfaceGrid(world, view, grid);
    }
  }
  if (interest_point_events && o.manage_points) {
    static const char* const kNames[] = {"selected",          "removed_lost", "removed_overlap", "removed_edge",
                                         "removed_reprojection", "candidate",  "base_selected",   "base_removed"};
    for (const char* name : kNames) (*interest_point_events)[name] = 0;
    for (const PointEventRecord& e : manager.events()) ++(*interest_point_events)[kNames[static_cast<int>(e.event)]];
  }
  return out;
}

}  // namespace grove::algos
