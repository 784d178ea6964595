// The camera's CPU stage on its own, without OpenGL: where each delivered pixel looks in the render
// target, and what exposure and noise do to a known target.
#include "sensors/camera_lens.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numeric>

namespace grove::sensors {
namespace {

CameraOptions Options(bool distorted) {
  CameraOptions o;
  o.preset = CameraPreset::kCustom;
  o.intrinsics = core::CameraModel::DissertationTable8_1();
  if (!distorted) o.intrinsics.distortion = {0, 0, 0, 0, 0};
  o.image_noise_sigma = 0.0;
  o.render_threads = 1;
  return o;
}

CameraFrame Frame(const core::CameraModel& k) {
  CameraFrame f;
  f.rgb = core::Image::Make(k.width, k.height, 3);
  f.depth_m.resize(static_cast<size_t>(k.width) * k.height);
  f.ids.resize(f.depth_m.size());
  return f;
}

// The truth as the readback holds it: per pixel its id, then its depth's float bits.
std::vector<std::uint32_t> Truth(const std::vector<std::uint32_t>& ids, const std::vector<float>& depth) {
  std::vector<std::uint32_t> truth;
  for (size_t i = 0; i < ids.size(); ++i) truth.insert(truth.end(), {ids[i], std::bit_cast<std::uint32_t>(depth[i])});
  return truth;
}

// A target whose red channel is its pixel's x, green its y (a linear ramp: bilinear taps read it
// exactly), depth x + y and id the pixel's index.
struct Ramp {
  std::vector<float> rgba;
  std::vector<std::uint32_t> truth;
  explicit Ramp(const RenderTarget& t, float scale) {
    std::vector<float> depth;
    std::vector<std::uint32_t> ids;
    for (int y = 0; y < t.height; ++y) {
      for (int x = 0; x < t.width; ++x) {
        rgba.insert(rgba.end(), {scale * x, scale * y, 0.0f, 255.0f});
        depth.push_back(static_cast<float>(x + y));
        ids.push_back(static_cast<std::uint32_t>(y * t.width + x));
      }
    }
    truth = Truth(ids, depth);
  }
};

TEST(CameraLensTest, WithoutDistortionTheTargetIsTheImageAndEachPixelReadsItsOwn) {
  const CameraOptions o = Options(false);
  const LensStage lens(o, 4096, 1);
  const RenderTarget& t = lens.target();
  EXPECT_EQ(t.width, 640);
  EXPECT_EQ(t.height, 480);
  EXPECT_EQ(t.fx, o.intrinsics.fx);
  const Ramp ramp(t, 0.25f);
  CameraFrame f = Frame(o.intrinsics);
  lens.Deliver(ramp.rgba.data(), ramp.truth.data(), 1, 0, f);
  for (const auto& [u, v] : {std::pair{0, 0}, {17, 3}, {639, 479}, {320, 240}}) {
    const size_t i = static_cast<size_t>(v) * 640 + u;
    EXPECT_EQ(f.ids[i], i);
    EXPECT_EQ(f.depth_m[i], static_cast<float>(u + v));
    EXPECT_EQ(f.rgb.data[3 * i], static_cast<std::uint8_t>(0.25 * u + 0.5));  // rounded half up
    EXPECT_EQ(f.rgb.data[3 * i + 1], static_cast<std::uint8_t>(0.25 * v + 0.5));
  }
}

TEST(CameraLensTest, WithDistortionEachPixelReadsWhereItsUndistortedRayFalls) {
  const CameraOptions o = Options(true);
  const LensStage lens(o, 4096, 1);
  const RenderTarget& t = lens.target();
  EXPECT_GT(t.width, 640);  // oversampled, and wider than the image: the corners' rays bend out
  const Ramp ramp(t, 0.05f);
  CameraFrame f = Frame(o.intrinsics);
  lens.Deliver(ramp.rgba.data(), ramp.truth.data(), 1, 0, f);
  const core::CameraModel& k = o.intrinsics;
  for (const auto& [u, v] : {std::pair{0, 0}, {100, 400}, {639, 479}, {320, 240}}) {
    const Eigen::Vector2d x = *k.Undistort(k.PixelToNormalized(Eigen::Vector2d(u, v)));
    const double tx = t.fx * x.x() + t.cx, ty = t.fy * x.y() + t.cy;  // the ray in the target
    const size_t i = static_cast<size_t>(v) * k.width + u;
    EXPECT_NEAR(f.rgb.data[3 * i], 0.05 * tx, 0.5 + 1e-3) << u << "," << v;  // the ramp, to the 8-bit rounding
    EXPECT_NEAR(f.rgb.data[3 * i + 1], 0.05 * ty, 0.5 + 1e-3) << u << "," << v;
    EXPECT_EQ(f.ids[i], static_cast<std::uint32_t>(std::lround(ty) * t.width + std::lround(tx)));  // the nearest, not blended
  }
  // The GL size limit bounds the target: a smaller one lowers the oversampling, not the coverage.
  const LensStage small(o, 700, 1);
  EXPECT_LE(small.target().width, 700);
  EXPECT_LT(small.target().fx, t.fx);
}

TEST(CameraLensTest, NoiseHasItsSigmaRepeatsPerFrameAndAutoExposureMeetsItsLevel) {
  CameraOptions o = Options(false);
  o.image_noise_sigma = 4.0;
  const LensStage lens(o, 4096, 2);
  const RenderTarget& t = lens.target();
  const std::vector<std::uint8_t> grey(4 * static_cast<size_t>(t.width) * t.height, 100);
  const std::vector<float> depth(static_cast<size_t>(t.width) * t.height, 1.0f);
  const std::vector<std::uint32_t> truth = Truth(std::vector<std::uint32_t>(depth.size(), 7), depth);
  CameraFrame a = Frame(o.intrinsics), b = Frame(o.intrinsics), c = Frame(o.intrinsics);
  lens.Deliver(grey.data(), truth.data(), 5, 3, a);
  lens.Deliver(grey.data(), truth.data(), 5, 3, b);
  lens.Deliver(grey.data(), truth.data(), 5, 4, c);
  EXPECT_EQ(a.rgb.data, b.rgb.data);  // the same frame: the same bytes
  EXPECT_NE(a.rgb.data, c.rgb.data);  // the next frame: new noise
  double sum = 0, sum2 = 0;
  for (std::uint8_t level : a.rgb.data) sum += level, sum2 += static_cast<double>(level) * level;
  const double n = static_cast<double>(a.rgb.data.size()), mean = sum / n;
  EXPECT_NEAR(mean, 100.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), std::sqrt(16.0 + 1.0 / 12.0), 0.05);  // σ and the rounding's
  // Auto exposure scales the mean towards target_mean_level (within [1/4, 4] of the gain).
  o.image_noise_sigma = 0.0;
  o.auto_exposure = true;
  o.target_mean_level = 150.0;
  const LensStage exposed(o, 4096, 1);
  exposed.Deliver(grey.data(), truth.data(), 5, 3, a);
  EXPECT_EQ(a.rgb.data[0], 150);
}

TEST(CameraLensTest, TheClipMatrixPutsAPointOnItsPixelAndDepthInRange) {
  const CameraOptions o = Options(false);
  const RenderTarget t = LensStage(o, 4096, 1).target();
  const Eigen::Matrix4d clip = t.ClipFromCamera(0.05, 200.0);
  const Eigen::Vector4d p = clip * Eigen::Vector4d(0.3, -0.2, 2.0, 1.0);
  const double u = t.fx * 0.3 / 2.0 + t.cx, v = t.fy * -0.2 / 2.0 + t.cy;
  EXPECT_NEAR(p.x() / p.w(), (2.0 * u + 1.0) / t.width - 1.0, 1e-12);  // pixel centres at integers
  EXPECT_NEAR(p.y() / p.w(), (2.0 * v + 1.0) / t.height - 1.0, 1e-12);
  EXPECT_NEAR((clip * Eigen::Vector4d(0, 0, 0.05, 1)).z() / 0.05, -1.0, 1e-9);   // near plane
  EXPECT_NEAR((clip * Eigen::Vector4d(0, 0, 200.0, 1)).z() / 200.0, 1.0, 1e-9);  // far plane
}

TEST(CameraLensTest, TheNormalTableHasUnitSigmaAndSymmetricTails) {
  const std::vector<float> z = NormalQuantiles(1 << 16);
  double sum2 = 0.0;
  for (float x : z) sum2 += static_cast<double>(x) * x;
  EXPECT_NEAR(std::sqrt(sum2 / z.size()), 1.0, 1e-4);
  EXPECT_NEAR(z.front(), -z.back(), 1e-6);
  EXPECT_GT(z.back(), 4.2f);
}

}  // namespace
}  // namespace grove::sensors
