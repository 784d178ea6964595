#include "core/pose.h"

#include <gtest/gtest.h>

#include <numbers>

namespace grove::core {
namespace {

using Eigen::Vector3d;

TEST(PoseTest, InverseAndCompositionRoundTrip) {
  const Rigid3d a_from_b = Rigid3d::FromRollPitchYaw(0.1, -0.4, 2.0, Vector3d(1, 2, 3));
  const Rigid3d b_from_c = Rigid3d::FromRollPitchYaw(-1.0, 0.2, 0.3, Vector3d(-4, 0.5, 2));
  const Vector3d p_in_c(0.3, -0.7, 1.9);
  const Vector3d p_in_a = (a_from_b * b_from_c) * p_in_c;
  EXPECT_TRUE(p_in_a.isApprox(a_from_b * (b_from_c * p_in_c), 1e-12));
  EXPECT_TRUE((a_from_b.Inverse() * p_in_a).isApprox(b_from_c * p_in_c, 1e-12));
  const Rigid3d identity = a_from_b * a_from_b.Inverse();
  EXPECT_NEAR(identity.translation.norm(), 0.0, 1e-12);
  EXPECT_NEAR(identity.rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  EXPECT_TRUE((a_from_b.ToMatrix() * p_in_c.homogeneous()).head<3>().isApprox(a_from_b * p_in_c, 1e-12));
}

TEST(PoseTest, RollPitchYawOrder) {
  // Yaw 90° maps x to y; pitch 90° maps x to −z; roll 90° maps y to z.
  const double q = std::numbers::pi / 2;
  EXPECT_TRUE((Rigid3d::FromRollPitchYaw(0, 0, q, Vector3d::Zero()) * Vector3d::UnitX()).isApprox(Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((Rigid3d::FromRollPitchYaw(0, q, 0, Vector3d::Zero()) * Vector3d::UnitX()).isApprox(-Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((Rigid3d::FromRollPitchYaw(q, 0, 0, Vector3d::Zero()) * Vector3d::UnitY()).isApprox(Vector3d::UnitZ(), 1e-12));
}

TEST(PoseTest, CameraLookingConvention) {
  const Vector3d at(1, 2, 3);
  const Rigid3d level = WorldFromCameraLooking(at, 0, 0, 0);
  EXPECT_TRUE((level.rotation * Vector3d::UnitZ()).isApprox(Vector3d::UnitX(), 1e-12));   // looks east
  EXPECT_TRUE((level.rotation * Vector3d::UnitX()).isApprox(-Vector3d::UnitY(), 1e-12));  // right is south
  EXPECT_TRUE((level.rotation * Vector3d::UnitY()).isApprox(-Vector3d::UnitZ(), 1e-12));  // down is down
  const Rigid3d north_down = WorldFromCameraLooking(at, 0, std::numbers::pi / 6, std::numbers::pi / 2);
  EXPECT_TRUE((north_down.rotation * Vector3d::UnitZ()).isApprox(Vector3d(0, std::cos(std::numbers::pi / 6), -0.5), 1e-12));
  EXPECT_TRUE(north_down.translation.isApprox(at));
}

TEST(PoseTest, InterpolateHitsEndsAndHalfway) {
  const Rigid3d a = Rigid3d::FromRollPitchYaw(0, 0, 0, Vector3d(0, 0, 0));
  const Rigid3d b = Rigid3d::FromRollPitchYaw(0, 0, 1.0, Vector3d(2, 4, 6));
  EXPECT_TRUE(Interpolate(a, b, 0.0).translation.isApprox(a.translation));
  EXPECT_NEAR(Interpolate(a, b, 1.0).rotation.angularDistance(b.rotation), 0.0, 1e-12);
  const Rigid3d half = Interpolate(a, b, 0.5);
  EXPECT_TRUE(half.translation.isApprox(Vector3d(1, 2, 3)));
  EXPECT_NEAR(half.rotation.angularDistance(a.rotation), 0.5, 1e-12);
}

}  // namespace
}  // namespace grove::core
