#include "sim/platform_options.h"

namespace grove::sim {

void MountOptions::Visit(core::FieldVisitor& v) {
  v.Real("x_m", x_m, -10.0, 10.0);
  v.Real("y_m", y_m, -10.0, 10.0);
  v.Real("z_m", z_m, -10.0, 10.0);
  v.Real("roll_deg", roll_deg, -180.0, 180.0);
  v.Real("pitch_deg", pitch_deg, -180.0, 180.0);
  v.Real("yaw_deg", yaw_deg, -180.0, 180.0);
}

void ReportedPoseErrorOptions::Visit(core::FieldVisitor& v) {
  v.Choice("noise", noise);
  v.Real("position_m", position_m, 0.0, 1.0);
  v.Real("rotation_deg", rotation_deg, 0.0, 30.0);
  v.Real("bias_position_m", bias_position_m, 0.0, 1.0);
  v.Real("bias_rotation_deg", bias_rotation_deg, 0.0, 30.0);
}

void ZigzagOptions::Visit(core::FieldVisitor& v) {
  v.Integer("tree", tree, 1, 4095);
  v.Real("width_m", width_m, 0.0, 3.0);
  v.Real("height_m", height_m, 0.0, 3.0);
  v.Real("center_height_m", center_height_m, 0.0, 10.0);
  v.Real("standoff_m", standoff_m, 0.05, 2.0);
  v.Integer("shots", shots, 1, 10000);
  v.Real("stop_s", stop_s, 0.0, 60.0);
  v.Real("max_step_in", max_step_in, 0.1, 100.0);
  v.Real("joint_speed_rad_s", joint_speed_rad_s, 0.01, 10.0);
}

void ArmOptions::Visit(core::FieldVisitor& v) {
  v.Real("base_x_m", base_x_m, -10000.0, 10000.0);
  v.Real("base_y_m", base_y_m, -10000.0, 10000.0);
  v.Real("base_yaw_deg", base_yaw_deg, -360.0, 360.0);
  v.Real("base_z_m", base_z_m, 0.0, 5.0);
  v.Real("reach_m", reach_m, 0.0, 3.0);
  v.Section("camera_mount", [&](core::FieldVisitor& s) { camera_mount.Visit(s); });
  v.Section("path", [&](core::FieldVisitor& s) { path.Visit(s); });
  v.Section("reported_pose_error", [&](core::FieldVisitor& s) { reported_pose_error.Visit(s); });
}

void VibrationOptions::Visit(core::FieldVisitor& v) {
  v.Real("amplitude_m", amplitude_m, 0.0, 0.5);
  v.Real("frequency_hz", frequency_hz, 0.0, 50.0);
  v.Real("roll_amplitude_deg", roll_amplitude_deg, 0.0, 20.0);
  v.Real("yaw_amplitude_deg", yaw_amplitude_deg, 0.0, 20.0);
  v.Real("sway_frequency_hz", sway_frequency_hz, 0.0, 50.0);
}

void VehicleOptions::Visit(core::FieldVisitor& v) {
  v.Choice("path", path);
  v.Integer("first_alley", first_alley, 0, 64);
  v.Integer("alleys", alleys, 1, 64);
  v.Integer("alley_step", alley_step, 1, 2);
  v.Real("speed_mps", speed_mps, 0.01, 10.0);
  v.Real("start_margin_m", start_margin_m, 0.0, 100.0);
  v.Real("wheelbase_m", wheelbase_m, 0.3, 10.0);
  v.Real("lookahead_m", lookahead_m, 0.2, 20.0);
  v.Real("axle_height_m", axle_height_m, 0.0, 5.0);
  v.Real("duration_s", duration_s, 0.0, 36000.0);
  v.Boolean("camera", camera);
  v.Section("vibration", [&](core::FieldVisitor& s) { vibration.Visit(s); });
  v.Section("ladar_mount", [&](core::FieldVisitor& s) { ladar_mount.Visit(s); });
  v.Section("camera_mount", [&](core::FieldVisitor& s) { camera_mount.Visit(s); });
  v.Section("reported_pose_error", [&](core::FieldVisitor& s) { reported_pose_error.Visit(s); });
}

void PlatformOptions::Visit(core::FieldVisitor& v) {
  v.Choice("type", type);
  v.Section("arm", [&](core::FieldVisitor& s) { arm.Visit(s); });
  v.Section("vehicle", [&](core::FieldVisitor& s) { vehicle.Visit(s); });
}

void PlatformOptions::Validate() const {
  core::ValidateOptions(*this, "platform");
}

}  // namespace grove::sim
