#include "sim/simulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/pose.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/recording.h"
#include "core/rng.h"
#include "sim/arm.h"
#include "sim/arm_path.h"
#include "sim/recorders.h"
#include "sim/vehicle.h"

namespace grove::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = core::kRadiansPerDegree;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Eigen::Vector3d RandomDirection(core::Rng& rng) {
  const Eigen::Vector3d v = core::NormalVector3(rng);
  return v.norm() > 1e-12 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitX();
}

SimulationSummary SimulateArm(const SimulationInputs& in, const std::filesystem::path& dir) {
  SimulationSummary summary;
  const ArmOptions& o = in.platform.arm;
  auto t0 = Clock::now();
  const ArmModel arm(ArmModel::DefaultModelPath(), SensorMount(o.camera_mount));
  const ArmTrajectory plan = ArmTrajectory::Plan(o, arm, *in.grove);
  summary.simulated_s = plan.duration_s();
  const auto world_from_camera = [&](double t) { return plan.world_from_base() * arm.CameraPose(plan.JointsAt(t)); };
  std::vector<double> captures;
  std::string shots = "shot,reached,ik_position_error_m,capture_t_s,tx,ty,tz\n", joints = "t_s,q1,q2,q3,q4,q5,q6,q7\n";
  char line[256];
  for (size_t i = 0; i < plan.shots().size(); ++i) {
    const Shot& s = plan.shots()[i];
    ++summary.shots_planned;
    summary.shots_added += s.added;
    summary.shots_unreachable += !s.reached;
    const Eigen::Vector3d& p = s.world_from_camera.translation;
    std::snprintf(line, sizeof(line), "%zu,%d,%.6f,%.6f,%.6f,%.6f,%.6f\n", i, s.reached ? 1 : 0, s.position_error_m,
                  s.capture_t_s, p.x(), p.y(), p.z());
    shots += line;
    if (!s.reached) continue;
    captures.push_back(s.capture_t_s);
    std::snprintf(line, sizeof(line), "%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", s.capture_t_s, s.q[0], s.q[1], s.q[2], s.q[3],
                  s.q[4], s.q[5], s.q[6]);
    joints += line;
  }
  core::WriteRecordingFile(dir, core::files::kArmShots, shots);
  core::WriteRecordingFile(dir, core::files::kArmJoints, joints);
  const core::CameraModel& k = in.sensors.camera.intrinsics;
  arm.WriteMjcf(core::PathOf(dir, core::files::kArmMjcf), plan.world_from_base(), plan.JointsAt(0.0),
                2.0 * std::atan(0.5 * k.height / k.fy) / kDeg);
  WritePoseTrack(dir, core::files::kTrueArmCameraPath, "true world_from_camera on the clock", world_from_camera,
                 summary.simulated_s, 5 * in.step_s);
  summary.platform_s = Since(t0);
  t0 = Clock::now();
  const ReportedPoseModel reported(o.reported_pose_error, in.seed);
  summary.frames = RecordCamera(in.sensors.camera, *in.grove, in.seed, captures, world_from_camera, &reported, dir, in.progress);
  summary.camera_s = Since(t0);
  return summary;
}

