// DEPENDENCIES.md's trap: Debian's OpenCV pulls in libGLX/libGLdispatch, and a libGL linked
// before OSMesa would shadow its entry points. The camera loads every GL function through
// OSMesaGetProcAddress, so it must still render in a binary that links OpenCV as well.
#include <gtest/gtest.h>

#include "algos/recon/opencv_baselines.h"
#include "scenes/grove.h"
#include "sensors/camera.h"

namespace grove {
namespace {

TEST(LinkOrderTest, CameraRendersInABinaryThatAlsoLinksOpenCv) {
  // Touch OpenCV so the linker keeps it.
  const auto dlt =
      algos::TriangulateDlt(core::Rigid3d(), {Eigen::Vector2d(0, 0)},
                            core::Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0)), {Eigen::Vector2d(-0.5, 0)});
  ASSERT_TRUE(dlt[0]);
  EXPECT_NEAR(dlt[0]->z(), 2.0, 1e-9);
  scenes::GroveOptions o;
  o.trees_per_row = 1;
  o.leaves.area_density_m2_per_m3 = 0.5;
  const scenes::Grove grove = scenes::BuildGrove(o, 1);
  sensors::CameraOptions c;
  c.preset = sensors::CameraPreset::kTable7_1;
  c.ApplyPreset();
  sensors::CameraRenderer renderer(grove, c);
  EXPECT_NE(renderer.gl_renderer().find("llvmpipe"), std::string::npos) << renderer.gl_renderer();
  const sensors::CameraFrame f = renderer.Render(core::WorldFromCameraLooking(Eigen::Vector3d(0, -3, 1.2), 0, 0, M_PI / 2), 1, 0);
  int canopy = 0;
  for (std::uint32_t id : f.ids) canopy += core::ClassOfId(id) == core::IdClass::kLeaf;
  EXPECT_GT(canopy, 1000);
}

}  // namespace
}  // namespace grove
