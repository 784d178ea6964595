// Rigid transforms named for what they map: `world_from_camera * p_in_camera = p_in_world`.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <numbers>

namespace grove::core {

// Degrees and radians: deg · π / 180 and rad · 180 / π, evaluated in that order; and the constant
// factors, for the code that multiplies by π / 180 (its results differ from Radians() in the last
// bit, so each keeps its own: the recorded outputs stay byte-identical).
constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
constexpr double Radians(double deg) {
  return deg * std::numbers::pi / 180.0;
}
constexpr double Degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

struct Rigid3d;
using PoseAtTime = std::function<Rigid3d(double t_s)>;  // a trajectory: the pose at each time

struct Rigid3d {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Rigid3d() = default;
  Rigid3d(const Eigen::Quaterniond& r, const Eigen::Vector3d& t) : rotation(r.normalized()), translation(t) {}

  // Rotation from roll (x), pitch (y), yaw (z) applied in that order: R = Rz(yaw) Ry(pitch) Rx(roll).
  static Rigid3d FromRollPitchYaw(double roll, double pitch, double yaw, const Eigen::Vector3d& t);

  Rigid3d Inverse() const;
  Eigen::Matrix4d ToMatrix() const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

// world_from_camera of an OpenCV camera (x right, y down, z forward) at `position`: with zero
// angles it looks along world x (east), image right is world −y, image down world −z; then
// roll turns it about its optical axis, pitch tilts it down (positive) and yaw turns its
// heading counter-clockwise from east: R = Rz(yaw) Ry(pitch) Rx(roll) R_body_from_camera.
Rigid3d WorldFromCameraLooking(const Eigen::Vector3d& position, double roll, double pitch, double yaw);

// a_from_c = a_from_b * b_from_c.
Rigid3d operator*(const Rigid3d& a_from_b, const Rigid3d& b_from_c);

// Slerp on rotation, linear on translation; t in [0, 1] goes from a to b.
Rigid3d Interpolate(const Rigid3d& a, const Rigid3d& b, double t);

}  // namespace grove::core
