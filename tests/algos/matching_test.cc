#include "algos/features/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace grove::algos {
namespace {

// A smooth random texture (sums of Gaussian blobs), and the same moved by a known shift.
core::Image Texture(int w, int h, Eigen::Vector2d shift, std::uint64_t seed) {
  core::Rng rng(seed);
  struct Blob { double x, y, s, a; };
  std::vector<Blob> blobs(400);
  for (auto& b : blobs) b = {rng.Uniform(-20, w + 20), rng.Uniform(-20, h + 20), rng.Uniform(2, 7), rng.Uniform(-90, 90)};
  core::Image img = core::Image::Make(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double v = 128;
      for (const Blob& b : blobs) {
        const double dx = x - shift.x() - b.x, dy = y - shift.y() - b.y;
        const double r2 = dx * dx + dy * dy;
        if (r2 < 9 * b.s * b.s) v += b.a * std::exp(-r2 / (2 * b.s * b.s));
      }
      img.data[static_cast<size_t>(y) * w + x] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
  }
  return img;
}

TEST(MatchingTest, EveryDetectorRecoversAKnownShift) {
  const Eigen::Vector2d shift(5.3, -2.7);
  const core::Image a = Texture(320, 240, {0, 0}, 1), b = Texture(320, 240, shift, 1);
  for (const char* features : {"harris", "sift", "orb", "akaze"}) {
    MatchingOptions o;
    o.features = features;
    const std::vector<Match> matches = MatchFrames(a, b, o);
    ASSERT_GT(matches.size(), 30u) << features;
    const std::vector<char> keep = DominantFlowInliers(matches);
    std::vector<double> errors;
    for (size_t i = 0; i < matches.size(); ++i) {
      if (keep[i]) errors.push_back((matches[i].p2 - matches[i].p1 - shift).norm());
    }
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    // ORB keeps its FAST corners at whole pixels of its pyramid levels (1.2× apart): ~1 px.
    EXPECT_LT(errors[errors.size() / 2], features == std::string("orb") ? 1.0 : 0.3) << features;
  }
}

TEST(MatchingTest, DominantFlowRuleDiscardsTwistedVectors) {
  std::vector<Match> matches;
  core::Rng rng(2);
  for (int i = 0; i < 60; ++i) {  // a consistent flow of about (4, 1) px with sub-pixel spread
    const Eigen::Vector2d p(rng.Uniform(0, 300), rng.Uniform(0, 200));
    matches.push_back({p, p + Eigen::Vector2d(4, 1) + 0.3 * Eigen::Vector2d(rng.Normal(), rng.Normal())});
  }
  for (int i = 0; i < 10; ++i) {  // mismatches: flows pointing anywhere, 20–60 px long
    const Eigen::Vector2d p(rng.Uniform(0, 300), rng.Uniform(0, 200));
    const double angle = rng.Uniform(0, 2 * M_PI), length = rng.Uniform(20, 60);
    matches.push_back({p, p + length * Eigen::Vector2d(std::cos(angle), std::sin(angle))});
  }
  const std::vector<char> keep = DominantFlowInliers(matches);
  for (int i = 0; i < 70; ++i) EXPECT_EQ(keep[i], i < 60 ? 1 : 0) << i;
}

}  // namespace
}  // namespace grove::algos
