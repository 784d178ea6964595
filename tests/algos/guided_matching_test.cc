#include "algos/features/guided_matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace grove::algos {
namespace {

// A textured plane z = depth in front of camera 1 (blobs 1–4 mm across, sampled at 0.5 mm), seen
// through the dissertation's distorted lens (Table 8-1) from two poses.
class TexturedPlane {
 public:
  explicit TexturedPlane(double depth) : depth_(depth), texels_(kW * kH, 128.0) {
    core::Rng rng(5);
    for (int b = 0; b < 9000; ++b) {
      const double cx = rng.Uniform(0, kW), cy = rng.Uniform(0, kH), s = rng.Uniform(2, 8), a = rng.Uniform(-70, 70);
      for (int y = std::max(0, int(cy - 3 * s)); y < std::min(kH, int(cy + 3 * s) + 1); ++y) {
        for (int x = std::max(0, int(cx - 3 * s)); x < std::min(kW, int(cx + 3 * s) + 1); ++x) {
          texels_[static_cast<size_t>(y * kW + x)] += a * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * s * s));
        }
      }
    }
  }
  // Where the ray of `pixel` from `world_from_camera` meets the plane (world frame = camera 1's).
  Eigen::Vector3d Hit(const core::CameraModel& camera, const core::Rigid3d& world_from_camera,
                      const Eigen::Vector2d& pixel) const {
    const Eigen::Vector3d ray = world_from_camera.rotation * *camera.BackProject(pixel);
    const Eigen::Vector3d c = world_from_camera.translation;
    return c + ray * ((depth_ - c.z()) / ray.z());
  }
  core::Image Render(const core::CameraModel& camera, const core::Rigid3d& world_from_camera) const {
    core::Image image = core::Image::Make(camera.width, camera.height, 1);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const Eigen::Vector3d p = Hit(camera, world_from_camera, Eigen::Vector2d(u, v));
        const double x = (p.x() + 0.4) / 0.0005, y = (p.y() + 0.3) / 0.0005;  // texel coordinates
        const int x0 = std::clamp(int(std::floor(x)), 0, kW - 2), y0 = std::clamp(int(std::floor(y)), 0, kH - 2);
        const double fx = std::clamp(x - x0, 0.0, 1.0), fy = std::clamp(y - y0, 0.0, 1.0);
        const auto t = [&](int i, int j) { return texels_[static_cast<size_t>((y0 + j) * kW + x0 + i)]; };
        const double value = (1 - fy) * ((1 - fx) * t(0, 0) + fx * t(1, 0)) + fy * ((1 - fx) * t(0, 1) + fx * t(1, 1));
        image.data[static_cast<size_t>(v * camera.width + u)] =
            static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
      }
    }
    return image;
  }

 private:
  static constexpr int kW = 1600, kH = 1200;  // 0.8 m × 0.6 m
  double depth_;
  std::vector<double> texels_;
};

struct Pair {
  core::CameraModel camera = core::CameraModel::DissertationTable8_1();
  core::Rigid3d world_from_1, world_from_2{Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.09, 0.01, 0.0)};
  TexturedPlane plane{0.4};
  core::Image a = plane.Render(camera, world_from_1), b = plane.Render(camera, world_from_2);
  // Each match's distance (px) to where the plane point of its first pixel appears in frame 2.
  std::vector<double> Errors(const std::vector<core::PixelMatch>& matches) const {
    std::vector<double> e;
    for (const core::PixelMatch& m : matches) {
      const auto expected = camera.Project(world_from_2.Inverse() * plane.Hit(camera, world_from_1, m.p1));
      e.push_back(expected ? (*expected - m.p2).norm() : 1e9);
    }
    return e;
  }
};

const Pair& Scene() {
  static const Pair pair;
  return pair;
}

double Share(const std::vector<double>& e, double bound) {
  return static_cast<double>(std::count_if(e.begin(), e.end(), [&](double x) { return x <= bound; })) /
         std::max<size_t>(e.size(), 1);
}

