// Appendix A against plain vector algebra on random inputs, plus each degenerate case.
#include "core/plucker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace grove::core {
namespace {

using Eigen::Vector3d;
constexpr double kTol = 1e-9;
constexpr int kTrials = 200;

Vector3d RandomPoint(Rng& rng) {
  return {rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-5, 5)};
}

Line RandomLine(Rng& rng) {
  return *LineThroughPoints(RandomPoint(rng), RandomPoint(rng));
}

bool OnLine(const Vector3d& p, const Line& l) {
  return (p.cross(l.direction) - l.moment).norm() < 1e-8 * (1 + p.norm());
}

bool OnPlane(const Vector3d& p, const Plane& n) {
  return std::abs(n.normal.dot(p) + n.d) < 1e-8 * n.normal.norm();
}

TEST(PluckerTest, LineThroughPointsHasUnitDirectionAndBothPoints) {
  Rng rng(1);
  for (int i = 0; i < kTrials; ++i) {
    const Vector3d a = RandomPoint(rng), b = RandomPoint(rng);
    const Line l = *LineThroughPoints(a, b);
    EXPECT_NEAR(l.direction.norm(), 1.0, kTol);
    EXPECT_NEAR(l.direction.dot((b - a).normalized()), 1.0, kTol);
    EXPECT_TRUE(OnLine(a, l));
    EXPECT_TRUE(OnLine(b, l));
    EXPECT_NEAR(l.direction.dot(l.moment), 0.0, kTol);
    EXPECT_TRUE(OnLine(l.PointNearestOrigin(), l));
    EXPECT_NEAR(l.PointNearestOrigin().dot(l.direction), 0.0, kTol);
  }
  EXPECT_FALSE(LineThroughPoints(Vector3d(1, 2, 3), Vector3d(1, 2, 3)));
  EXPECT_FALSE(LineFromPointDirection(Vector3d(1, 2, 3), Vector3d::Zero()));
}

TEST(PluckerTest, PlanesThroughPointsAndLines) {
  Rng rng(2);
  for (int i = 0; i < kTrials; ++i) {
    const Vector3d a = RandomPoint(rng), b = RandomPoint(rng), c = RandomPoint(rng);
    const Plane n = *PlaneThroughPoints(a, b, c);
    EXPECT_TRUE(OnPlane(a, n) && OnPlane(b, n) && OnPlane(c, n));
    EXPECT_NEAR(std::abs(n.normal.normalized().dot((b - a).cross(c - a).normalized())), 1.0, kTol);

    const Line l = *LineThroughPoints(a, b);
    const Plane m = *PlaneFromPointAndLine(c, l);
    EXPECT_TRUE(OnPlane(a, m) && OnPlane(b, m) && OnPlane(c, m));

    // two lines meeting at a.
    const Line l1 = *LineThroughPoints(a, b), l2 = *LineThroughPoints(a, c);
    EXPECT_NEAR(ReciprocalProduct(l1, l2), 0.0, 1e-9);
    const Plane k = *PlaneFromLines(l1, l2);
    EXPECT_TRUE(OnPlane(a, k) && OnPlane(b, k) && OnPlane(c, k));
  }
  // Degenerate: collinear points, a point on the line, parallel or skew lines.
  EXPECT_FALSE(PlaneThroughPoints(Vector3d(0, 0, 0), Vector3d(1, 1, 1), Vector3d(2, 2, 2)));
  const Line x = *LineThroughPoints(Vector3d(0, 0, 0), Vector3d(1, 0, 0));
  EXPECT_FALSE(PlaneFromPointAndLine(Vector3d(5, 0, 0), x));
  const Line x_shifted = *LineThroughPoints(Vector3d(0, 1, 0), Vector3d(1, 1, 0));
  EXPECT_FALSE(PlaneFromLines(x, x_shifted));
  const Line skew = *LineThroughPoints(Vector3d(0, 0, 1), Vector3d(0, 1, 1));
  EXPECT_NEAR(std::abs(ReciprocalProduct(x, skew)), 1.0, kTol);  // distance 1 × sin 90°
  EXPECT_FALSE(PlaneFromLines(x, skew));
}

