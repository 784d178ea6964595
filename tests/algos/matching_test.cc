#include "algos/features/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "algos/tracking/sequence_tracking.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

// A smooth random texture (sums of Gaussian blobs), and the same moved by a known shift.
core::Image Texture(int w, int h, Eigen::Vector2d shift, std::uint64_t seed) {
  core::Rng rng(seed);
  struct Blob {
    double x, y, s, a;
  };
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

// The trackers' gated measurement on a known whole-pixel shift whose right half also gets ±40
// grey levels of grain (a patch that changed, as parallax in foliage changes one): each point is
// kept, or rejected for exactly the first check it fails — forward–backward, then the patch
// residual Lucas–Kanade reports, then the step — and the clean half keeps every point.
TEST(MatchingTest, TheGateRejectsEachMeasurementForTheFirstCheckItFails) {
  const Eigen::Vector2d shift(3.0, 1.0);
  const core::Image a = Texture(320, 240, {0, 0}, 1);
  core::Image b = Texture(320, 240, shift, 1);
  core::Rng grain(2);
  for (int y = 0; y < b.height; ++y) {
    for (int x = 160; x < b.width; ++x) {
      std::uint8_t& v = b.data[static_cast<size_t>(y) * b.width + x];
      v = static_cast<std::uint8_t>(std::clamp(v + (grain.Uniform() < 0.5 ? -40.0 : 40.0), 0.0, 255.0));
    }
  }
  std::vector<Eigen::Vector2d> points;
  size_t left = 0;
  for (int half = 0; half < 2; ++half) {
    for (int y = 30; y <= 210; y += 15) {
      for (int x = 30; x <= 130; x += 15) points.emplace_back(x + 160 * half, y);
    }
    if (half == 0) left = points.size();
  }
  // What each check sees, measured apart.
  std::vector<double> residual;
  const auto forward = TrackPoints(a, b, points, MatchingOptions{}, &residual);
  TrackingOptions o;
  int expect_fb = 0, expect_residual = 0, expect_kept = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!forward[i]) continue;
    const auto back = TrackPoints(b, a, {*forward[i]}, MatchingOptions{})[0];
    if (!back || (*back - points[i]).norm() > o.max_forward_backward_px) {
      ++expect_fb;
    } else if (residual[i] > o.max_residual) {
      ++expect_residual;
    } else {
      ++expect_kept;
    }
  }
  std::map<std::string, int> rejects;
  const auto to = MeasureGated(a, b, points, o, &rejects);
  int kept = 0;
  for (size_t i = 0; i < points.size(); ++i) kept += to[i].has_value();
  EXPECT_EQ(rejects["forward_backward"], expect_fb);
  EXPECT_EQ(rejects["residual"], expect_residual);
  EXPECT_EQ(rejects["step"], 0);
  EXPECT_EQ(kept, expect_kept);
  EXPECT_GT(expect_residual, 10);  // the grain is what the residual sees: it has work here
  for (size_t i = 0; i < left; ++i) {
    ASSERT_TRUE(to[i]) << i;
    EXPECT_LT((*to[i] - points[i] - shift).norm(), 0.1) << i;
    EXPECT_LT(residual[i], 5.0) << i;  // a clean shift: the patches agree
  }
  // Without the residual check, the same points pass it; with a 2-px step bound, every kept one fails that.
  TrackingOptions loose = o;
  loose.max_residual = 0;
  std::map<std::string, int> none;
  MeasureGated(a, b, points, loose, &none);
  EXPECT_EQ(none.count("residual"), 0u);
  EXPECT_EQ(none["forward_backward"], expect_fb);
  TrackingOptions short_step = o;
  short_step.max_step_px = 2.0;
  std::map<std::string, int> stepped;
  MeasureGated(a, b, points, short_step, &stepped);
  EXPECT_EQ(stepped["step"], expect_kept);  // |(3, 1)| = 3.16 px
}

TEST(MatchingTest, EveryDetectorRecoversAKnownShift) {
  const Eigen::Vector2d shift(5.3, -2.7);
  const core::Image a = Texture(320, 240, {0, 0}, 1), b = Texture(320, 240, shift, 1);
  for (const Detector features : {Detector::kHarris, Detector::kSift, Detector::kOrb, Detector::kAkaze}) {
    MatchingOptions o;
    o.features = features;
    const std::vector<Match> matches = MatchFrames(a, b, o);
    ASSERT_GT(matches.size(), 30u) << core::NameOf(features);
    const std::vector<char> keep = DominantFlowInliers(matches);
    std::vector<double> errors;
    for (size_t i = 0; i < matches.size(); ++i) {
      if (keep[i]) errors.push_back((matches[i].p2 - matches[i].p1 - shift).norm());
    }
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    // ORB keeps its FAST corners at whole pixels of its pyramid levels (1.2× apart): ~1 px.
    EXPECT_LT(errors[errors.size() / 2], features == Detector::kOrb ? 1.0 : 0.3) << core::NameOf(features);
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
