#include "scenes/crown.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/hull.h"

namespace grove::scenes {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

TEST(CrownTest, IcosphereIsTheSphericalDelaunayTriangulationOfItsVertices) {
  // On the sphere, Delaunay ⇔ convex hull: every face's plane has all vertices on one side.
  for (int level = 0; level <= 3; ++level) {
    const Mesh m = UnitIcosphere(level);
    EXPECT_EQ(m.TriangleCount(), 20u << (2 * level));
    EXPECT_GT(m.EnclosedVolume(), 0.0);  // faces point outwards
    for (const auto& t : m.triangles) {
      const Vector3d a = m.positions[t[0]].cast<double>();
      const Vector3d n = (m.positions[t[1]].cast<double>() - a).cross(m.positions[t[2]].cast<double>() - a);
      for (const auto& p : m.positions) ASSERT_LE(n.dot(p.cast<double>() - a), 1e-6) << "level " << level;
    }
  }
}

TEST(CrownTest, WithoutBumpsTheCrownIsAnEllipsoidOfExactVolume) {
  const GaussianCrown crown(Vector2d(1, 2), 1.5, 0.4, 2.9, {});
  const double c = (2.9 - 0.4) / 2.0;
  EXPECT_NEAR(crown.semi_axes().z(), c, 1e-9);
  EXPECT_NEAR(crown.TopZ(), 2.9, 1e-9);
  EXPECT_TRUE(crown.center().isApprox(Vector3d(1, 2, 0.4 + c)));
  const double analytic = 4.0 / 3.0 * kPi * 1.5 * 1.5 * c;
  EXPECT_NEAR(crown.Volume() / analytic, 1.0, 1e-9);
  EXPECT_NEAR(crown.HullVolume() / analytic, 1.0, 1e-5);  // convex: the hull is the body
  EXPECT_NEAR(crown.GroundFootprint().area_m2 / (kPi * 1.5 * 1.5), 1.0, 1e-9);
  EXPECT_NEAR(crown.GroundFootprint().radius_m, 1.5, 1e-9);
}

TEST(CrownTest, MeshVolumeConvergesToTheExactVolumeAsSamplingRefines) {
  const GaussianCrown crown(Vector2d(0, 0), 1.4, 0.3, 2.6,
                            {{Vector3d(1, 0, 0.5), 0.3, 0.5}, {Vector3d(-1, 1, 0), -0.15, 0.4}, {Vector3d(0, 0, 1), 0.2, 0.6}});
  const double exact = crown.Volume();
  EXPECT_NEAR(crown.VolumeByQuadrature(512) / exact, 1.0, 1e-7);
  double previous_error = 1.0;
  for (int level = 2; level <= 6; ++level) {
    const double error = std::abs(crown.Surface(level).EnclosedVolume() / exact - 1.0);
    EXPECT_LT(error, previous_error) << "level " << level;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3);                      // < 0.1 % at level 6
  EXPECT_GE(crown.HullVolume(), exact * (1.0 - 1e-5));  // the hull holds the envelope
  EXPECT_NEAR(crown.TopZ(), 2.6, 1e-6);
  // The lowest point sits at the skirt height.
  const Mesh fine = crown.Surface(6);
  float lowest = 1e9f;
  for (const auto& p : fine.positions) lowest = std::min(lowest, p.z());
  EXPECT_NEAR(lowest, 0.3, 2e-3);
}

TEST(CrownTest, HeightFieldWithoutBumpsIsAnAnalyticGaussianMound) {
  const double radius = 1.6, bottom = 0.2, top = 2.2;
  const HeightFieldCrown crown(Vector2d(3, 4), radius, bottom, top, {});
  EXPECT_NEAR(crown.TopZ(), top, 1e-9);
  // ∫ h dA over the disc with h = H exp(−r²/2σ²), σ = R/2: 2πσ²H(1 − e^{−R²/2σ²}).
  const double sigma = radius / 2.0, h = top - bottom;
  const double analytic = 2.0 * kPi * sigma * sigma * h * (1.0 - std::exp(-radius * radius / (2 * sigma * sigma)));
  EXPECT_NEAR(crown.Volume() / analytic, 1.0, 1e-9);
  EXPECT_NEAR(crown.Surface(6).EnclosedVolume() / analytic, 1.0, 1e-3);
  EXPECT_GT(crown.Surface(3).EnclosedVolume(), 0.0);
  EXPECT_NEAR(crown.GroundFootprint().area_m2, kPi * radius * radius, 1e-12);
}

TEST(CrownTest, HeightFieldTopIsTheDelaunayTriangulationOfItsSamples) {
  const HeightFieldCrown crown(Vector2d(0, 0), 1.0, 0.0, 1.0, {{Vector2d(0.3, 0.2), 0.4, 0.3}});
  const Mesh top = crown.FoliageSurface(3);
  // Empty circumcircles: no footprint sample lies inside any top triangle's circumcircle.
  std::vector<Vector2d> xy;
  for (const auto& p : top.positions) xy.push_back(p.head<2>().cast<double>());
  int checked = 0;
  for (const auto& t : top.triangles) {
    const Vector2d a = xy[t[0]], b = xy[t[1]], c = xy[t[2]];
    const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area2) < 1e-9) continue;  // the rim wall's vertical faces
    ASSERT_GT(area2, 0.0);                 // counter-clockwise from above: normals point up
    const double d = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
    const Vector2d center(
        (a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) + c.squaredNorm() * (a.y() - b.y())) / d,
        (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) + c.squaredNorm() * (b.x() - a.x())) / d);
    const double r2 = (a - center).squaredNorm();
    for (const Vector2d& p : xy) ASSERT_GE((p - center).squaredNorm(), r2 * (1 - 1e-9));
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(CrownTest, HullOfASampledSphereApproachesItsVolume) {
  const Mesh sphere = UnitIcosphere(6);
  std::vector<Vector3d> points;
  for (const auto& p : sphere.positions) points.push_back(2.0 * p.cast<double>());
  const double analytic = 4.0 / 3.0 * kPi * 8.0;
  EXPECT_NEAR(*core::ConvexHullVolume(points) / analytic, 1.0, 1e-3);
  EXPECT_FALSE(core::ConvexHullVolume({Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(1, 1, 0)}));
  EXPECT_FALSE(core::ConvexHullVolume({Vector3d(0, 0, 0)}));
}

TEST(CrownTest, GaussLegendreIntegratesPolynomialsExactly) {
  std::vector<double> x, w;
  GaussLegendre(8, &x, &w);
  double sum_w = 0, sum_x14 = 0;
  for (int i = 0; i < 8; ++i) {
    sum_w += w[i];
    sum_x14 += w[i] * std::pow(x[i], 14);
  }
  EXPECT_NEAR(sum_w, 2.0, 1e-14);
  EXPECT_NEAR(sum_x14, 2.0 / 15.0, 1e-14);  // exact up to degree 2n − 1 = 15
}

}  // namespace
}  // namespace grove::scenes
