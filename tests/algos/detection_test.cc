// Leaf and fruit detection on synthetic images with known centres.
#include "algos/detection/enhancement.h"
#include "algos/detection/fruit_detection.h"
#include "algos/features/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/file_io.h"
#include "core/recording.h"
#include "core/rng.h"
#include "core/tum.h"
#include "eval/camera_truth.h"
#include "eval/detection_score.h"
#include "eval/tracking_score.h"
#include "core/ids.h"
#include "support/test_support.h"

namespace grove::algos {
namespace {

// A dark green canvas with bright leaf-like ellipses (and optional orange disks) at known centres.
core::Image Canvas(const std::vector<Eigen::Vector2d>& leaves, const std::vector<Eigen::Vector2d>& oranges) {
  core::Image img = core::Image::Make(320, 240, 3);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.Pixel8(x, y);
      p[0] = 20, p[1] = 50, p[2] = 20;
      for (const Eigen::Vector2d& c : leaves) {
        const double u = (x - c.x()) / 14.0, v = (y - c.y()) / 8.0;
        if (u * u + v * v <= 1.0) {
          const double shade = 1.0 - 0.5 * (u * u + v * v);  // brightest at the centre
          p[0] = static_cast<std::uint8_t>(60 * shade), p[1] = static_cast<std::uint8_t>(200 * shade), p[2] = 40;
        }
      }
      for (const Eigen::Vector2d& c : oranges) {
        if ((Eigen::Vector2d(x, y) - c).norm() <= 9.0) p[0] = 240, p[1] = 140, p[2] = 20;
      }
    }
  }
  return img;
}

TEST(LeafDetectionTest, FindsTheCentreOfEachSyntheticLeaf) {
  const std::vector<Eigen::Vector2d> centres = {{50, 50}, {130, 60}, {220, 45}, {70, 160}, {170, 170}, {260, 150}};
  LeafDetectionOptions o;
  o.segment_size_px = 4;
  const std::vector<Patch> found = DetectLeaves(Canvas(centres, {}), o);
  for (const Eigen::Vector2d& c : centres) {
    int near = 0;
    for (const Patch& p : found) near += (p.centre - c).norm() < 2.0;
    EXPECT_EQ(near, 1) << c.transpose();
  }
  EXPECT_EQ(found.size(), centres.size());
}

// A canopy of overlapping leaves (ellipses 28 × 16 px, shaded, random brightness), front-lit; and
// the same backlit: a third as bright, with sensor noise and sky specks between the leaves.
core::Image LeafCanopy(bool backlit) {
  core::Image img = core::Image::Make(320, 240, 3);
  core::Rng rng(11);
  std::vector<double> grey(320 * 240, 30.0);
  for (int leaf = 0; leaf < 900; ++leaf) {
    const double cx = rng.Uniform(0, 320), cy = rng.Uniform(0, 240), a = rng.Uniform(0, M_PI), b = rng.Uniform(90, 220);
    for (int y = std::max(0, int(cy) - 15); y < std::min(240, int(cy) + 16); ++y) {
      for (int x = std::max(0, int(cx) - 15); x < std::min(320, int(cx) + 16); ++x) {
        const double dx = x - cx, dy = y - cy;
        const double u = (dx * std::cos(a) + dy * std::sin(a)) / 14.0, v = (-dx * std::sin(a) + dy * std::cos(a)) / 8.0;
        if (u * u + v * v <= 1.0) grey[static_cast<size_t>(y * 320 + x)] = b * (1.0 - 0.4 * (u * u + v * v));
      }
    }
  }
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      double g = grey[static_cast<size_t>(y * 320 + x)];
      if (backlit) g = g / 3.0 + 2.0 * rng.Normal();
      std::uint8_t* p = img.Pixel8(x, y);
      const auto c = [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); };
      p[0] = c(0.4 * g), p[1] = c(g), p[2] = c(0.3 * g);
    }
  }
  if (backlit) {
    for (int speck = 0; speck < 150; ++speck) {  // light-blue sky through 2 × 2 gaps
      const int x = rng.UniformInt(0, 318), y = rng.UniformInt(0, 238);
      for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
          std::uint8_t* p = img.Pixel8(x + i, y + j);
          p[0] = 200, p[1] = 225, p[2] = 250;
        }
      }
    }
  }
  return img;
}

