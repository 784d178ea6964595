// The reconstruction chain on a Recording with known geometry: the bare textured ground seen from
// above while the camera slides sideways. Every method's vertices are scored against the truth.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "algos/recon/two_view_pipeline.h"
#include "core/recording.h"
#include "eval/camera_truth.h"
#include "eval/match_score.h"
#include "eval/metrics_json.h"
#include "eval/recon_score.h"
#include "scenes/grove.h"
#include "sensors/camera.h"
#include "sensors/camera_recorder.h"
#include "support/test_support.h"

namespace grove {
namespace {

TEST(ReconPipelineTest, GroundFromAboveIsReconstructedToMillimetres) {
  testing::ScratchDir dir;
  scenes::GroveOptions g;
  g.trees_per_row = 1;
  g.missing_fraction = 1.0;       // no trees: the ground alone
  g.ground.texture_tile_m = 1.5;  // one soil tile spans the view: no repeats to mismatch
  const scenes::Grove grove = scenes::BuildGrove(g, 5);
  sensors::CameraOptions c;
  c.preset = sensors::CameraPreset::kTable8_1;
  c.ApplyPreset();
  c.image_noise_sigma = 1.0;
  sensors::CameraRenderer renderer(grove, c);
  sensors::CameraRecorder recorder(dir.path(), renderer.model());
  for (int k = 0; k < 7; ++k) {  // 1.2 m up, looking straight down, 8 cm apart
    const core::Rigid3d pose = core::WorldFromCameraLooking(Eigen::Vector3d(0.08 * k, 0.0, 1.2), 0.0, std::numbers::pi / 2, 0.0);
    recorder.Add(k, k, renderer.Render(pose, 1, static_cast<std::uint64_t>(k)), pose, pose);
  }
  recorder.Finish();
  const core::CameraRecording recording = core::LoadCameraRecording(dir.path());
  ASSERT_EQ(recording.frames.size(), 7u);
  algos::ReconstructOptions o;
  o.features = algos::FrontEnd::kHarris;  // the dissertation's default; the smooth soil has too little contrast for SIFT
  const auto results = algos::ReconstructPairs(recording, o, 1).methods;
  eval::CameraTruth camera_truth(dir.path());
  const auto scores = eval::ScoreReconstruction(results, camera_truth);
  for (const auto& [name, s] : scores) {
    std::printf("%-20s %4d points, median %.4f m, p95 %.4f m\n", name.c_str(), s.points, s.median_error_m.value_or(-1),
                s.p95_error_m.value_or(-1));
  }
  // Known poses: Plücker lines and DLT land on the ground to millimetres (a 0.1 px tracking
  // error is 2.4 mm of depth at 1.2 m over an 8 cm baseline).
  EXPECT_GT(scores.at("plucker").points, 1000);
  EXPECT_GT(scores.at("plucker").reconstructed_fraction, 0.95);
  EXPECT_LT(*scores.at("plucker").median_error_m, 0.004);
  EXPECT_LT(*scores.at("dlt").median_error_m, 0.004);
  // A plane is degenerate for the 8-point algorithm; with image noise its Kronecker system is no
  // longer rank-deficient, and model selection (GRIC against a homography) refuses every pair.
  for (const char* m : {"eight_point", "eight_point_ransac"}) {
    EXPECT_EQ(scores.at(m).points, 0) << m;
    EXPECT_EQ(results.at(m).failures.at("planar_or_rotation"), 6) << m;
    // Nothing scored is not measured: null, never 0.
    EXPECT_FALSE(scores.at(m).median_error_m) << m;
    EXPECT_FALSE(scores.at(m).outlier_share) << m;
    EXPECT_FALSE(scores.at(m).reprojection_second_median_px) << m;
  }
  eval::MetricsSections sections;  // the recon section alone
  sections.recon = &scores;
  eval::WriteMetrics(sections, dir.path() / "metrics.json");
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "metrics.json"));

  // The same with one managed point set tracked through the sequence (Fig 8-3): points leave
  // through the edge the flow moves them toward and are topped up; accuracy stays at millimetres.
  algos::ReconstructOptions managed = o;
  managed.manage_points = true;
  const algos::Reconstruction managed_run = algos::ReconstructPairs(recording, managed, 1);
  const std::map<std::string, int>& events = managed_run.interest_point_events;
  const auto tracked = eval::ScoreReconstruction(managed_run.methods, camera_truth);
  EXPECT_GT(tracked.at("plucker").points, 350);  // of 300 kept, many lost at 50 px of flow a frame
  EXPECT_LT(*tracked.at("plucker").median_error_m, 0.004);
  EXPECT_GT(events.at("selected"), 600);
  EXPECT_GT(events.at("removed_edge"), 0);
  EXPECT_GT(events.at("candidate"), 200);
  EXPECT_GE(events.at("base_selected"), 8);  // once 4 reprojection samples have converged