SimulationSummary SimulateVehicle(const SimulationInputs& in, const std::filesystem::path& dir) {
  SimulationSummary summary;
  const VehicleOptions& o = in.platform.vehicle;
  auto t0 = Clock::now();
  const PoseTrack track = DriveVehicle(o, PlanVehiclePath(o, in.grove->options), in.step_s);
  summary.simulated_s = track.end_s();
  const auto vehicle_at = [&](double t) { return track.At(t); };
  WritePoseTrack(dir, core::files::kTrueVehiclePath, "true rear-axle path, world_from_vehicle", vehicle_at, summary.simulated_s,
                 5 * in.step_s);
  summary.platform_s = Since(t0);

  // LADAR on the rear axle.
  t0 = Clock::now();
  const core::Rigid3d vehicle_from_ladar = SensorMount(o.ladar_mount);
  const core::PoseAtTime world_from_ladar = [&](double t) { return track.At(t) * vehicle_from_ladar; };
  const double rate = in.sensors.ladar.rate_hz;
  const int scans = static_cast<int>(std::floor(summary.simulated_s * rate + 1e-9));
  summary.ladar_scans = {0, scans};
  if (in.shard.count > 1) {
    // Each scan goes to the alley nearest the vehicle when it starts: alley k runs along
    // y = (k − ½)·row_spacing, the n-th driven being first_alley + n·alley_step.
    const int alleys = o.path == VehiclePath::kAlley ? 1 : o.alleys;
    const auto ordinal = [&](int scan) {
      const double y = track.At(scan / rate).translation.y();
      const double n = (y / in.grove->options.row_spacing_m + 0.5 - o.first_alley) / o.alley_step;
      return std::clamp(static_cast<int>(std::lround(n)), 0, alleys - 1);
    };
    const auto first_of = [&](int group) {  // the first scan of the shard `group`'s alleys
      const int lowest = static_cast<int>(static_cast<long long>(group) * alleys / in.shard.count);
      int s = 0;
      while (s < scans && ordinal(s) < lowest) ++s;
      return s;
    };
    summary.ladar_scans = {first_of(in.shard.index), in.shard.index + 1 < in.shard.count ? first_of(in.shard.index + 1) : scans};
  }
  summary.ladar =
      RecordLadar(in.sensors.ladar, *in.grove, in.seed, world_from_ladar, summary.simulated_s, dir, summary.ladar_scans);
  summary.ladar_s = Since(t0);

  // GPS: the antenna reports the LADAR's position, as in the dissertation's set-up.
  t0 = Clock::now();
  summary.fixes = RecordGps(
      in.sensors.gps, *in.grove, in.seed, [&](double t) { return world_from_ladar(t).translation; }, summary.simulated_s, dir);
  summary.gps_s = Since(t0);

  // The camera, facing the canopy.
  if (!o.camera) return summary;
  t0 = Clock::now();
  const core::Rigid3d vehicle_from_camera = CameraMount(o.camera_mount);
  const ReportedPoseModel reported(o.reported_pose_error, in.seed);
  summary.frames = RecordCamera(
      in.sensors.camera, *in.grove, in.seed, ScheduleTimes(in.sensors.camera.fps, summary.simulated_s),
      [&](double t) { return track.At(t) * vehicle_from_camera; }, &reported, dir, in.progress,
      /*panorama=*/true);
  summary.camera_s = Since(t0);
  return summary;
}

}  // namespace

core::Rigid3d CameraMount(const MountOptions& m) {
  return core::WorldFromCameraLooking(Eigen::Vector3d(m.x_m, m.y_m, m.z_m), m.roll_deg * kDeg, m.pitch_deg * kDeg,
                                      m.yaw_deg * kDeg);
}

core::Rigid3d SensorMount(const MountOptions& m) {
  return core::Rigid3d::FromRollPitchYaw(m.roll_deg * kDeg, m.pitch_deg * kDeg, m.yaw_deg * kDeg,
                                         Eigen::Vector3d(m.x_m, m.y_m, m.z_m));
}

ReportedPoseModel::ReportedPoseModel(const ReportedPoseErrorOptions& options, std::uint64_t seed)
    : options_(options), seed_(seed) {
  core::Rng rng = core::Rng::Stream(seed, "sim.reported_pose.bias");
  const Eigen::Vector3d offset = options.bias_position_m * RandomDirection(rng);
  const Eigen::Vector3d axis = RandomDirection(rng);
  bias_ = core::Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(options.bias_rotation_deg * kDeg, axis)), offset);
}

core::PoseUncertainty ReportedPoseModel::Stated() const {
  const double scale = options_.noise == PoseNoise::kBounded ? 1.0 / std::sqrt(5.0) : 1.0;
  return {scale * options_.position_m, scale * options_.rotation_deg};
}

core::Rigid3d ReportedPoseModel::Report(const core::Rigid3d& truth, std::uint64_t frame) const {
  core::Rng rng = core::Rng::Stream(seed_, "sim.reported_pose.noise", frame);
  // Per axis at unit σ, or uniform in the unit ball (a random direction, radius ∛u).
  const auto draw = [&] {
    if (options_.noise != PoseNoise::kBounded) return core::NormalVector3(rng);
    const Eigen::Vector3d direction = RandomDirection(rng);
    return Eigen::Vector3d(std::cbrt(rng.Uniform()) * direction);
  };
  const Eigen::Vector3d dp = draw();
  const Eigen::Vector3d dr = draw();
  const Eigen::Vector3d rotation = options_.rotation_deg * kDeg * dr;
  const core::Rigid3d noise(rotation.norm() > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(rotation.norm(), rotation.normalized()))
                                                : Eigen::Quaterniond::Identity(),
                            options_.position_m * dp);
  // Errors in the world frame: the position offsets add, the rotations compose on the left.
  const core::Rigid3d error = noise * bias_;
  return core::Rigid3d(error.rotation * truth.rotation, truth.translation + error.translation);
}

SimulationSummary Simulate(const SimulationInputs& in, const std::filesystem::path& run_dir) {
  in.platform.Validate();  // the sensors check theirs where they start
  if (in.shard.count > 1 && in.platform.type != PlatformType::kVehicle) throw core::RuntimeError("a shard is a vehicle's");
  if (in.platform.type == PlatformType::kArm) return SimulateArm(in, run_dir);
  if (in.platform.type == PlatformType::kVehicle) return SimulateVehicle(in, run_dir);
  return SimulationSummary{};
}

}  // namespace grove::sim