// The segment size follows the leaves (16 px across), lit from the front or from behind: neither
// the sky specks nor the noise of a dark frame set it.
TEST(FruitDetectionTest, AutoSegmentSizeFollowsTheLeavesFrontLitAndBacklit) {
  const int front = AutoSegmentSize(LeafCanopy(false)), back = AutoSegmentSize(LeafCanopy(true));
  std::printf("segment size: front-lit %d px, backlit %d px\n", front, back);
  EXPECT_GE(front, 4);
  EXPECT_LE(front, 12);
  EXPECT_GE(back, 4);
  EXPECT_LE(back, 12);
  EXPECT_LE(std::abs(front - back), std::max(2, front / 2));
}

TEST(FruitDetectionTest, OrangeDisksAreFoundByColourAndRoundPatchesByShape) {
  const std::vector<Eigen::Vector2d> oranges = {{60, 200}, {250, 60}};
  const core::Image img = Canvas({{150, 120}}, oranges);
  const std::vector<Eigen::Vector2d> by_colour = FruitByColour(img, FruitDetectionOptions{});
  ASSERT_EQ(by_colour.size(), 2u);
  for (const Eigen::Vector2d& c : oranges) {
    EXPECT_TRUE((by_colour[0] - c).norm() < 0.5 || (by_colour[1] - c).norm() < 0.5) << c.transpose();
  }
  // Shape: a disk is round (circularity near 1), a 14 × 8 ellipse much less so.
  Patch disk, leaf;
  disk.centre = {1, 1}, disk.area_px = 250, disk.circularity = 0.9;
  leaf.centre = {2, 2}, leaf.area_px = 250, leaf.circularity = 0.5;
  const auto round = FruitByShape({disk, leaf}, FruitDetectionOptions{});
  ASSERT_EQ(round.size(), 1u);
  EXPECT_EQ(round[0], disk.centre);
}

}  // namespace
}  // namespace grove::algos

namespace grove::algos {
namespace {

// A checker texture, its right half in deep shadow (a backlit canopy's dark side).
core::Image Backlit() {
  core::Image img = core::Image::Make(320, 240, 3);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const bool white = ((x / 12) + (y / 12)) % 2 == 0;
      const double level = (white ? 200.0 : 40.0) * (x < 160 ? 1.0 : 0.08);
      std::uint8_t* p = img.Pixel8(x, y);
      p[0] = p[1] = p[2] = static_cast<std::uint8_t>(level);
    }
  }
  return img;
}

TEST(EnhancementTest, EqualisationSpreadsCornersIntoTheShadowAndEachMethodIsDefined) {
  const core::Image img = Backlit();
  const auto plain = DetectCorners(Enhance(img, "none"), MatchingOptions{});
  const auto equalised = DetectCorners(Enhance(img, "equalize"), MatchingOptions{});
  EXPECT_LT(GridCoverage(plain, 320, 240), 0.6);      // the shadowed half gives (almost) none
  EXPECT_GT(GridCoverage(equalised, 320, 240), 0.9);  // equalised, both halves do
  for (std::string_view m : kEnhancements) {
    const core::Image e = Enhance(img, m);
    EXPECT_EQ(e.channels, 1) << m;
    EXPECT_EQ(e.width, 320) << m;
  }
  // The emboss kernel sums to 1: a flat image stays as it is.
  core::Image flat = core::Image::Make(8, 8, 3);
  std::fill(flat.data.begin(), flat.data.end(), 90);
  EXPECT_EQ(*Enhance(flat, "emboss").Pixel8(4, 4), 90);
  EXPECT_EQ(*Enhance(flat, "none").Pixel8(4, 4), 90);
  try {
    Enhance(flat, "clahe");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "Enhance: unknown method 'clahe'");
  }
  EXPECT_EQ(GridCoverage({{1, 1}, {100, 1}, {1, 100}, {319, 239}}, 320, 240), 4.0 / 16.0);
}

