// Leaf and fruit detection on synthetic images with known centres.
#include "algos/detection/enhancement.h"
#include "algos/detection/fruit_detection.h"
#include "algos/features/matching.h"

#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_GE(AutoSegmentSize(Canvas(centres, {})), 1);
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
  EXPECT_LT(GridCoverage(plain, 320, 240), 0.6);       // the shadowed half gives (almost) none
  EXPECT_GT(GridCoverage(equalised, 320, 240), 0.9);   // equalised, both halves do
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

}  // namespace
}  // namespace grove::algos
