// Plücker lines and planes: the dissertation's Appendix A (eqs A-1 … A-19), derived and
// checked against plain vector algebra. Degenerate geometry returns std::nullopt, never NaN.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

namespace grove::core {

// L = {S ; S0L}: unit direction S and moment S0L = p × S of any point p on the line.
struct Line {
  Eigen::Vector3d direction;
  Eigen::Vector3d moment;

  // The point of the line closest to the origin, S × S0L.
  Eigen::Vector3d PointNearestOrigin() const { return direction.cross(moment); }
};

// N = [S ; d]: the points x with S·x + d = 0. S need not be unit length.
struct Plane {
  Eigen::Vector3d normal;
  double d = 0.0;
};

struct ClosestPoints {
  Eigen::Vector3d on_first;   // point of the first line nearest the second
  Eigen::Vector3d on_second;  // point of the second line nearest the first
  double distance = 0.0;      // |on_second - on_first|
};

// Sines of angles below this count as parallel; lengths below it (times scale) as zero.
inline constexpr double kGeometryEpsilon = 1e-12;

// the line through p1 and p2, directed from p1 to p2. nullopt when p1 == p2.
std::optional<Line> LineThroughPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2);
// The line through `point` along `direction` (normalised). nullopt for a zero direction.
std::optional<Line> LineFromPointDirection(const Eigen::Vector3d& point, const Eigen::Vector3d& direction);

// the plane through three points. nullopt when they are collinear.
std::optional<Plane> PlaneThroughPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3);
// the plane through a point and a line. nullopt when the point lies on the line.
std::optional<Plane> PlaneFromPointAndLine(const Eigen::Vector3d& p, const Line& line);
// the plane holding two coplanar, non-parallel lines. nullopt otherwise.
std::optional<Plane> PlaneFromLines(const Line& l1, const Line& l2);

// S1·S0L2 + S2·S0L1: zero exactly when the lines are coplanar (meet or are parallel).
double ReciprocalProduct(const Line& l1, const Line& l2);

// the angle between the lines' directions, in [0, π].
double AngleBetweenLines(const Line& l1, const Line& l2);
// the angle from l1 to l2 in (-π, π], positive when counter-clockwise about `axis`.
// A-6 as typeset takes the sign of a vector; a sign needs a reference axis, which this names.
double SignedAngleBetweenLines(const Line& l1, const Line& l2, const Eigen::Vector3d& axis);
// the angle between the planes' normals, in [0, π].
double AngleBetweenPlanes(const Plane& n1, const Plane& n2);

// the point where the line crosses the plane. nullopt when parallel (or in the plane).
std::optional<Eigen::Vector3d> IntersectLinePlane(const Line& line, const Plane& plane);
// the elevation of the line above the plane, in [-π/2, π/2], positive along the normal.
// (A-10 as typeset, acos(S1·S2) − π/2, is this angle with its sign flipped.)
double AngleLinePlane(const Line& line, const Plane& plane);

// the point of the plane nearest p.
Eigen::Vector3d ClosestPointOnPlane(const Eigen::Vector3d& p, const Plane& plane);
// the point of the line nearest p.
Eigen::Vector3d ClosestPointOnLine(const Eigen::Vector3d& p, const Line& line);
// the mutually nearest points of two lines. nullopt when parallel.
std::optional<ClosestPoints> ClosestPointsBetweenLines(const Line& l1, const Line& l2);
// the common normal, from l1's nearest point along S1 × S2. nullopt when parallel.
std::optional<Line> CommonNormal(const Line& l1, const Line& l2);
// the line where two planes meet, along S1 × S2 (A-15 as typeset writes a dot product).
// nullopt when the planes are parallel.
std::optional<Line> LineFromPlanes(const Plane& n1, const Plane& n2);

// the angles opposite each edge of a triangle with edge lengths l, summing to π.
// nullopt when the lengths violate the triangle inequality or one is not positive.
// (A-18 as typeset drops the opposite edge from the numerator and cannot tell an obtuse angle.)
std::optional<std::array<double, 3>> TriangleAnglesFromEdges(const std::array<double, 3>& l);

// the volume of the tetrahedron (a, b, c, d): |(b−a)·((c−a)×(d−a))| / 6.
double TetrahedronVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d);

}  // namespace grove::core