TEST(PluckerTest, AnglesMatchDotAndCrossProducts) {
  Rng rng(3);
  for (int i = 0; i < kTrials; ++i) {
    const Line l1 = RandomLine(rng), l2 = RandomLine(rng);
    const double expected = std::acos(std::clamp(l1.direction.dot(l2.direction), -1.0, 1.0));
    EXPECT_NEAR(AngleBetweenLines(l1, l2), expected, kTol);
    const Vector3d axis = l1.direction.cross(l2.direction);
    EXPECT_NEAR(SignedAngleBetweenLines(l1, l2, axis), expected, 1e-8);
    EXPECT_NEAR(SignedAngleBetweenLines(l1, l2, -axis), -expected, 1e-8);

    const Plane n1{RandomPoint(rng), rng.Uniform(-1, 1)}, n2{RandomPoint(rng), rng.Uniform(-1, 1)};
    EXPECT_NEAR(AngleBetweenPlanes(n1, n2),
                std::acos(n1.normal.normalized().dot(n2.normal.normalized())), kTol);
    // elevation is π/2 minus the angle to the normal.
    EXPECT_NEAR(AngleLinePlane(l1, n1), std::numbers::pi / 2 - std::acos(l1.direction.dot(n1.normal.normalized())), 1e-8);
  }
}

TEST(PluckerTest, LinePlaneIntersectionAndNearestPoints) {
  Rng rng(4);
  for (int i = 0; i < kTrials; ++i) {
    const Line l = RandomLine(rng);
    const Plane n{RandomPoint(rng), rng.Uniform(-3, 3)};
    const Vector3d p = *IntersectLinePlane(l, n);
    EXPECT_TRUE(OnLine(p, l));
    EXPECT_TRUE(OnPlane(p, n));

    const Vector3d q = RandomPoint(rng);
    const Vector3d on_plane = ClosestPointOnPlane(q, n);
    EXPECT_TRUE(OnPlane(on_plane, n));
    EXPECT_NEAR((q - on_plane).normalized().cross(n.normal.normalized()).norm(), 0.0, 1e-7);

    const Vector3d on_line = ClosestPointOnLine(q, l);
    EXPECT_TRUE(OnLine(on_line, l));
    EXPECT_NEAR((q - on_line).dot(l.direction), 0.0, 1e-9);
  }
  const Line x = *LineThroughPoints(Vector3d(0, 0, 1), Vector3d(1, 0, 1));
  EXPECT_FALSE(IntersectLinePlane(x, Plane{Vector3d(0, 0, 1), 0.0}));   // parallel
  EXPECT_FALSE(IntersectLinePlane(x, Plane{Vector3d(0, 0, 1), -1.0}));  // in the plane
}

TEST(PluckerTest, ClosestPointsBetweenLinesMatchTheCommonPerpendicular) {
  Rng rng(5);
  for (int i = 0; i < kTrials; ++i) {
    const Line l1 = RandomLine(rng), l2 = RandomLine(rng);
    const ClosestPoints c = *ClosestPointsBetweenLines(l1, l2);
    EXPECT_TRUE(OnLine(c.on_first, l1));
    EXPECT_TRUE(OnLine(c.on_second, l2));
    const Vector3d gap = c.on_second - c.on_first;
    EXPECT_NEAR(gap.dot(l1.direction), 0.0, 1e-8);
    EXPECT_NEAR(gap.dot(l2.direction), 0.0, 1e-8);
    EXPECT_NEAR(c.distance, std::abs(ReciprocalProduct(l1, l2)) / l1.direction.cross(l2.direction).norm(), 1e-8);

    const Line normal = *CommonNormal(l1, l2);
    EXPECT_TRUE(OnLine(c.on_first, normal));
    if (c.distance > 1e-6) {
      EXPECT_TRUE(OnLine(c.on_second, normal));
    }
    EXPECT_NEAR(normal.direction.dot(l1.direction), 0.0, kTol);
    EXPECT_NEAR(normal.direction.dot(l2.direction), 0.0, kTol);
  }
  // Known case: x axis and the line y = 0 ... at z = 2 along y.
  const Line x = *LineThroughPoints(Vector3d(0, 0, 0), Vector3d(1, 0, 0));
  const Line y2 = *LineThroughPoints(Vector3d(3, 0, 2), Vector3d(3, 1, 2));
  const ClosestPoints c = *ClosestPointsBetweenLines(x, y2);
  EXPECT_TRUE(c.on_first.isApprox(Vector3d(3, 0, 0)));
  EXPECT_TRUE(c.on_second.isApprox(Vector3d(3, 0, 2)));
  EXPECT_NEAR(c.distance, 2.0, kTol);
  // Parallel lines have no unique nearest points nor common normal.
  const Line x_shifted = *LineThroughPoints(Vector3d(0, 1, 0), Vector3d(-1, 1, 0));
  EXPECT_FALSE(ClosestPointsBetweenLines(x, x_shifted));
  EXPECT_FALSE(CommonNormal(x, x_shifted));
}

