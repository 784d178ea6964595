// The trackers on a rendered sequence, scored against each feature's true motion: the sky mask
// leaves no feature without a surface, Lucas–Kanade tracks the canopy to a few pixels, the
// active mesh holds features through frames where they are hidden, and the metrics repeat.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/error.h"
#include "core/file_io.h"
#include "core/ids.h"
#include "eval/camera_truth.h"
#include "eval/metrics_json.h"
#include "support/metrics.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = R"(name: tracking_small
seed: 5
grove: {rows: 1, trees_per_row: 2, row_spacing_m: 6.0, canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]}}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, speed_mps: 0.4, start_margin_m: 0.0, duration_s: 5.5,
            camera_mount: {z_m: 1.2, yaw_deg: 90}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 1.0}
pipeline:
  tracking: {enabled: true, features: 200, first_frame: 35}
)";

TEST(TrackingTest, TrackersOnARenderedSequenceAreScoredAgainstTheTrueMotion) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "t.yaml") << kScenario;
  const auto a = testing::RunGrove("run t.yaml --out a", dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const fs::path metrics = dir.path() / "a/metrics.json";
  const std::map<std::string, double> m = testing::ReadMetrics(metrics);
  for (const char* t : {"lk", "lk_nodes", "active_mesh", "active_tree"}) {
    const std::string k = std::string("tracking.") + t + ".";
    // The gate has work here: corners on leaf silhouettes that do not track back.
    EXPECT_GT(m.at(k + "rejects.forward_backward"), 0) << t;
    EXPECT_GT(m.at(k + "rejects.residual"), 0) << t;  // patches that parallax changed
    EXPECT_GT(m.at(k + "features"), 50) << t;
    EXPECT_EQ(m.at(k + "no_truth"), 0) << t;  // the sky mask
    EXPECT_GT(m.at(k + "median_error_px"), 0.0) << t;
    EXPECT_LT(m.at(k + "median_error_px"), 20.0) << t;
    EXPECT_GT(m.at(k + "mean_lifetime_frames"), 1.0) << t;
  }
  // The node trackers share frame 0's corners: the tree's upper layers are scored apart, and on
  // the pairs all three hold, the tree's first layer follows the same measurements as LK alone.
  EXPECT_GT(m.at("tracking.active_tree_upper_layers.features"), 0);
  EXPECT_NEAR(m.at("tracking_common.active_tree.median_error_px"), m.at("tracking_common.lk_nodes.median_error_px"),
              0.1 * m.at("tracking_common.lk_nodes.median_error_px"));
  // One frame after detection Lucas–Kanade is within a couple of pixels of the true motion; it
  // then drifts (~0.5 px a frame here: corners on leaf silhouettes slide between the front and
  // the back surface), which is what error_by_age.csv shows.
  const std::string by_age = core::ReadFile(dir.path() / "a/tracking/error_by_age.csv");
  const size_t row = by_age.find("\nlk,1,");
  ASSERT_NE(row, std::string::npos) << by_age;
  EXPECT_LT(std::strtod(by_age.c_str() + row + 6, nullptr), 2.5);
  EXPECT_GT(m.at("tracking.active_mesh.held_through_occlusion"), 0);
  EXPECT_GT(m.at("tracking.active_tree.held_through_occlusion"), 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "a/tracking/timing.csv").rfind("tracker,ms_per_frame\nlk,", 0), 0u);
  // Same scenario, same seed: the same metrics (timings stay out of metrics.json).
  const auto b = testing::RunGrove("run t.yaml --out b", dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(core::ReadFile(dir.path() / "b/metrics.json"), core::ReadFile(metrics));
}

constexpr const char* kOccluded = R"(name: tracking_occluded
seed: 5
grove: {rows: 1, trees_per_row: 2, row_spacing_m: 6.0, canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]},
        occluders: {spacing_m: 0.8, offset_m: 2.2, sway_amplitude_deg: 15}}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, speed_mps: 0.4, start_margin_m: 0.0, duration_s: 4.0,
            camera_mount: {z_m: 1.2, yaw_deg: 90}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 1.0}
pipeline:
  tracking: {enabled: true, features: 200, first_frame: 10}
)";

