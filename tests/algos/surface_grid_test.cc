// The 2D-grid surface (Fig 8-29) on synthetic vertices with known answers.
#include "algos/recon/surface_grid.h"

#include <gtest/gtest.h>

namespace grove::algos {
namespace {

TEST(SurfaceGridTest, APlaneAcrossTheViewIsResampledExactlyAndAnOutlierIsOutvoted) {
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      if (x >= 18 && x < 22 && y >= 18 && y < 22) continue;              // a 4 × 4 hole in the middle
      points.emplace_back(0.0025 + 0.005 * x, 0.0025 + 0.005 * y, 2.0);  // 4 per 1 cm cell
    }
  }
  points.emplace_back(0.051, 0.051, 50.0);  // one wild vertex among four good ones
  SurfaceGridOptions o;
  o.cell_m = 0.01;
  o.extent_quantile = 0.0;
  o.fill_radius_cells = 2;
  const core::SurfaceGrid g = FitSurfaceGrid(points, Eigen::Vector3d(0, 0, 3), o);
  ASSERT_EQ(g.nu, 20);
  ASSERT_EQ(g.nv, 20);
  EXPECT_NEAR(g.w.z(), 1.0, 1e-15);
  int filled = 0;
  for (int j = 0; j < g.nv; ++j) {
    for (int i = 0; i < g.nu; ++i) {
      ASSERT_TRUE(g.defined[g.Index(i, j)]) << i << "," << j;
      EXPECT_NEAR(g.Point(i, j).z(), 2.0, 1e-12) << i << "," << j;
      filled += g.support[g.Index(i, j)] == 0;
    }
  }
  EXPECT_EQ(filled, 4);  // the 2 × 2 cells of the hole, from their neighbours
  std::vector<Eigen::Vector3d> vertices;
  EXPECT_EQ(GridTriangles(g, &vertices).size(), 2u * 19 * 19);
  EXPECT_EQ(vertices.size(), 400u);
}

TEST(SurfaceGridTest, MissingCellsLeaveTheirTrianglesOutAndTooFewVerticesGiveNoGrid) {
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      if (x == 2 && y == 2) continue;
      points.emplace_back(0.1 * x + 0.05, 0.1 * y + 0.05, 1.0 + 0.1 * x);
    }
  }
  SurfaceGridOptions o;
  o.cell_m = 0.1;
  o.extent_quantile = 0.0;
  o.fill_radius_cells = 0;
  const core::SurfaceGrid g = FitSurfaceGrid(points, Eigen::Vector3d(0, 0, 1), o);
  ASSERT_EQ(g.nu, 3);
  ASSERT_EQ(g.nv, 3);
  EXPECT_FALSE(g.defined[g.Index(2, 2)]);
  std::vector<Eigen::Vector3d> vertices;
  EXPECT_EQ(GridTriangles(g, &vertices).size(), 7u);  // 8 for the full 3 × 3, one corner less
  for (const Eigen::Vector3d& v : vertices) {
    // Each cell's depth is its one vertex's; the grid starts at the first vertex, so the cell
    // centres lie half a cell on, at x = 0.1, 0.2, 0.3 for vertices at 0.05, 0.15, 0.25.
    EXPECT_NEAR(v.z(), 1.0 + v.x() - 0.1, 1e-12);
  }
  EXPECT_EQ(FitSurfaceGrid({points[0], points[1]}, Eigen::Vector3d(0, 0, 1), o).nu, 0);
}

}  // namespace
}  // namespace grove::algos
