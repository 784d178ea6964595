#include "core/tum.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace grove::core {
namespace {

TEST(TumTest, RoundTripAndErrors) {
  const Rigid3d pose = Rigid3d::FromRollPitchYaw(0.1, 0.2, 0.3, Eigen::Vector3d(1.5, -2.25, 3));
  const std::string text = "# comment\n" + TumLine(12.5, pose) + "\n";
  const auto poses = ParseTum(text, "p.tum");
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].t_s, 12.5);
  EXPECT_TRUE(poses[0].pose.translation.isApprox(pose.translation));
  EXPECT_LT(poses[0].pose.rotation.angularDistance(pose.rotation), 1e-8);
  try {
    ParseTum("1 2 3\n", "p.tum");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.tum:1: expected 8 numbers: t tx ty tz qx qy qz qw");
  }
  EXPECT_THROW(ParseTum("0 0 0 0 0 0 0 2\n", "p.tum"), InputError);
}

}  // namespace
}  // namespace grove::core
