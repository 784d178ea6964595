// The scenario's platform: section — the harvesting arm on its trailer, or the scouting vehicle.
#pragma once

#include <array>
#include <string_view>

#include "core/config.h"

namespace grove::sim {

enum class PoseNoise { kGaussian, kBounded };
constexpr std::array<std::string_view, 2> ChoiceNames(PoseNoise) {
  return {"gaussian", "bounded"};
}

enum class VehiclePath { kAlley, kSerpentine };  // one straight alley, or every second alley
constexpr std::array<std::string_view, 2> ChoiceNames(VehiclePath) {
  return {"alley", "serpentine"};
}

// What carries the sensors; recording: a real log (the scenario's recording: section).
enum class PlatformType { kNone, kArm, kVehicle, kRecording };
constexpr std::array<std::string_view, 4> ChoiceNames(PlatformType) {
  return {"none", "arm", "vehicle", "recording"};
}

struct MountOptions {  // a sensor's pose on its carrier: metres from its origin (a vehicle's rear-axle centre, axle_height_m
                       // above the ground), degrees
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
  void Visit(core::FieldVisitor& v);
};

// What the robot reports of its camera pose: true pose ⊕ error. A bias is drawn once per run
// (random direction, the given size); noise afresh for every frame: Gaussian (σ per axis), or
// bounded (uniform in a ball: no frame's error exceeds the size, as a measured maximum such as
// the dissertation's "about 3 in" bounds it).
struct ReportedPoseErrorOptions {
  PoseNoise noise = PoseNoise::kGaussian;
  double position_m = 0.0;         // the per-frame position noise: σ per axis, or the ball's radius
  double rotation_deg = 0.0;       // the per-frame rotation noise: σ per axis, or the largest angle
  double bias_position_m = 0.0;    // size of the constant position offset
  double bias_rotation_deg = 0.0;  // size of the constant rotation offset
  void Visit(core::FieldVisitor& v);
};

struct ZigzagOptions {   // the dissertation's stop-and-shoot scan of one canopy patch (ch. 8)
  int tree = 1;          // the canopy scanned
  double width_m = 0.8;  // patch size on the plane the camera moves in
  double height_m = 0.6;
  double center_height_m = 0.0;  // 0: the crown's middle height
  double standoff_m = 0.38;      // camera to the canopy's outer surface (15 in)
  int shots = 75;
  double stop_s = 3.0;        // standing still at each shot; the frame is taken mid-stop
  double max_step_in = 10.0;  // longest move between shots; longer moves get extra shots
  double joint_speed_rad_s = 0.6;
  void Visit(core::FieldVisitor& v);
};

struct ArmOptions {
  double base_x_m = 0.0, base_y_m = -3.0, base_yaw_deg = 90.0;  // the trailer on the ground
  double base_z_m = 0.5;                                        // the arm's mounting plate above the ground (the trailer's deck)
  // 0: the base stands at (base_x_m, base_y_m). Otherwise the trailer parks on the line from the
  // scanned tree through that point, this far (horizontally) short of the patch's centre, as an
  // operator parks at the arm's working distance from a canopy whose size they see.
  double reach_m = 0.0;
  MountOptions camera_mount;  // flange_from_camera; zero: on the flange, looking along it
  ZigzagOptions path;
  ReportedPoseErrorOptions reported_pose_error;
  void Visit(core::FieldVisitor& v);
};

struct VibrationOptions {
  double amplitude_m = 0.0;  // vertical, sinusoidal
  double frequency_hz = 2.0;
  double roll_amplitude_deg = 0.0;  // sway
  double yaw_amplitude_deg = 0.0;
  double sway_frequency_hz = 0.5;
  void Visit(core::FieldVisitor& v);
};

struct VehicleOptions {
  VehiclePath path = VehiclePath::kAlley;
  int first_alley = 0;          // alley k runs between rows k − 1 and k (0: south of row 0)
  int alleys = 1;               // serpentine: how many alleys it drives
  int alley_step = 2;           // serpentine: 2 every second alley (the dissertation's), 1 every alley
  double speed_mps = 0.4;       // below 1 mile/h, as in the dissertation's field runs
  double start_margin_m = 3.0;  // beyond the row's ends
  double wheelbase_m = 1.6;
  double lookahead_m = 1.5;  // pure pursuit
  double axle_height_m = 0.5;
  double duration_s = 0.0;  // 0: until the path ends
  bool camera = true;       // the camera too (false: the LADAR and the GPS alone)
  VibrationOptions vibration;
  MountOptions ladar_mount{0.0, 0.0, 0.3, 0.0, 0.0, 0.0};    // on the rear axle (ch. 9)
  MountOptions camera_mount{0.0, 0.0, 0.8, 0.0, 0.0, 90.0};  // yaw 90: facing the left row
  ReportedPoseErrorOptions reported_pose_error;
  void Visit(core::FieldVisitor& v);
};

struct PlatformOptions {
  PlatformType type = PlatformType::kNone;
  ArmOptions arm;
  VehicleOptions vehicle;
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

}  // namespace grove::sim
