#include "algos/recon/plucker_triangulation.h"

#include <cmath>
#include <numbers>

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
  const double min_angle = options.min_angle_deg * std::numbers::pi / 180.0;
  if (out.angle_rad < min_angle || out.angle_rad > std::numbers::pi - min_angle) return out;
  const std::optional<core::ClosestPoints> c = core::ClosestPointsBetweenLines(*l1, *l2);  // 8-6, 8-7
  if (!c) return out;
  out.gap_m = c->distance;
  out.point = 0.5 * (c->on_first + c->on_second);  // 8-8
  const bool in_front = (c->on_first - t1).dot(l1->direction) > 0.0 && (c->on_second - t2).dot(l2->direction) > 0.0;
  out.status = in_front ? TriangulationStatus::kOk : TriangulationStatus::kBehindCamera;
  return out;
}

}  // namespace grove::algos