// A truth folder drawn by hand: an ideal 640×480 camera (f 500 px) at the origin looking along
// +z in both frames; fruit A (ripe) and B (unripe) 1 m ahead, 20 px in radius and wholly
// visible; fruit C (ripe) mostly hidden (only a sliver of its disk carries its id).
class DetectionTruth {
 public:
  static constexpr std::uint32_t kA = 1073807361, kB = 1073807362, kC = 1073807363;
  DetectionTruth() {
    namespace fs = std::filesystem;
    fs::create_directories(dir.path() / "camera");
    fs::create_directories(dir.path() / "truth/ids");
    core::WriteFileAtomic(dir.path() / "camera/intrinsics.yaml", core::IntrinsicsYaml(core::CameraModel{}));
    core::WriteFileAtomic(dir.path() / "truth/camera_poses.tum", core::TumLine(0.0, {}) + core::TumLine(1.0, {}));
    core::WriteFileAtomic(dir.path() / "truth/fruits.csv",
                          "id,tree,x_m,y_m,z_m,radius_m,ripe\n1073807361,1,-0.2,0,1,0.04,1\n"
                          "1073807362,1,0.2,0,1,0.04,0\n1073807363,1,0,0.2,1,0.04,1\n");
    core::Image ids = core::Image::Make(640, 480, 4);
    const auto paint = [&](std::uint32_t id, const Eigen::Vector2d& c, double min_du) {
      for (int v = 0; v < 480; ++v) {
        for (int u = 0; u < 640; ++u) {
          const Eigen::Vector2d d = Eigen::Vector2d(u, v) - c;
          if (d.norm() > 20.0 || d.x() < min_du) continue;
          for (int b = 0; b < 4; ++b) ids.Pixel8(u, v)[b] = static_cast<std::uint8_t>(id >> (8 * b));
        }
      }
    };
    paint(kA, a, -100), paint(kB, b, -100), paint(kC, c, 15.0);  // C: the sliver right of 15 px
    for (const char* f : {"truth/ids/000000.png", "truth/ids/000001.png"})
      core::WriteFileAtomic(dir.path() / f, core::EncodePng(ids));
  }
  testing::ScratchDir dir;
  const Eigen::Vector2d a{219.5, 239.5}, b{419.5, 239.5}, c{319.5, 339.5};
};

