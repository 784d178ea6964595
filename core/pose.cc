#include "core/pose.h"

namespace grove::core {

Rigid3d Rigid3d::FromRollPitchYaw(double roll, double pitch, double yaw, const Eigen::Vector3d& t) {
  const Eigen::Quaterniond r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return Rigid3d(r, t);
}

Rigid3d WorldFromCameraLooking(const Eigen::Vector3d& position, double roll, double pitch, double yaw) {
  Eigen::Matrix3d body_from_camera;
  body_from_camera.col(0) = -Eigen::Vector3d::UnitY();  // image right
  body_from_camera.col(1) = -Eigen::Vector3d::UnitZ();  // image down
  body_from_camera.col(2) = Eigen::Vector3d::UnitX();   // optical axis
  const Rigid3d body = Rigid3d::FromRollPitchYaw(roll, pitch, yaw, position);
  return Rigid3d(body.rotation * Eigen::Quaterniond(body_from_camera), position);
}

Rigid3d Rigid3d::Inverse() const {
  const Eigen::Quaterniond r_inv = rotation.conjugate();
  return Rigid3d(r_inv, -(r_inv * translation));
}

Eigen::Matrix4d Rigid3d::ToMatrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Rigid3d operator*(const Rigid3d& a_from_b, const Rigid3d& b_from_c) {
  return Rigid3d(a_from_b.rotation * b_from_c.rotation, a_from_b.rotation * b_from_c.translation + a_from_b.translation);
}

Rigid3d Interpolate(const Rigid3d& a, const Rigid3d& b, double t) {
  return Rigid3d(a.rotation.slerp(t, b.rotation), (1.0 - t) * a.translation + t * b.translation);
}

}  // namespace grove::core
