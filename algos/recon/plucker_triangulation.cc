#include "algos/recon/plucker_triangulation.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/pose.h"
#include "core/plucker.h"

namespace grove::algos {

TriangulatedPoint TriangulatePlucker(const core::Rigid3d& world_from_camera1, const Eigen::Vector2d& xn1,
                                     const core::Rigid3d& world_from_camera2, const Eigen::Vector2d& xn2,
                                     const PluckerOptions& options) {
  TriangulatedPoint out;
  // 8-3: the feature's point on the image plane (z = 1) in world coordinates; 8-2: its ray.
  const Eigen::Vector3d t1 = world_from_camera1.translation, t2 = world_from_camera2.translation;
  const Eigen::Vector3d p1 = world_from_camera1 * Eigen::Vector3d(xn1.x(), xn1.y(), 1.0);
  const Eigen::Vector3d p2 = world_from_camera2 * Eigen::Vector3d(xn2.x(), xn2.y(), 1.0);
  const std::optional<core::Line> l1 = core::LineThroughPoints(t1, p1), l2 = core::LineThroughPoints(t2, p2);
  if (!l1 || !l2) return out;
  out.angle_rad = core::AngleBetweenLines(*l1, *l2);  // 8-5
  const double min_angle = core::Radians(options.min_angle_deg);
  if (out.angle_rad < min_angle || out.angle_rad > std::numbers::pi - min_angle) return out;
  const std::optional<core::ClosestPoints> c = core::ClosestPointsBetweenLines(*l1, *l2);  // 8-6, 8-7
  if (!c) return out;
  out.gap_m = c->distance;
  out.point = 0.5 * (c->on_first + c->on_second);  // 8-8
  const bool in_front = (c->on_first - t1).dot(l1->direction) > 0.0 && (c->on_second - t2).dot(l2->direction) > 0.0;
  out.status = in_front ? TriangulationStatus::kOk : TriangulationStatus::kBehindCamera;
  return out;
}

TriangulatedPoint TriangulatePluckerViews(const std::vector<core::Rigid3d>& world_from_camera,
                                          const std::vector<Eigen::Vector2d>& xn, const PluckerOptions& options) {
  TriangulatedPoint out;
  if (world_from_camera.size() != xn.size() || xn.size() < 2) return out;
  std::vector<core::Line> lines;
  for (size_t i = 0; i < xn.size(); ++i) {
    const Eigen::Vector3d& t = world_from_camera[i].translation;
    const auto line = core::LineThroughPoints(t, world_from_camera[i] * Eigen::Vector3d(xn[i].x(), xn[i].y(), 1.0));
    if (!line) return out;
    lines.push_back(*line);
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    for (size_t j = i + 1; j < lines.size(); ++j)
      out.angle_rad = std::max(out.angle_rad, core::AngleBetweenLines(lines[i], lines[j]));
  }
  const double min_angle = core::Radians(options.min_angle_deg);
  if (out.angle_rad < min_angle) return out;
  // |x × S − S0L|² = |[S]ₓᵀ x − S0L|²: the normal equations Σ (I − S Sᵀ) x = Σ S × S0L (the
  // point of each line nearest the origin, since S is unit).
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const core::Line& l : lines) {
    const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - l.direction * l.direction.transpose();
    a += projector;
    b += l.PointNearestOrigin();
  }
  const Eigen::LDLT<Eigen::Matrix3d> solve(a);
  if (solve.info() != Eigen::Success || !(std::abs(a.determinant()) > core::kGeometryEpsilon)) return out;
  out.point = solve.solve(b);
  if (!out.point.allFinite()) return out;
  double squares = 0.0;
  bool in_front = true;
  for (size_t i = 0; i < lines.size(); ++i) {
    squares += (out.point.cross(lines[i].direction) - lines[i].moment).squaredNorm();
    in_front = in_front && (out.point - world_from_camera[i].translation).dot(lines[i].direction) > 0.0;
  }
  out.gap_m = std::sqrt(squares / static_cast<double>(lines.size()));
  out.status = in_front ? TriangulationStatus::kOk : TriangulationStatus::kBehindCamera;
  return out;
}

}  // namespace grove::algos