// Swaying branches between the camera and the row: their ids and per-frame poses are truth, a
// point on a branch carried by its pose lands on the same branch in the next frame, the trackers
// are scored through the frames the branches hide, and a malformed pose file names its line.
TEST(TrackingTest, SwayingOccludersAreGeometryWithTheirOwnTruth) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "o.yaml") << kOccluded;
  const auto r = testing::RunGrove("run o.yaml --out a", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path run = dir.path() / "a";
  eval::CameraTruth truth(run);
  const std::string poses = core::ReadFile(run / "truth/occluder_poses.csv");
  const long lines = std::count(poses.begin(), poses.end(), '\n');
  ASSERT_GT(lines, truth.frames());
  EXPECT_EQ((lines - 1) % truth.frames(), 0) << "one pose per occluder per frame";
  int on_branch = 0, carried = 0, landed = 0;
  for (int frame = 10; frame + 1 < truth.frames(); ++frame) {
    for (int v = 2; v < truth.camera().height; v += 4) {
      for (int u = 2; u < truth.camera().width; u += 4) {
        const Eigen::Vector2d pixel(u, v);
        const std::uint32_t id = truth.IdAt(frame, pixel);
        if (core::ClassOfId(id) != core::IdClass::kOccluder) continue;
        ++on_branch;
        const auto world = truth.PointAt(frame, pixel);
        ASSERT_TRUE(world);
        const auto next = eval::ProjectTrue(truth, truth.Carry(*world, id, frame, frame + 1), frame + 1);
        if (!next || !next->visible) continue;
        ++carried;
        landed += core::TreeOfId(truth.IdAt(frame + 1, next->pixel)) == core::TreeOfId(id);
      }
    }
  }
  EXPECT_GT(on_branch, 200);
  EXPECT_GT(carried, 0.7 * on_branch);
  EXPECT_GT(landed, 0.97 * carried) << landed << " of " << carried;
  const std::map<std::string, double> m = testing::ReadMetrics(run / "metrics.json");
  for (const char* t : {"lk", "active_mesh", "active_tree"}) {
    const std::string k = std::string("tracking.") + t + ".";
    EXPECT_GT(m.at(k + "hidden_by_occluder"), 0) << t;
  }
  EXPECT_GT(m.at("tracking.lk.on_occluder"), 0);

  // A malformed pose file is named with its line.
  std::ofstream(run / "truth/occluder_poses.csv") << "frame,occluder,t_s,tx,ty,tz,qx,qy,qz,qw\n0,1,0,1,2\n";
  eval::CameraTruth broken(run);
  try {
    broken.Carry(Eigen::Vector3d::Zero(), core::MakeId(core::IdClass::kOccluder, 1, 0), 0, 1);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("occluder_poses.csv:2: expected frame,occluder,t_s,tx,ty,tz,qx,qy,qz,qw"),
              std::string::npos)
        << e.what();
  }
}

