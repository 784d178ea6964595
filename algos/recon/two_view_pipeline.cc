#include "algos/recon/two_view_pipeline.h"

#include <algorithm>
#include <chrono>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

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
#include "core/statistics.h"

namespace grove::algos {
namespace {

// One front end's matches for a pair as the experiment delivers them to the methods.
struct Delivered {
  std::vector<Match> detected, measured;  // as matched; with the experiment's noise and rounding
  std::vector<int> ids;                   // the interest-point manager's, with manage_points
  std::vector<Eigen::Vector2d> x1, x2;    // ideal normalized coordinates of `measured`
};

// A pixel as the experiment measures it: the added noise, then the rounding.
Eigen::Vector2d Measure(const Eigen::Vector2d& pixel, const ReconstructOptions& o, core::Rng& rng) {
  Eigen::Vector2d p = pixel;
  if (o.pixel_noise_px > 0) {
    const auto draw = [&] { return o.pixel_noise == PixelNoise::kUniform ? rng.Uniform(-1.0, 1.0) : rng.Normal(); };
    const double dx = draw();
    p += o.pixel_noise_px * Eigen::Vector2d(dx, draw());
  }
  if (o.integer_pixels) p = p.array().round();
  return p;
}

Delivered Deliver(const std::vector<Match>& matches, const std::vector<int>& ids, const ReconstructOptions& o,
                  const core::CameraModel& camera, core::Rng& rng) {
  Delivered d;
  for (size_t i = 0; i < matches.size(); ++i) {
    const Eigen::Vector2d p = Measure(matches[i].p1, o, rng), q = Measure(matches[i].p2, o, rng);
    const auto u = camera.Undistort(camera.PixelToNormalized(p)), w = camera.Undistort(camera.PixelToNormalized(q));
    if (!u || !w) continue;
    d.detected.push_back(matches[i]);
    d.measured.push_back({p, q});
    if (!ids.empty()) d.ids.push_back(ids[i]);
    d.x1.push_back(*u);
    d.x2.push_back(*w);
  }
  return d;
}

// A random subset of n of the matches, in their order (partial Fisher–Yates over the indices).
Delivered Subset(const Delivered& d, int n, core::Rng& rng) {
  if (n <= 0 || static_cast<size_t>(n) >= d.x1.size()) return d;
  std::vector<size_t> index(d.x1.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = i;
  for (int i = 0; i < n; ++i)
    std::swap(index[static_cast<size_t>(i)], index[static_cast<size_t>(rng.UniformInt(i, static_cast<int>(index.size()) - 1))]);
  index.resize(static_cast<size_t>(n));
  std::sort(index.begin(), index.end());
  Delivered out;
  for (size_t i : index) {
    out.detected.push_back(d.detected[i]), out.measured.push_back(d.measured[i]);
    if (!d.ids.empty()) out.ids.push_back(d.ids[i]);
    out.x1.push_back(d.x1[i]), out.x2.push_back(d.x2[i]);
  }
  return out;
}

// A point followed through consecutive frames by the guided matcher (tracks: true), view by view:
// as matched, as the experiment measures it (its noise drawn once per view), and ideal normalized.
struct Track {
  int first_frame = 0;
  std::vector<Eigen::Vector2d> detected, measured, x;
  core::Rng rng{0};  // this track's noise stream
  // Adds the next view; false where the measured pixel has no ray (the track ends before it).
  bool Add(const Eigen::Vector2d& pixel, const ReconstructOptions& o, const core::CameraModel& camera) {
    const Eigen::Vector2d p = Measure(pixel, o, rng);
    const auto u = camera.Undistort(camera.PixelToNormalized(p));
    if (!u) return false;
    detected.push_back(pixel), measured.push_back(p), x.push_back(*u);
    return true;
  }
  void DropLast() { detected.pop_back(), measured.pop_back(), x.pop_back(); }
  std::vector<core::Rigid3d> Poses(const core::CameraRecording& rec) const {
    std::vector<core::Rigid3d> poses;
    for (size_t j = 0; j < x.size(); ++j) poses.push_back(rec.reported_poses[static_cast<size_t>(first_frame) + j].pose);
    return poses;
  }
};

// The largest distance (px) between a point projected by the reported poses and the track's
// measured pixels; infinite where it does not project.
double TrackReprojectionPx(const Track& t, const std::vector<core::Rigid3d>& poses, const Eigen::Vector3d& point,
                           const core::CameraModel& camera) {
  double worst = 0.0;
  for (size_t j = 0; j < poses.size(); ++j) {
    const auto r = camera.Project(poses[j].Inverse() * point);
    if (!r) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, (*r - t.measured[j]).norm());
  }
  return worst;
}

// Unguided matching densified (UnguidedMatchingOptions::densify): the motion of the fundamental
// matrix's essential matrix (as UnguidedMatches gives it) — of its four factors the one that puts most seed matches in front of
// both cameras — at unit baseline, searched as GuidedMatches does over 0.5× the nearest to 2× the
// farthest seed depth, with a gate of the seeds' own epipolar spread. Too few seeds to trust a
// motion: no matches at all (the methods report too_few_points rather than a guess).
std::vector<Match> Densify(const core::Image& a, const core::Image& b, const core::CameraModel& camera,
                           const std::vector<Match>& seeds, const Eigen::Matrix3d& essential,
                           const std::vector<Eigen::Vector2d>& corners, const ReconstructOptions& o, RejectCounts* rejects) {
  if (static_cast<int>(seeds.size()) < o.unguided.min_seed_matches || essential.isZero()) {
    ++(*rejects)["densify_too_few_seeds"];
    return {};
  }
  std::vector<Eigen::Vector2d> x1, x2;
  for (const Match& m : seeds) {
    const auto u = camera.Undistort(camera.PixelToNormalized(m.p1)), w = camera.Undistort(camera.PixelToNormalized(m.p2));
    if (u && w) x1.push_back(*u), x2.push_back(*w);
  }
  core::Rigid3d best_pose;
  std::vector<double> best_depths;
  for (const auto& [r, t] : EssentialCandidates(essential)) {
    const core::Rigid3d c2_from_c1(Eigen::Quaterniond(r), t);
    const core::Rigid3d world_from_2 = c2_from_c1.Inverse();
    std::vector<double> depths;
    for (size_t i = 0; i < x1.size(); ++i) {
      const TriangulatedPoint p = TriangulatePlucker(core::Rigid3d(), x1[i], world_from_2, x2[i]);
      if (p.ok()) depths.push_back(p.point.z());
    }
    if (depths.size() > best_depths.size()) best_pose = world_from_2, best_depths = std::move(depths);
  }
  if (static_cast<int>(best_depths.size()) < o.unguided.min_seed_matches) {
    ++(*rejects)["densify_no_motion"];
    return {};
  }
  std::vector<double> spread;  // the seeds' distance to their epipolar lines, px
  for (size_t i = 0; i < x1.size(); ++i) spread.push_back(camera.fx * SampsonDistance(essential, x1[i], x2[i]));
  GuidedMatchingOptions g = o.guided;
  const auto [near, far] = std::minmax_element(best_depths.begin(), best_depths.end());
  g.near_m = 0.5 * *near, g.far_m = 2.0 * *far;
  g.match_sigma_px = std::max(g.match_sigma_px, 1.4826 * core::Median(spread));
  return GuidedMatches(a, b, camera, core::Rigid3d(), best_pose, core::PoseUncertainty{}, corners, g, rejects);
}

// In front of a camera: positive depth along its axis.
bool InFront(const core::Rigid3d& world_from_camera, const Eigen::Vector3d& world) {
  return (world_from_camera.Inverse() * world).z() > 0.0;
}

// Adds the wall seconds of its scope to a total.
class Stopwatch {
 public:
  explicit Stopwatch(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

Reconstruction ReconstructPairs(const core::CameraRecording& rec, const ReconstructOptions& o, std::uint64_t seed,
                                const PairMatcher& matcher, const core::ProgressFn& progress) {
  o.Validate();
  if (o.features == FrontEnd::kTruth && !matcher) {
    throw core::RuntimeError("ReconstructPairs: features 'truth' needs the caller's matcher");
  }
  Reconstruction out;
  std::vector<std::string> methods = {"plucker", "dlt", "eight_point", "eight_point_ransac", "opencv_5pt"};
  if (o.bundle_adjust) methods.push_back("bundle_adjusted");
  if (o.tracks) methods.push_back("plucker_tracks");
  std::vector<std::string> front_ends;  // the ones some method needs, in a fixed order
  for (const std::string& m : methods) {
    out.methods[m].matches = core::NameOf(FrontEndOf(o, m));
    if (std::find(front_ends.begin(), front_ends.end(), out.methods[m].matches) == front_ends.end()) {
      front_ends.push_back(out.methods[m].matches);
    }
  }
  const core::CameraModel& camera = rec.intrinsics;
  const double noise_sigma = AddedNoiseSigmaPx(o);
  const double threshold = std::max(o.ransac_threshold_px, 3.0 * noise_sigma) / camera.fx;  // normalized units
  const double ba_bound_px = std::max(o.ba_max_reprojection_px, 3.0 * noise_sigma);
  MatchingOptions matching;
  matching.features = DetectorOf(o.features);
  matching.mask_sky = o.mask_sky;
  const int pairs = static_cast<int>(rec.frames.size()) - 1;
  InterestPointOptions managed;
  managed.width = camera.width, managed.height = camera.height;
  managed.min_distance_px = matching.harris_min_distance_px;
  managed.max_reprojection_px = o.max_reprojection_px;
  InterestPointManager manager(managed);
  // tracks: the guided matcher's corners are the manager's points, followed from frame to frame
  // and topped up with new corners; each track is triangulated from all its views when it ends.
  InterestPointOptions followed = managed;
  followed.target_points = o.guided.max_corners;
  followed.min_distance_px = o.guided.corner_min_distance_px;
  followed.band_follows_flow = false;
  InterestPointManager track_manager(followed);
  std::map<int, Track> open_tracks;
  size_t events_seen = 0;
  core::MethodResult* tracked = o.tracks ? &out.methods["plucker_tracks"] : nullptr;
  const auto close_track = [&](const Track& t) {
    if (t.x.size() < 2) return;
    ++tracked->attempted;
    const TriangulatedPoint p = TriangulatePluckerViews(t.Poses(rec), t.x);
    if (!p.ok()) {
      ++tracked->failures[p.status == TriangulationStatus::kNearParallel ? "near_parallel" : "behind_camera"];
      return;
    }
    tracked->points.push_back({t.first_frame, t.detected[0], t.detected[1], p.point, static_cast<int>(t.x.size())});
  };
  std::optional<std::vector<Eigen::Vector2d>> next_corners;  // frame k + 1's, once found
  core::Image next;
  const int to_match = o.max_pairs == 0 ? pairs : std::min(pairs, o.max_pairs);
  for (int k = 0; k < to_match; ++k) {
    if (progress) progress("frame pairs", k, to_match);
    const core::Image a = k == 0 ? core::ReadPng(rec.frames[k]) : next;
    next = core::ReadPng(rec.frames[k + 1]);
    const core::Rigid3d& world_from_1 = rec.reported_poses[k].pose;
    const core::Rigid3d& world_from_2 = rec.reported_poses[k + 1].pose;
    // Each front end's matches for this pair, as the methods receive them.
    std::map<std::string, Delivered> delivered;
    std::optional<std::vector<Eigen::Vector2d>> corners = std::move(next_corners);  // frame k's, shared
    next_corners.reset();
    const auto guided_corners = [&]() -> const std::vector<Eigen::Vector2d>& {
      if (!corners) corners = GuidedCorners(a, o.guided, matching);
      return *corners;
    };
    for (const std::string& name : front_ends) {
      const Stopwatch watch(&out.matching_seconds[name]);
      FrontEndPair pair;
      pair.frame = k;
      std::vector<int> ids;  // the manager's, with manage_points
      if (name == "truth") {
        pair.matches = matcher(k, a, next);
      } else if (name == "guided") {
        std::vector<int> followed_ids;  // tracks: the manager's id of each corner
        if (o.tracks) {
          if (k == 0) track_manager.Select(0, guided_corners());
          for (const auto& [id, p] : track_manager.interest_points()) followed_ids.push_back(id), pair.corners.push_back(p.pixel);
        } else {
          pair.corners = guided_corners();
        }
        std::vector<size_t> corner_of_match;
        pair.matches = GuidedMatches(a, next, camera, world_from_1, world_from_2, rec.pose_uncertainty, pair.corners, o.guided,
                                     &pair.rejects, &corner_of_match);
        if (o.tracks) {
          for (size_t c : corner_of_match) ids.push_back(followed_ids[c]);
        }
      } else if (name == "unguided") {
        Eigen::Matrix3d essential;
        pair.matches =
            UnguidedMatches(a, next, camera, o.unguided, &pair.rejects, o.unguided.densify ? nullptr : &pair.corners, &essential);
        if (o.unguided.densify) {
          pair.corners = guided_corners();
          pair.matches = Densify(a, next, camera, pair.matches, essential, pair.corners, o, &pair.rejects);
        }
      } else if (o.manage_points) {
        if (k == 0) manager.Select(0, DetectCorners(a, matching));
        std::vector<int> all_ids;
        std::vector<Eigen::Vector2d> from;
        for (const auto& [id, p] : manager.interest_points()) all_ids.push_back(id), from.push_back(p.pixel);
        const auto to = TrackPoints(a, next, from, matching);
        std::map<int, Eigen::Vector2d> tracked;
        for (size_t i = 0; i < all_ids.size(); ++i) {
          if (to[i]) tracked[all_ids[i]] = *to[i];
        }
        manager.Track(k + 1, tracked);
        pair.corners = from;
        for (size_t i = 0; i < all_ids.size(); ++i) {
          if (to[i] && manager.interest_points().count(all_ids[i]))
            pair.matches.push_back({from[i], *to[i]}), ids.push_back(all_ids[i]);
        }
      } else if (matcher) {
        pair.matches = matcher(k, a, next);
      } else {
        pair.matches = MatchFrames(a, next, matching);
      }
      if (name != "truth" && name != "guided" && name != "unguided") {
        // The earlier front ends: the dissertation's dominant-flow rule. The others have their own
        // gates. The front end's score sees what it delivers, as the methods do.
        const std::vector<char> keep = DominantFlowInliers(pair.matches);
        std::vector<Match> kept;
        std::vector<int> kept_ids;
        for (size_t i = 0; i < keep.size(); ++i) {
          if (!keep[i]) continue;
          kept.push_back(pair.matches[i]);
          if (!ids.empty()) kept_ids.push_back(ids[i]);
        }
        pair.rejects["dominant_flow"] = static_cast<int>(pair.matches.size() - kept.size());
        pair.matches = std::move(kept), ids = std::move(kept_ids);
      }
      core::Rng rng = core::Rng::Stream(seed, "algos.recon.pixel_noise." + name, static_cast<std::uint64_t>(k));
      delivered[name] = Deliver(pair.matches, ids, o, camera, rng);
      out.front_ends[name].push_back(std::move(pair));
    }
    const Delivered chained = o.tracks ? delivered["guided"] : Delivered{};  // before any subset
    for (auto& [name, d] : delivered) {
      core::Rng pick = core::Rng::Stream(seed, "algos.recon.subset." + name, static_cast<std::uint64_t>(k));
      d = Subset(d, o.max_matches_per_pair, pick);
    }
    const auto add = [&](core::MethodResult& m, const Delivered& d, size_t i, const Eigen::Vector3d& world) {
      m.points.push_back({k, d.detected[i].p1, d.detected[i].p2, world});
    };
    // Plücker lines from the reported poses, one correspondence at a time.
    core::MethodResult& plucker = out.methods["plucker"];
    const Delivered& dp = delivered[plucker.matches];
    plucker.attempted += static_cast<int>(dp.x1.size());
    std::vector<size_t> triangulated;  // which correspondences Plücker reconstructed
    std::vector<Eigen::Vector3d> plucker_points;
    std::vector<TriangulatedPoint> lines(dp.x1.size());  // every correspondence's result, for the manager
    {
      const Stopwatch watch(&out.solve_seconds["plucker"]);
      for (size_t i = 0; i < dp.x1.size(); ++i) {
        const TriangulatedPoint& t = lines[i] = TriangulatePlucker(world_from_1, dp.x1[i], world_from_2, dp.x2[i]);
        if (t.ok()) {
          add(plucker, dp, i, t.point);
          triangulated.push_back(i), plucker_points.push_back(t.point);
        } else {
          ++plucker.failures[t.status == TriangulationStatus::kNearParallel ? "near_parallel" : "behind_camera"];
        }
      }
    }
    if (o.bundle_adjust) {
      // Bundle adjustment from the Plücker points (same matches): points and the second camera's
      // motion refined; points whose reprojection stays above the bound are dropped and counted.
      const Stopwatch watch(&out.solve_seconds["bundle_adjusted"]);
      core::MethodResult& ba = out.methods["bundle_adjusted"];
      ba.attempted += static_cast<int>(dp.x1.size());
      std::vector<Eigen::Vector2d> y1, y2;
      for (size_t i : triangulated) y1.push_back(dp.x1[i]), y2.push_back(dp.x2[i]);
      BundleAdjustOptions bo;
      bo.focal_px = camera.fx;
      const BundleAdjustResult r = BundleAdjustPair(world_from_1, world_from_2, y1, y2, plucker_points, bo);
      if (triangulated.size() < dp.x1.size())
        ba.failures["not_triangulated"] += static_cast<int>(dp.x1.size() - triangulated.size());
      if (!r.ok && !triangulated.empty()) {
        ba.failures["solver_failed"] += static_cast<int>(triangulated.size());
      } else {
        const core::Rigid3d c1_from_world = world_from_1.Inverse(), c2_from_world = r.world_from_camera2.Inverse();
        for (size_t j = 0; j < triangulated.size(); ++j) {
          if (!r.in_front[j]) {
            ++ba.failures["behind_camera"];
            continue;
          }
          const Eigen::Vector3d c1 = c1_from_world * r.points[j], c2 = c2_from_world * r.points[j];
          const double e1 = camera.fx * (c1.hnormalized() - y1[j]).norm(), e2 = camera.fx * (c2.hnormalized() - y2[j]).norm();
          if (!(std::max(e1, e2) <= ba_bound_px)) {
            ++ba.failures["reprojection_above_bound"];
            continue;
          }
          add(ba, dp, triangulated[j], r.points[j]);
        }
      }
    }
    if (o.tracks) {
      // Each guided match extends its track (or opens one); the manager drops what it must (lost,
      // overlapping, at the edge, or whose track no longer reprojects within its threshold: that
      // last view is the bad link and is dropped); ended tracks are triangulated; new corners.
      const Stopwatch watch(&out.solve_seconds["plucker_tracks"]);
      const Delivered& dg = chained;
      std::map<int, Eigen::Vector2d> moved;
      std::map<int, double> reprojection;
      for (size_t i = 0; i < dg.ids.size(); ++i) {
        const int id = dg.ids[i];
        auto [it, fresh] = open_tracks.try_emplace(id);
        Track& t = it->second;
        if (fresh) {
          t.first_frame = k;
          t.rng = core::Rng::Stream(seed, "algos.recon.pixel_noise.track", static_cast<std::uint64_t>(id));
          if (!t.Add(dg.detected[i].p1, o, camera)) continue;
        }
        if (!t.Add(dg.detected[i].p2, o, camera)) continue;
        moved[id] = dg.detected[i].p2;
        const std::vector<core::Rigid3d> poses = t.Poses(rec);
        const TriangulatedPoint p = TriangulatePluckerViews(poses, t.x);
        reprojection[id] = p.ok() ? TrackReprojectionPx(t, poses, p.point, camera) : std::numeric_limits<double>::infinity();
      }
      track_manager.Track(k + 1, moved);
      track_manager.Reproject(k + 1, reprojection);
      std::set<int> bad_link;
      for (; events_seen < track_manager.events().size(); ++events_seen) {
        const PointEventRecord& e = track_manager.events()[events_seen];
        if (e.event == PointEvent::kRemovedReprojection) bad_link.insert(e.id);
      }
      for (auto it = open_tracks.begin(); it != open_tracks.end();) {
        if (track_manager.interest_points().count(it->first)) {
          ++it;
          continue;
        }
        if (bad_link.count(it->first)) it->second.DropLast();
        close_track(it->second);
        it = open_tracks.erase(it);
      }
      next_corners = GuidedCorners(next, o.guided, matching);
      track_manager.Select(k + 1, *next_corners);
    }
    if (o.manage_points) {
      // The robot's own check: each Plücker vertex reprojected by the reported poses into both
      // views, against the pixels it was made from; then new points for the ones gone.
      std::map<int, double> reprojection;
      for (size_t i = 0; i < dp.x1.size(); ++i) {
        const TriangulatedPoint& t = lines[i];
        const auto r1 = camera.Project(world_from_1.Inverse() * t.point);
        const auto r2 = camera.Project(world_from_2.Inverse() * t.point);
        reprojection[dp.ids[i]] = t.ok() && r1 && r2
                                      ? std::max((*r1 - dp.measured[i].p1).norm(), (*r2 - dp.measured[i].p2).norm())
                                      : std::numeric_limits<double>::infinity();
      }
      manager.Reproject(k + 1, reprojection);
      manager.Select(k + 1, DetectCorners(next, matching));
    }
    // DLT from the same poses, kept only in front of both reported cameras (cheirality).
    {
      const Stopwatch watch(&out.solve_seconds["dlt"]);
      core::MethodResult& dlt = out.methods["dlt"];
      const Delivered& dd = delivered[dlt.matches];
      dlt.attempted += static_cast<int>(dd.x1.size());
      const auto dlt_points = TriangulateDlt(world_from_1, dd.x1, world_from_2, dd.x2);
      for (size_t i = 0; i < dd.x1.size(); ++i) {
        if (!dlt_points[i]) {
          ++dlt.failures["at_infinity"];
        } else if (!InFront(world_from_1, *dlt_points[i]) || !InFront(world_from_2, *dlt_points[i])) {
          ++dlt.failures["behind_camera"];
        } else {
          add(dlt, dd, i, *dlt_points[i]);
        }
      }
    }
    // The 8-point algorithm: motion from the images, scale from the reported baseline.
    const double baseline = (world_from_2.translation - world_from_1.translation).norm();
    EightPointOptions eight;
    eight.baseline_m = baseline;
    eight.model_selection = o.eight_point_model_selection;
    RansacOptions ransac;
    ransac.max_residual = threshold;
    ransac.seed = seed + static_cast<std::uint64_t>(k);
    for (const char* name : {"eight_point", "eight_point_ransac"}) {
      const Stopwatch watch(&out.solve_seconds[name]);
      core::MethodResult& m = out.methods[name];
      const Delivered& d = delivered[m.matches];
      m.attempted += static_cast<int>(d.x1.size());
      std::vector<char> inliers(d.x1.size(), 1);
      const EightPointResult r = std::string(name) == "eight_point" ? EightPoint(d.x1, d.x2, eight)
                                                                    : EightPointRansac(d.x1, d.x2, eight, ransac, &inliers);
      if (!r.ok()) {
        ++m.failures[r.status == EightPointStatus::kTooFewPoints       ? "too_few_points"
                     : r.status == EightPointStatus::kDegenerate       ? "degenerate"
                     : r.status == EightPointStatus::kPlanarOrRotation ? "planar_or_rotation"
                                                                       : "no_positive_depth"];
        continue;
      }
      size_t next_point = 0;
      for (size_t i = 0; i < d.x1.size(); ++i) {
        if (!inliers[i]) continue;
        add(m, d, i, world_from_1 * r.points_in_camera1[next_point++]);
      }
    }
    // OpenCV's 5-point with the same scale.
    {
      const Stopwatch watch(&out.solve_seconds["opencv_5pt"]);
      core::MethodResult& five = out.methods["opencv_5pt"];
      const Delivered& df = delivered[five.matches];
      five.attempted += static_cast<int>(df.x1.size());
      const FivePointResult f = FivePointOpenCv(df.x1, df.x2, threshold, baseline, static_cast<int>(seed + k));
      if (!f.ok) {
        ++five.failures["no_solution"];
      } else {
        for (size_t i = 0; i < df.x1.size(); ++i) {
          if (f.inlier_mask[i] && f.points_in_camera1[i].z() > 0) add(five, df, i, world_from_1 * f.points_in_camera1[i]);
        }
      }
    }
  }
  if (o.tracks) {
    const Stopwatch watch(&out.solve_seconds["plucker_tracks"]);
    for (const auto& [id, t] : open_tracks) close_track(t);  // the tracks seen in the last frame
  }
  if (o.surface_cell_m > 0) {
    // The grid faces the way the cameras looked, on average, as reported.
    Eigen::Vector3d view = Eigen::Vector3d::Zero();
    for (const core::StampedPose& p : rec.reported_poses) view += p.pose.rotation * Eigen::Vector3d::UnitZ();
    SurfaceGridOptions grid;
    grid.cell_m = o.surface_cell_m;
    for (auto& [name, m] : out.methods) {
      std::vector<Eigen::Vector3d> world;
      for (const core::ReconstructedPoint& p : m.points) world.push_back(p.world);
      m.surface = FitSurfaceGrid(world, view, grid);
    }
  }
  if (o.manage_points) {
    static const char* const kNames[] = {"selected",  "removed_lost",  "removed_overlap", "removed_edge", "removed_reprojection",
                                         "candidate", "base_selected", "base_removed"};
    for (const char* name : kNames) out.interest_point_events[name] = 0;
    for (const PointEventRecord& e : manager.events()) ++out.interest_point_events[kNames[static_cast<int>(e.event)]];
  }
  return out;
}

}  // namespace grove::algos