// One to one: of two detections in B the nearer matches and the other is false; a detection in
// the mostly hidden C is ignored; a backlit frame without detections has recall 0, precision null.
TEST(FruitDetectionScoreTest, OneToOneMatchingWithKnownCounts) {
  DetectionTruth t;
  eval::CameraTruth truth(t.dir.path());
  const std::vector<eval::FrameFruit> frames = {
      {0, "front_lit", {t.a, t.b + Eigen::Vector2d(3, 0), t.b - Eigen::Vector2d(5, 0), t.c, Eigen::Vector2d(50, 50)}},
      {1, "backlit", {}}};
  const auto scores = eval::ScoreFruitDetections(frames, truth);
  ASSERT_EQ(scores.size(), 3u);
  const eval::FruitDetectionScore& front = scores.at("front_lit");
  EXPECT_EQ(front.frames, 1);
  EXPECT_EQ(front.detections, 5);
  EXPECT_EQ(front.matched, 2);
  EXPECT_EQ(front.false_positives, 2);
  EXPECT_EQ(front.ignored, 1);
  EXPECT_EQ(front.ripe.visible, 1);  // C shows too little to count
  EXPECT_EQ(front.unripe.visible, 1);
  EXPECT_DOUBLE_EQ(*front.precision, 0.5);
  EXPECT_DOUBLE_EQ(*front.recall, 1.0);
  EXPECT_DOUBLE_EQ(*front.f1, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(*front.ripe.precision, 1.0 / 3.0);  // its match against every false detection
  EXPECT_DOUBLE_EQ(*front.ripe.f1, 0.5);
  const eval::FruitDetectionScore& back = scores.at("backlit");
  EXPECT_EQ(back.detections, 0);
  EXPECT_DOUBLE_EQ(*back.recall, 0.0);
  EXPECT_FALSE(back.precision);  // 0/0 is not measured: null, never 0
  EXPECT_FALSE(back.f1);
  const eval::FruitDetectionScore& all = scores.at("all");
  EXPECT_EQ(all.frames, 2);
  EXPECT_EQ(all.ripe.visible, 2);
  EXPECT_DOUBLE_EQ(*all.ripe.recall, 0.5);
  EXPECT_DOUBLE_EQ(*all.ripe.f1, 0.4);
  EXPECT_DOUBLE_EQ(*all.f1, 0.5);
  // A frame whose lighting is unknown (a log) is scored under "all" only.
  EXPECT_EQ(eval::ScoreFruitDetections({{0, "", {t.a}}}, truth).size(), 1u);
}

// Chance draws as many detections per frame, inside the image, the same for the same seed; on
// this truth (two 20-px disks in 640×480) its recall is about the disks' share of the frame.
TEST(FruitDetectionScoreTest, ChanceHasTheDetectorsCountsAndTheAreaShareAsRecall) {
  DetectionTruth t;
  eval::CameraTruth truth(t.dir.path());
  std::vector<eval::FrameFruit> frames = {{0, "front_lit", std::vector<Eigen::Vector2d>(40)}, {1, "backlit", {}}};
  const auto chance = eval::ChanceDetections(frames, 640, 480, 7, "shape");
  ASSERT_EQ(chance.size(), 2u);
  EXPECT_EQ(chance[0].detections.size(), 40u);
  EXPECT_TRUE(chance[1].detections.empty());
  EXPECT_EQ(chance[0].lighting, "front_lit");
  for (const Eigen::Vector2d& d : chance[0].detections) {
    EXPECT_TRUE(d.x() >= -0.5 && d.x() < 639.5 && d.y() >= -0.5 && d.y() < 479.5) << d.transpose();
  }
  EXPECT_EQ(eval::ChanceDetections(frames, 640, 480, 7, "shape")[0].detections, chance[0].detections);
  EXPECT_NE(eval::ChanceDetections(frames, 640, 480, 8, "shape")[0].detections, chance[0].detections);
  // Each detector's chance has its own draws, so two detectors' chance F1s are independent.
  EXPECT_NE(eval::ChanceDetections(frames, 640, 480, 7, "colour")[0].detections, chance[0].detections);
  // Many frames of 40 uniform points: the chance of landing in a 20-px disk is π·20²/(640·480).
  std::vector<eval::FrameFruit> many;
  for (int k = 0; k < 400; ++k) many.push_back({k % 2, "", std::vector<Eigen::Vector2d>(40)});
  const auto random = eval::ScoreFruitDetections(eval::ChanceDetections(many, 640, 480, 3, "shape"), truth).at("all");
  const double hit = 1.0 - std::pow(1.0 - M_PI * 400.0 / (640.0 * 480.0), 40.0);
  EXPECT_NEAR(*random.recall, hit, 0.03);
}

TEST(FruitDetectionScoreTest, BacklitWhenTheCameraFacesTheSun) {
  const Eigen::Vector3d north(0, 1, 0);
  EXPECT_EQ(eval::LightingOf(north, Eigen::Vector3d(0, std::cos(0.5), std::sin(0.5))), "backlit");     // sun north, 29° up
  EXPECT_EQ(eval::LightingOf(north, Eigen::Vector3d(0, -std::cos(0.5), std::sin(0.5))), "front_lit");  // sun south
  EXPECT_EQ(eval::LightingOf(north, Eigen::Vector3d(1, 0, 0)), "front_lit");                           // beside: not facing it
}

// Tracks scored against a hand-drawn truth: a leaf plane 1 m ahead of an ideal camera (f 500 px)
// that moves 1 cm along x a frame, so a point's true pixel moves 5 px left a frame; in frame 1 a
// nearer box (0.5 m) hides the pixels x ∈ [380, 420].
TEST(TrackingScoreTest, EndpointErrorsDriftAndAgesAgainstKnownMotion) {
  namespace fs = std::filesystem;
  testing::ScratchDir dir;
  fs::create_directories(dir.path() / "camera");
  fs::create_directories(dir.path() / "truth/ids");
  fs::create_directories(dir.path() / "truth/depth");
  core::WriteFileAtomic(dir.path() / "camera/intrinsics.yaml", core::IntrinsicsYaml(core::CameraModel{}));
  std::string poses;
  for (int k = 0; k < 3; ++k)
    poses += core::TumLine(k, core::Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.01 * k, 0, 0)));
  core::WriteFileAtomic(dir.path() / "truth/camera_poses.tum", poses);
  const std::uint32_t leaf = core::MakeId(core::IdClass::kLeaf, 1, 7);
  for (int k = 0; k < 3; ++k) {
    core::Image depth = core::Image::Make(640, 480, 1, 16), ids = core::Image::Make(640, 480, 4);
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        *depth.Pixel16(u, v) = k == 1 && u >= 380 && u <= 420 ? 500 : 1000;
        for (int b = 0; b < 4; ++b) ids.Pixel8(u, v)[b] = static_cast<std::uint8_t>(leaf >> (8 * b));
      }
    }
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", k);
    core::WriteFileAtomic(dir.path() / "truth/depth" / name, core::EncodePng(depth));
    core::WriteFileAtomic(dir.path() / "truth/ids" / name, core::EncodePng(ids));
  }
  eval::CameraTruth truth(dir.path());
  // A: 1 px then 3 px off the true motion; B (from frame 1): 2 px off; C: hidden by the box in
  // frame 1 (no error at age 1), 4 px off in frame 2.
  const std::vector<eval::TrackToScore> tracks = {
      {0, {{300, 200}, {296, 200}, {293, 200}}}, {1, {{100, 100}, {95, 102}}}, {0, {{405, 300}, {400, 300}, {399, 300}}}};
  const eval::TrackingScore s = eval::ScoreTracks(tracks, truth);
  EXPECT_EQ(s.features, 3);
  EXPECT_EQ(s.occluded_frames, 1);
  EXPECT_EQ(s.held_through_occlusion, 1);  // C's estimate in frame 1 is where the point is, hidden
  EXPECT_NEAR(*s.endpoint_error_px, (1.0 + 3.0 + 2.0 + 4.0) / 4.0, 1e-6);
  EXPECT_NEAR(*s.median_error_px, 3.0, 1e-6);               // the upper median of {1, 2, 3, 4} (core::Quantile)
  EXPECT_NEAR(*s.drift_px, (3.0 + 2.0 + 4.0) / 3.0, 1e-6);  // each track's last error
  // Errors {1, 2} at age 1 and {3, 4} at age 2: the least-squares line rises 2 px a frame.
  EXPECT_NEAR(*s.error_growth_px_per_frame, 2.0, 1e-6);
  EXPECT_EQ(s.lifetimes, (std::vector<int>{3, 2, 3}));
  ASSERT_EQ(s.error_by_age.size(), 3u);
  EXPECT_NEAR(*s.error_by_age[1], 1.5, 1e-6);
  EXPECT_EQ(s.samples_by_age[1], 2);
  EXPECT_NEAR(*s.error_by_age[2], 3.5, 1e-6);
  // Only C reaches age 2 once A is dropped, and C has no visible frame at age 1: absent, not 0.
  const eval::TrackingScore c = eval::ScoreTracks({tracks[2]}, truth);
  ASSERT_EQ(c.error_by_age.size(), 3u);
  EXPECT_FALSE(c.error_by_age[1]);
  EXPECT_EQ(c.samples_by_age[1], 0);
  EXPECT_NEAR(*c.error_by_age[2], 4.0, 1e-6);
  EXPECT_FALSE(c.error_growth_px_per_frame);  // one age: no slope
  // C up to its hidden frame only: scored, but no visible frame, so no error at all (not 0).
  const eval::TrackingScore hidden = eval::ScoreTracks({{0, {tracks[2].positions[0], tracks[2].positions[1]}}}, truth);
  EXPECT_EQ(hidden.features, 1);
  EXPECT_EQ(hidden.occluded_frames, 1);
  EXPECT_FALSE(hidden.endpoint_error_px);
  EXPECT_FALSE(hidden.median_error_px);
  EXPECT_FALSE(hidden.drift_px);
}

}  // namespace
}  // namespace grove::algos