TEST(PluckerTest, LineFromTwoPlanesLiesInBoth) {
  Rng rng(6);
  for (int i = 0; i < kTrials; ++i) {
    const Plane n1{RandomPoint(rng), rng.Uniform(-3, 3)}, n2{RandomPoint(rng), rng.Uniform(-3, 3)};
    const Line l = *LineFromPlanes(n1, n2);
    EXPECT_NEAR(l.direction.norm(), 1.0, kTol);
    EXPECT_NEAR(l.direction.dot(l.moment), 0.0, 1e-9);
    for (double t : {-2.0, 0.0, 3.0}) {
      const Vector3d p = l.PointNearestOrigin() + t * l.direction;
      EXPECT_TRUE(OnPlane(p, n1));
      EXPECT_TRUE(OnPlane(p, n2));
    }
  }
  EXPECT_FALSE(LineFromPlanes(Plane{Vector3d(0, 0, 1), 0}, Plane{Vector3d(0, 0, 2), 1}));
}

TEST(PluckerTest, TriangleAnglesFromEdgesMatchLawOfCosines) {
  Rng rng(7);
  for (int i = 0; i < kTrials; ++i) {
    const Vector3d a = RandomPoint(rng), b = RandomPoint(rng), c = RandomPoint(rng);
    // Edge i is opposite vertex i.
    const std::array<double, 3> edges = {(b - c).norm(), (c - a).norm(), (a - b).norm()};
    const auto angles = *TriangleAnglesFromEdges(edges);
    EXPECT_NEAR(angles[0], std::acos((b - a).normalized().dot((c - a).normalized())), 1e-7);
    EXPECT_NEAR(angles[1], std::acos((a - b).normalized().dot((c - b).normalized())), 1e-7);
    EXPECT_NEAR(angles[0] + angles[1] + angles[2], std::numbers::pi, 1e-9);
  }
  // An obtuse triangle: 3-4-6 has its largest angle above 90°.
  const auto obtuse = *TriangleAnglesFromEdges({6.0, 3.0, 4.0});
  EXPECT_NEAR(obtuse[0], std::acos((9.0 + 16.0 - 36.0) / 24.0), kTol);
  EXPECT_FALSE(TriangleAnglesFromEdges({1.0, 2.0, 3.0}));  // flat
  EXPECT_FALSE(TriangleAnglesFromEdges({1.0, 1.0, 5.0}));  // impossible
  EXPECT_FALSE(TriangleAnglesFromEdges({0.0, 1.0, 1.0}));  // zero edge
}

TEST(PluckerTest, TetrahedronVolume) {
  EXPECT_NEAR(TetrahedronVolume(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)), 1.0 / 6.0,
              1e-15);
  Rng rng(8);
  for (int i = 0; i < kTrials; ++i) {
    const Vector3d a = RandomPoint(rng), b = RandomPoint(rng), c = RandomPoint(rng), d = RandomPoint(rng);
    Eigen::Matrix4d m;
    m << a.transpose(), 1, b.transpose(), 1, c.transpose(), 1, d.transpose(), 1;
    EXPECT_NEAR(TetrahedronVolume(a, b, c, d), std::abs(m.determinant()) / 6.0, 1e-9);
  }
  EXPECT_EQ(TetrahedronVolume(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 0, 0), Vector3d(0, 1, 0)), 0.0);
}

TEST(PluckerTest, NoNanFromDegenerateInputs) {
  const Line x = *LineThroughPoints(Vector3d(0, 0, 0), Vector3d(1, 0, 0));
  EXPECT_FALSE(std::isnan(AngleBetweenLines(x, x)));
  EXPECT_EQ(AngleBetweenLines(x, x), 0.0);
  EXPECT_FALSE(std::isnan(SignedAngleBetweenLines(x, x, Vector3d::UnitZ())));
  EXPECT_FALSE(std::isnan(ClosestPointOnLine(Vector3d(0, 0, 0), x).norm()));
}

}  // namespace
}  // namespace grove::core