TEST(GuidedMatchingTest, KnownMotionFindsTheTrueCorrespondencesOnTheEpipolarCurve) {
  const Pair& s = Scene();  // 177 px of image motion through a strongly distorted lens
  GuidedMatchingOptions o;
  const auto corners = GuidedCorners(s.a, o, MatchingOptions{});
  ASSERT_GT(corners.size(), 1000u);
  RejectCounts rejects;
  const auto matches = GuidedMatches(s.a, s.b, s.camera, s.world_from_1, s.world_from_2, {}, corners, o, &rejects);
  const std::vector<double> e = s.Errors(matches);
  EXPECT_GT(matches.size(), 500u);
  // Each match names the corner it came from (what chains matches into tracks).
  std::vector<size_t> corner_of_match;
  ASSERT_EQ(GuidedMatches(s.a, s.b, s.camera, s.world_from_1, s.world_from_2, {}, corners, o, nullptr, &corner_of_match).size(),
            matches.size());
  ASSERT_EQ(corner_of_match.size(), matches.size());
  for (size_t i = 0; i < matches.size(); ++i) {
    EXPECT_LT((matches[i].p1 - corners[corner_of_match[i]]).norm(), 1e-3) << i;
    if (i > 0) {
      EXPECT_LT(corner_of_match[i - 1], corner_of_match[i]);
    }
  }
  // Lucas–Kanade refines a translation only, while the lens changes the patch's scale by several
  // per cent over 177 px: a median of 0.2 px, none beyond a pixel.
  EXPECT_GT(Share(e, 0.5), 0.85);
  EXPECT_LT(*std::max_element(e.begin(), e.end()), 1.5);
  // The corners whose point leaves frame 2 (its left ~180 px) have no segment inside the image.
  EXPECT_GT(rejects.at("outside_segment"), 50);
}

TEST(GuidedMatchingTest, TheGateFollowsTheStatedPoseUncertainty) {
  const Pair& s = Scene();
  GuidedMatchingOptions o;
  const auto corners = GuidedCorners(s.a, o, MatchingOptions{});
  const size_t exact = GuidedMatches(s.a, s.b, s.camera, s.world_from_1, s.world_from_2, {}, corners, o).size();
  // Frame 2 reported 1 cm off across the baseline: its epipolar curves lie ~19 px from the truth.
  core::Rigid3d reported = s.world_from_2;
  reported.translation.y() += 0.01;
  RejectCounts rejects;
  const auto blind = GuidedMatches(s.a, s.b, s.camera, s.world_from_1, reported, {}, corners, o, &rejects);
  EXPECT_LT(blind.size(), exact / 20) << "a pose stated exact but 1 cm off leaves almost nothing";
  // Stated as 5 mm per axis: the search band and the gate widen, and the matches are true ones.
  const auto widened = GuidedMatches(s.a, s.b, s.camera, s.world_from_1, reported, core::PoseUncertainty{0.005, 0.0}, corners, o);
  EXPECT_GT(widened.size(), exact / 3);
  const std::vector<double> e = s.Errors(widened);
  EXPECT_GT(Share(e, 1.0), 0.95);
}

TEST(GuidedMatchingTest, GateWidthFromTheStatedUncertainty) {
  GuidedMatchingOptions o;  // 3σ, σ_match 0.5 px
  EXPECT_DOUBLE_EQ(EpipolarGatePx(o, {}, 1000.0, 1.0), 1.5);
  // 1 cm per axis at 1 m, fx 1000: 1000·√2·0.01 = 14.142 px; 3·√(0.25 + 200) = 42.4529 px.
  EXPECT_NEAR(EpipolarGatePx(o, {0.01, 0.0}, 1000.0, 1.0), 42.4529, 1e-4);
  // … half as wide in px at twice the depth, and 0.1° of rotation is 1000·√2·0.001745 = 2.468 px: 3·√(0.25 + 6.092).
  EXPECT_NEAR(EpipolarGatePx(o, {0.01, 0.0}, 1000.0, 2.0), 21.2662, 1e-4);  // 3·√(0.25 + 50)
  EXPECT_NEAR(EpipolarGatePx(o, {0.0, 0.1}, 1000.0, 1.0), 7.5552, 1e-3);
}

}  // namespace
}  // namespace grove::algos
