// The R1207-like harvesting arm in MuJoCo: forward kinematics of its camera site, the site's
// Jacobian, and damped-least-squares inverse kinematics within the joint limits.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/pose.h"

namespace grove::sim {

inline constexpr int kArmJoints = 7;
using JointVector = Eigen::Matrix<double, kArmJoints, 1>;

struct IkResult {
  enum class Status { kReached, kUnreachable };
  Status status = Status::kUnreachable;
  JointVector q = JointVector::Zero();
  double position_error_m = 0.0;  // left when it stopped
  double rotation_error_rad = 0.0;
  int iterations = 0;
};

class ArmModel {
 public:
  // Loads the MJCF file and moves its camera site to `flange_from_camera`. Throws
  // core::InputError naming the file when MuJoCo rejects it.
  ArmModel(const std::filesystem::path& mjcf, const core::Rigid3d& flange_from_camera);
  ~ArmModel();
  ArmModel(const ArmModel&) = delete;
  ArmModel& operator=(const ArmModel&) = delete;

  // base_from_camera (the trailer's frame) at joint angles q.
  core::Rigid3d CameraPose(const JointVector& q) const;
  core::Rigid3d FlangePose(const JointVector& q) const;
  // The camera site's 6×7 Jacobian [linear; angular] in the base frame.
  Eigen::Matrix<double, 6, kArmJoints> Jacobian(const JointVector& q) const;
  const JointVector& lower_limits() const { return lower_; }
  const JointVector& upper_limits() const { return upper_; }
  bool WithinLimits(const JointVector& q) const;

  // Joint angles that put the camera at base_from_camera, starting from `seed`; within
  // `position_tol_m` and `rotation_tol_rad` or reported unreachable with what is left.
  IkResult SolveIk(const core::Rigid3d& base_from_camera, const JointVector& seed, double position_tol_m = 1e-5,
                   double rotation_tol_rad = 1e-5) const;

  // The model as a MuJoCo user runs it (MJCF, written by MuJoCo itself): the trailer welded at
  // world_from_base, the MJCF camera at this mount with a vertical field of view of fovy_deg,
  // and the "home" key (joints and the servos' targets) at `home`. Throws core::RuntimeError.
  void WriteMjcf(const std::filesystem::path& file, const core::Rigid3d& world_from_base, const JointVector& home,
                 double fovy_deg) const;

  // The default model file of the source tree.
  static std::filesystem::path DefaultModelPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  JointVector lower_, upper_;
};

}  // namespace grove::sim
