#include "core/camera_model.h"

#include <gtest/gtest.h>

namespace grove::core {
namespace {

TEST(CameraModelTest, DistortThenUndistortReturnsWithinAHundredthOfAPixelEverywhere) {
  const CameraModel m = CameraModel::DissertationTable8_1();
  double worst = 0.0;
  for (int v = 0; v < m.height; v += 4) {
    for (int u = 0; u < m.width; u += 4) {
      const Eigen::Vector2d pixel(u, v);
      const auto ray = m.BackProject(pixel);
      ASSERT_TRUE(ray) << u << "," << v;
      const Eigen::Vector2d back = *m.Project(*ray);
      worst = std::max(worst, (back - pixel).norm());
    }
  }
  EXPECT_LT(worst, 0.01);
}

TEST(CameraModelTest, TangentialAndRadialTermsFollowEquations8_9And8_10) {
  CameraModel m;
  m.distortion = {0.1, 0.01, 0.002, -0.003, 0.001};
  const double x = 0.3, y = -0.2, r2 = x * x + y * y;
  const double radial = 1 + 0.1 * r2 + 0.01 * r2 * r2 + 0.001 * r2 * r2 * r2;
  const Eigen::Vector2d d = m.Distort({x, y});
  EXPECT_NEAR(d.x(), radial * x + 2 * 0.002 * x * y + (-0.003) * (r2 + 2 * x * x), 1e-15);
  EXPECT_NEAR(d.y(), radial * y + 0.002 * (r2 + 2 * y * y) + 2 * (-0.003) * x * y, 1e-15);
}

TEST(CameraModelTest, PinholeProjectionAndSkew) {
  CameraModel m;
  m.fx = 800;
  m.fy = 700;
  m.cx = 300;
  m.cy = 200;
  m.skew = 5;
  const Eigen::Vector2d p = *m.Project({0.2, -0.1, 2.0});
  EXPECT_NEAR(p.x(), 800 * 0.1 + 5 * -0.05 + 300, 1e-12);
  EXPECT_NEAR(p.y(), 700 * -0.05 + 200, 1e-12);
  EXPECT_FALSE(m.Project({0, 0, -1}));
  EXPECT_TRUE(m.PixelToNormalized(p).isApprox(Eigen::Vector2d(0.1, -0.05)));
}

}  // namespace
}  // namespace grove::core