  // Guided matches chained into tracks (tracks: true): the flat ground leaves the frame only at
  // its edges, so most points are followed through several of the 7 frames; each track's point,
  // from all its views, is closer to the truth than the pairs' two-view points.
  algos::ReconstructOptions chained = o;
  chained.features = algos::FrontEnd::kGuided;
  chained.guided.near_m = 0.5, chained.guided.far_m = 3.0;
  chained.tracks = true;
  const auto chained_scores = eval::ScoreReconstruction(algos::ReconstructPairs(recording, chained, 1).methods, camera_truth);
  const eval::ReconScore& tracks = chained_scores.at("plucker_tracks");
  const eval::ReconScore& pairs_of_tracks = chained_scores.at("plucker");
  std::printf("tracks: %d points, median %.5f m, p95 %.5f m, %.1f views (max %d); pairs: %d points, median %.5f m, p95 %.5f m\n",
              tracks.points, tracks.median_error_m.value_or(-1), tracks.p95_error_m.value_or(-1),
              tracks.median_views.value_or(-1), tracks.max_views, pairs_of_tracks.points,
              pairs_of_tracks.median_error_m.value_or(-1), pairs_of_tracks.p95_error_m.value_or(-1));
  EXPECT_EQ(tracks.matches, "guided");
  EXPECT_GT(tracks.points, 300);
  EXPECT_GE(*tracks.median_views, 3.0);
  EXPECT_EQ(tracks.max_views, 7);
  EXPECT_LT(*tracks.median_error_m, 0.9 * *pairs_of_tracks.median_error_m);
  EXPECT_LT(*tracks.p95_error_m, *pairs_of_tracks.p95_error_m);

  // The truth-correspondence control: a pixel grid matched by the true geometry. Without noise
  // every method is exact (the truth is the same 16-bit depth the matches came from).
  eval::CameraTruth truth(dir.path());
  std::vector<Eigen::Vector2d> grid;
  for (int v = 6; v < 480; v += 12) {
    for (int u = 6; u < 640; u += 12) grid.emplace_back(u, v);
  }
  // True flow against an analytic plane: each grid pixel's ray through the lens meets the ground
  // z = 0, and that point through the lens of the next camera is where TrueMatches puts it (the
  // camera looks straight down from 1.2 m, so the 16-bit millimetre depth it reads is exact).
  const auto flow = eval::TrueMatches(truth, 0, grid);
  ASSERT_GT(flow.size(), 1500u);
  double worst = 0.0;
  for (const core::PixelMatch& m : flow) {
    const core::Rigid3d& a = truth.WorldFromCamera(0);
    const Eigen::Vector3d ray = a.rotation * *truth.camera().BackProject(m.p1);
    const Eigen::Vector3d ground = a.translation + ray * (-a.translation.z() / ray.z());
    const auto expected = truth.camera().Project(truth.WorldFromCamera(1).Inverse() * ground);
    ASSERT_TRUE(expected);
    worst = std::max(worst, (*expected - m.p2).norm());
  }
  EXPECT_LT(worst, 1e-9);  // px
  o.features = algos::FrontEnd::kTruth;
  const auto exact = algos::ReconstructPairs(recording, o, 1, [&](int k, const core::Image&, const core::Image&) {
                       return eval::TrueMatches(truth, k, grid);
                     }).methods;
  const auto exact_scores = eval::ScoreReconstruction(exact, truth);
  for (const char* m : {"plucker", "dlt", "opencv_5pt"}) {
    EXPECT_GT(exact_scores.at(m).points, 6 * 1500) << m;  // 6 pairs, most of the 2120-pixel grid
    EXPECT_LT(*exact_scores.at(m).rms_error_m, 1e-9) << m;
    EXPECT_LT(*exact_scores.at(m).reprojection_first_p95_px, 1e-6) << m;
    EXPECT_LT(*exact_scores.at(m).reprojection_second_p95_px, 1e-6) << m;
    EXPECT_EQ(*exact_scores.at(m).outlier_share, 0.0) << m;
  }
  // An exact plane is the 8-point algorithm's degenerate case (its Kronecker system has a
  // null space of more than one dimension): a status per pair, no vertices.
  for (const char* m : {"eight_point", "eight_point_ransac"}) {
    EXPECT_EQ(exact_scores.at(m).points, 0) << m;
    EXPECT_EQ(exact.at(m).failures.at("degenerate"), 6) << m;
  }

