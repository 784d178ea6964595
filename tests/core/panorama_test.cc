// truth/panorama.yaml: written and read back exactly, its projections on known points, and a bad
// field named with its file, line and allowed range.
#include "core/panorama.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/error.h"
#include "support/test_support.h"

namespace grove::core {
namespace {

PanoramaView Example() {
  PanoramaView v;
  v.world_from_view = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())),
                              Eigen::Vector3d(1.25, -3.5, 1.9));
  v.px_per_m = 207.60923002361696;
  v.depth_m = 2.215701103210449;
  v.x0_m = -0.77, v.y0_m = -0.5875;
  v.width = 1649, v.height = 244;
  return v;
}

TEST(PanoramaTest, TheYamlRoundTripsEveryField) {
  const PanoramaView v = Example();
  const PanoramaView r = ParsePanoramaYaml(PanoramaYaml(v), "p.yaml");
  EXPECT_EQ(r.projection, PanoramaProjection::kPushbroom);
  EXPECT_DOUBLE_EQ(r.px_per_m, v.px_per_m);
  EXPECT_DOUBLE_EQ(r.depth_m, v.depth_m);
  EXPECT_DOUBLE_EQ(r.x0_m, v.x0_m);
  EXPECT_DOUBLE_EQ(r.y0_m, v.y0_m);
  EXPECT_EQ(r.width, v.width);
  EXPECT_EQ(r.height, v.height);
  EXPECT_LT((r.world_from_view.translation - v.world_from_view.translation).norm(), 1e-12);
  EXPECT_LT(r.world_from_view.rotation.angularDistance(v.world_from_view.rotation), 1e-12);
}

TEST(PanoramaTest, BothProjectionsPutAPointWhereTheirFormulasSay) {
  PanoramaView v = Example();
  const Eigen::Vector3d in_view(0.4, -0.1, 3.0);
  const Eigen::Vector3d world = v.world_from_view * in_view;
  const auto push = v.Project(world);
  ASSERT_TRUE(push.has_value());
  EXPECT_NEAR(push->x(), (0.4 + 0.77) * v.px_per_m - 0.5, 1e-9);
  EXPECT_NEAR(push->y(), (-0.1 * v.depth_m / 3.0 + 0.5875) * v.px_per_m - 0.5, 1e-9);
  EXPECT_FALSE(v.Project(v.world_from_view * Eigen::Vector3d(0.4, -0.1, -1.0)).has_value());  // behind
  v.projection = PanoramaProjection::kOrthographic;
  const auto ortho = v.Project(world);
  ASSERT_TRUE(ortho.has_value());
  EXPECT_NEAR(ortho->y(), (-0.1 + 0.5875) * v.px_per_m - 0.5, 1e-9);
  // At the panorama's depth the two agree.
  const Eigen::Vector3d at_depth = v.world_from_view * Eigen::Vector3d(0.4, -0.1, v.depth_m);
  const auto o = v.Project(at_depth);
  v.projection = PanoramaProjection::kPushbroom;
  EXPECT_NEAR((*o - *v.Project(at_depth)).norm(), 0.0, 1e-9);
}

TEST(PanoramaTest, AFieldOutOfRangeIsNamedWithItsFileLineAndRange) {
  std::string text = PanoramaYaml(Example());
  text.replace(text.find("width: 1649"), 11, "width: 0");
  try {
    ParsePanoramaYaml(text, "p.yaml");
    FAIL() << "accepted width 0";
  } catch (const InputError& e) {
    const std::string what = e.what(), file = "p.yaml";
    const size_t line = std::count(text.begin(), text.begin() + text.find("width: 0"), '\n') + 1;
    EXPECT_EQ(what, file + ":" + std::to_string(line) + ":8: width: value 0 is out of range [1, 1048576]");
  }
  EXPECT_THROW(ParsePanoramaYaml("projection: fisheye\n", "q.yaml"), InputError);
}

TEST(PanoramaTest, AZeroRotationIsRefused) {
  std::string text = PanoramaYaml(Example());
  for (const char* key : {"qx: ", "qy: ", "qz: ", "qw: "}) {
    const size_t at = text.find(key) + 4;
    text.replace(at, text.find('\n', at) - at, "0");
  }
  try {
    ParsePanoramaYaml(text, "p.yaml");
    FAIL() << "accepted a zero quaternion";
  } catch (const InputError& e) {
    const size_t line = std::count(text.begin(), text.begin() + text.find("qw: "), '\n') + 1;
    EXPECT_EQ(std::string(e.what()), "p.yaml:" + std::to_string(line) +
                                         ":7: world_from_view.qw: the rotation qx, qy, qz, qw is zero; "
                                         "allowed: a unit quaternion");
  }
}

}  // namespace
}  // namespace grove::core
