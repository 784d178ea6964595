#include "core/plucker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grove::core {
namespace {

double SafeAcos(double c) {
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// Tolerance for a length that should vanish, relative to the size of the inputs.
double Tolerance(double scale) {
  return 1e-9 * std::max(1.0, scale);
}

}  // namespace

std::optional<Line> LineThroughPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d delta = p2 - p1;
  const double length = delta.norm();
  if (!(length > kGeometryEpsilon * std::max(1.0, p1.norm()))) return std::nullopt;
  const Eigen::Vector3d s = delta / length;
  return Line{s, p2.cross(s)};
}

std::optional<Line> LineFromPointDirection(const Eigen::Vector3d& point, const Eigen::Vector3d& direction) {
  const double length = direction.norm();
  if (!(length > kGeometryEpsilon)) return std::nullopt;
  const Eigen::Vector3d s = direction / length;
  return Line{s, point.cross(s)};
}

std::optional<Plane> PlaneThroughPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3) {
  const std::optional<Line> l12 = LineThroughPoints(p1, p2);
  if (!l12) return std::nullopt;
  return PlaneFromPointAndLine(p3, *l12);
}

std::optional<Plane> PlaneFromPointAndLine(const Eigen::Vector3d& p, const Line& line) {
  // (q − p) × S for q on the line is normal to both S and q − p.
  const Eigen::Vector3d normal = line.moment - p.cross(line.direction);
  if (!(normal.norm() > Tolerance(p.norm() + line.moment.norm()))) return std::nullopt;
  return Plane{normal, -p.dot(line.moment)};
}

std::optional<Plane> PlaneFromLines(const Line& l1, const Line& l2) {
  const Eigen::Vector3d normal = l1.direction.cross(l2.direction);
  const double scale = l1.moment.norm() + l2.moment.norm();
  if (!(normal.norm() > kGeometryEpsilon)) return std::nullopt;                     // parallel
  if (std::abs(ReciprocalProduct(l1, l2)) > Tolerance(scale)) return std::nullopt;  // skew
  return Plane{normal, -l1.moment.dot(l2.direction)};
}

double ReciprocalProduct(const Line& l1, const Line& l2) {
  return l1.direction.dot(l2.moment) + l2.direction.dot(l1.moment);
}

double AngleBetweenLines(const Line& l1, const Line& l2) {
  return SafeAcos(l1.direction.dot(l2.direction));
}

double SignedAngleBetweenLines(const Line& l1, const Line& l2, const Eigen::Vector3d& axis) {
  const double sine = l1.direction.cross(l2.direction).dot(axis.normalized());
  return std::atan2(sine, l1.direction.dot(l2.direction));
}

double AngleBetweenPlanes(const Plane& n1, const Plane& n2) {
  return SafeAcos(n1.normal.dot(n2.normal) / (n1.normal.norm() * n2.normal.norm()));
}

std::optional<Eigen::Vector3d> IntersectLinePlane(const Line& line, const Plane& plane) {
  const double denom = line.direction.dot(plane.normal);
  if (!(std::abs(denom) > kGeometryEpsilon * plane.normal.norm())) return std::nullopt;
  return (plane.normal.cross(line.moment) - plane.d * line.direction) / denom;
}

double AngleLinePlane(const Line& line, const Plane& plane) {
  const double sine = line.direction.dot(plane.normal) / plane.normal.norm();
  return std::asin(std::clamp(sine, -1.0, 1.0));
}

Eigen::Vector3d ClosestPointOnPlane(const Eigen::Vector3d& p, const Plane& plane) {
  return p - (plane.d + p.dot(plane.normal)) * plane.normal / plane.normal.squaredNorm();
}

Eigen::Vector3d ClosestPointOnLine(const Eigen::Vector3d& p, const Line& line) {
  const Eigen::Vector3d& s = line.direction;
  return s.cross(line.moment - p.cross(s)) / s.squaredNorm() + p;
}

std::optional<ClosestPoints> ClosestPointsBetweenLines(const Line& l1, const Line& l2) {
  const Eigen::Vector3d& s1 = l1.direction;
  const Eigen::Vector3d& s2 = l2.direction;
  const Eigen::Vector3d n = s1.cross(s2);
  const double n2 = n.squaredNorm();
  if (!(n2 > kGeometryEpsilon * kGeometryEpsilon)) return std::nullopt;
  // With q_i = S_i × S0L_i on each line, the nearest points are q_i + t_i S_i where
  // t1 = ((q2 − q1) × S2)·n / |n|² and t2 = ((q2 − q1) × S1)·n / |n|².
  const Eigen::Vector3d q1 = l1.PointNearestOrigin();
  const Eigen::Vector3d q2 = l2.PointNearestOrigin();
  const Eigen::Vector3d w = q2 - q1;
  const double t1 = w.cross(s2).dot(n) / n2;
  const double t2 = w.cross(s1).dot(n) / n2;
  ClosestPoints out;
  out.on_first = q1 + t1 * s1;
  out.on_second = q2 + t2 * s2;
  // The distance is also |S1·S0L2 + S2·S0L1| / |S1 × S2| (the numerator of A-13's d).
  out.distance = (out.on_second - out.on_first).norm();
  return out;
}

std::optional<Line> CommonNormal(const Line& l1, const Line& l2) {
  const std::optional<ClosestPoints> c = ClosestPointsBetweenLines(l1, l2);
  if (!c) return std::nullopt;
  return LineFromPointDirection(c->on_first, l1.direction.cross(l2.direction));
}

std::optional<Line> LineFromPlanes(const Plane& n1, const Plane& n2) {
  const Eigen::Vector3d u = n1.normal.cross(n2.normal);
  const double length = u.norm();
  if (!(length > kGeometryEpsilon * n1.normal.norm() * n2.normal.norm())) return std::nullopt;
  // For x on both planes, x × (S1 × S2) = S1 (x·S2) − S2 (x·S1) = d1 S2 − d2 S1.
  return Line{u / length, (n1.d * n2.normal - n2.d * n1.normal) / length};
}

std::optional<std::array<double, 3>> TriangleAnglesFromEdges(const std::array<double, 3>& l) {
  for (double x : l) {
    if (!(x > 0.0) || !std::isfinite(x)) return std::nullopt;
  }
  const double s = 0.5 * (l[0] + l[1] + l[2]);
  const double heron = s * (s - l[0]) * (s - l[1]) * (s - l[2]);
  if (!(heron > 0.0)) return std::nullopt;
  const double twice_area = 2.0 * std::sqrt(heron);
  std::array<double, 3> angles;
  for (int i = 0; i < 3; ++i) {
    const double a = l[i], b = l[(i + 1) % 3], c = l[(i + 2) % 3];
    // sin θ_i = 2A / (b c) and cos θ_i = (b² + c² − a²) / (2 b c); atan2 keeps obtuse angles.
    angles[i] = std::atan2(2.0 * twice_area, b * b + c * c - a * a);
  }
  return angles;
}

double TetrahedronVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  return std::abs((b - a).dot((c - a).cross(d - a))) / 6.0;
}

}  // namespace grove::core