  // The matcher's own score against known errors: the exact flow is exact; moving every fourth
  // match 3 px along x leaves 75 % within 1 and 2 px and all within 5 px; a match whose second
  // pixel is right but whose first shows sky is not scored.
  std::vector<eval::PairMatchesToScore> pairs = {{0, grid, flow}};
  const eval::MatchScore exact_flow = eval::ScoreMatches(pairs, truth);
  EXPECT_EQ(exact_flow.matches, static_cast<int>(flow.size()));
  EXPECT_LT(*exact_flow.p95_error_px, 1e-9);
  EXPECT_EQ(*exact_flow.within_1px, 1.0);
  EXPECT_EQ(*exact_flow.corners_visible, static_cast<double>(flow.size()) / grid.size());
  EXPECT_EQ(*exact_flow.recall_2px, 1.0);  // the grid's cells, each holding its own exact match
  for (size_t i = 0; i < flow.size(); i += 4) pairs[0].matches[i].p2.x() += 3.0;
  const eval::MatchScore moved_flow = eval::ScoreMatches(pairs, truth);
  const double moved_share = static_cast<double>((flow.size() + 3) / 4) / flow.size();
  EXPECT_NEAR(*moved_flow.within_2px, 1.0 - moved_share, 1e-12);
  EXPECT_NEAR(*moved_flow.within_1px, 1.0 - moved_share, 1e-12);
  EXPECT_EQ(*moved_flow.within_5px, 1.0);
  EXPECT_NEAR(*moved_flow.p95_error_px, 3.0, 1e-9);
  EXPECT_NEAR(*moved_flow.recall_2px, 1.0 - moved_share, 1e-12);
  // Nothing to score: null, never 0.
  const eval::MatchScore nothing = eval::ScoreMatches({{0, {}, {}}}, truth);
  EXPECT_FALSE(nothing.median_error_px);
  EXPECT_FALSE(nothing.within_2px);
  EXPECT_FALSE(nothing.corners_visible);

  // The 3-D score against known errors: every tenth exact vertex moved 5 cm (an outlier at over
  // 1 in): the outlier share is that tenth, the median stays exact, p95 is the 5 cm.
  std::map<std::string, core::MethodResult> spoiled = {{"plucker", exact.at("plucker")}};
  auto& points = spoiled.at("plucker").points;
  for (size_t i = 0; i < points.size(); i += 10) points[i].world.z() += 0.05;
  const eval::ReconScore o10 = eval::ScoreReconstruction(spoiled, truth).at("plucker");
  EXPECT_NEAR(*o10.outlier_share, static_cast<double>((points.size() + 9) / 10) / points.size(), 1e-12);
  EXPECT_LT(*o10.median_error_m, 1e-9);
  EXPECT_NEAR(*o10.p95_error_m, 0.05, 1e-9);
  EXPECT_NEAR(*o10.rms_error_m, 0.05 * std::sqrt(*o10.outlier_share), 1e-9);
  // Every fiftieth moved 1 m instead: the RMS is the outliers' (1 m · √0.02), the trimmed RMS (the
  // best 95 %) and the p95 exact.
  spoiled.at("plucker").points = exact.at("plucker").points;
  for (size_t i = 0; i < points.size(); i += 50) points[i].world.z() += 1.0;
  const eval::ReconScore o2 = eval::ScoreReconstruction(spoiled, truth).at("plucker");
  const double share2 = static_cast<double>((points.size() + 49) / 50) / points.size();
  EXPECT_NEAR(*o2.outlier_share, share2, 1e-12);
  EXPECT_NEAR(*o2.rms_error_m, std::sqrt(share2), 1e-9);
  EXPECT_LT(*o2.trimmed_rms_error_m, 1e-9);
  EXPECT_LT(*o2.p95_error_m, 1e-9);

  // A similarity applied to exact vertices: large raw error, none after the Umeyama alignment.
  std::map<std::string, core::MethodResult> moved = {{"plucker", exact.at("plucker")}};
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  for (core::ReconstructedPoint& p : moved.at("plucker").points)
    p.world = 1.3 * (turn * p.world) + Eigen::Vector3d(0.5, -0.2, 0.1);
  const eval::ReconScore s = eval::ScoreReconstruction(moved, truth).at("plucker");
  EXPECT_GT(*s.median_error_m, 0.1);
  EXPECT_LT(*s.aligned_p95_error_m, 1e-9);
  EXPECT_EQ(s.aligned_pairs, 6);
  // A missing truth/ file is named.
  std::filesystem::remove(dir.path() / "truth/camera_poses.tum");
  try {
    eval::CameraTruth missing(dir.path());
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("truth/camera_poses.tum"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grove