// The dissertation's assumptions: every feature measured where it truly is (measurement: truth),
// plus σ = 2 px of Gaussian noise, and its models as printed beside the repaired ones.
TEST(TrackingTest, TruePositionsWithNoiseAndTheModelsAsPrinted) {
  testing::ScratchDir dir;
  std::string scenario = kScenario;
  const std::string from = "first_frame: 35}";
  scenario.replace(scenario.find(from), from.size(),
                   "first_frame: 35, measurement: truth, noise_px: 2, mesh_alpha: both, tree_noise: both}");
  std::ofstream(dir.path() / "t.yaml") << scenario;
  const auto r = testing::RunGrove("run t.yaml --out a", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::map<std::string, double> m = testing::ReadMetrics(dir.path() / "a/metrics.json");
  // Lucas–Kanade's place taken by the truth, the nodes are the noise itself: |n| of a 2-D
  // Gaussian has the median σ √(2 ln 2) = 2.355 px (Rayleigh), whatever the frame. (The truth
  // and the scorer share their reference, so this checks the plumbing: frame numbers, origins.)
  EXPECT_NEAR(m.at("tracking.lk_nodes.median_error_px"), 2.0 * std::sqrt(2.0 * std::log(2.0)), 0.12);
  // No accumulation: the slope's standard error here is ~0.005 px a frame (~2,000 samples).
  EXPECT_NEAR(m.at("tracking.lk_nodes.error_growth_px_per_frame"), 0.0, 0.03);
  EXPECT_EQ(m.count("tracking.lk_nodes.rejects.forward_backward"), 0u);  // no gate ran: absent, not 0
  for (const char* t : {"active_mesh_as_printed", "active_tree_per_layer_noise", "active_tree_per_layer_noise_upper_layers"}) {
    EXPECT_GT(m.at(std::string("tracking.") + t + ".features"), 50) << t;
  }
  EXPECT_EQ(m.count("tracking_common.active_mesh_as_printed.features"), 0u);  // the variants apart
  // Less noise higher up (σ/2, σ/4): the upper layers follow closer than with equal noise.
  EXPECT_LT(m.at("tracking.active_tree_per_layer_noise_upper_layers.median_error_px"),
            0.75 * m.at("tracking.active_tree_upper_layers.median_error_px"));
  // A mesh node moves by its neighbours' forces, not its own measurement: under parallax and
  // noise both α's end far from where the node is measured (the unit tests have their exact
  // motions); the tree's first layer takes its own flow where it agrees with its parent's.

  for (const char* t : {"active_mesh", "active_mesh_as_printed"}) {
    EXPECT_GT(m.at(std::string("tracking.") + t + ".median_error_px"), 1.5 * m.at("tracking.lk_nodes.median_error_px")) << t;
  }
  EXPECT_LT(m.at("tracking.active_tree.median_error_px"), 1.5 * m.at("tracking.lk_nodes.median_error_px"));
}

constexpr const char* kDetection = R"(name: detection_small
seed: 9
grove:
  rows: 1
  trees_per_row: 1
  canopy: {height_m: [2.4, 2.4], radius_m: [1.35, 1.35]}
  leaves: {area_density_m2_per_m3: 8.0}
  fruit: {per_tree: 250, ripe_fraction: 0.5}
platform:
  type: arm
  arm: {base_x_m: 0.0, base_y_m: -2.9, base_z_m: 0.5, base_yaw_deg: 90,
        path: {tree: 1, width_m: 0.6, height_m: 0.4, shots: 12, standoff_m: 0.38, stop_s: 1}}
sensors:
  camera: {preset: dissertation_table_8_1}
pipeline:
  detection: {enabled: true}
)";

// Fruit detection on the arm's frames, scored by the fruit each frame truly shows: the colour
// detector finds ripe fruit and never green ones; leaf detection's round patches find both.
TEST(DetectionTest, FruitIsScoredAgainstTheFruitEachFrameShows) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "d.yaml") << kDetection;
  const auto r = testing::RunGrove("run d.yaml --out a", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path metrics = dir.path() / "a/metrics.json";
  const std::map<std::string, double> m = testing::ReadMetrics(metrics);
  EXPECT_GT(m.at("detection.shape.all.ripe.visible"), 3);
  EXPECT_GT(m.at("detection.shape.all.unripe.visible"), 3);
  EXPECT_GT(m.at("detection.colour.all.ripe.recall"), 0.5);
  EXPECT_EQ(m.at("detection.colour.all.unripe.recall"), 0.0);
  EXPECT_GT(m.at("detection.colour.all.precision"), 0.5);
  // Leaf detection's points are colour-blind: they land on green fruit that colour never finds.
  EXPECT_GT(m.at("detection.leaf_points.all.unripe.recall"), 0.3);
  EXPECT_GT(m.at("detection.shape.all.unripe.recall"), m.at("detection.colour.all.unripe.recall"));
  // The colour detector beats chance at its own detection count; the sun (south-east, 50° up)
  // is behind the camera looking north: every frame front-lit.
  EXPECT_GT(m.at("detection.colour.all.f1"), 2 * m.at("detection.chance_colour.all.f1"));
  EXPECT_EQ(m.at("detection.shape.front_lit.frames"), m.at("detection.shape.all.frames"));
  EXPECT_EQ(m.count("detection.shape.backlit.frames"), 0u);
  EXPECT_GT(m.at("detection.leaf_patches_per_frame"), 30);  // one a segment
  // The automatic segment size follows the leaves (1–3 cm across, 20–60 px at 0.38 m), not the
  // sky or the noise (a backlit frame gave 2 px before).
  EXPECT_GE(m.at("detection.segment_size_px"), 5);
  EXPECT_LE(m.at("detection.segment_size_px"), 25);
  for (const char* e : {"none", "equalize", "hsv_value", "sharpen", "emboss"}) {
    EXPECT_GT(m.at(std::string("detection.enhancement.") + e + ".corners_per_frame"), 10) << e;
  }
  // Fig 5-2: the embossing filter spreads corners more evenly than the raw frame.
  EXPECT_GT(m.at("detection.enhancement.emboss.coverage"), m.at("detection.enhancement.none.coverage"));
}

}  // namespace
}  // namespace grove
