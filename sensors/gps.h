// A GPS receiver: fixes at its rate with white noise, a first-order Gauss–Markov bias,
// occasional multipath jumps and latency, written as NMEA 0183 GGA + RMC.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config.h"
#include "core/geodesy.h"
#include "core/nmea.h"

namespace grove::sensors {

// rtk (~2 cm), dgps (~0.5 m), standalone (~3 m) or custom; a preset fills the receiver's fields,
// each of which the scenario may still set.
enum class GpsPreset { kRtk, kDgps, kStandalone, kCustom };
constexpr std::array<std::string_view, 4> ChoiceNames(GpsPreset) {
  return {"rtk", "dgps", "standalone", "custom"};
}

struct GpsOptions {
  GpsPreset preset = GpsPreset::kRtk;
  double rate_hz = 1.0;
  double horizontal_sigma_m = 0.01;  // white noise per axis
  double vertical_sigma_m = 0.02;
  double bias_sigma_m = 0.005;  // Gauss–Markov bias, per axis, steady-state σ
  double bias_correlation_s = 60.0;
  double multipath_probability = 0.0;  // per fix: a horizontal jump of σ multipath_jump_m
  double multipath_jump_m = 0.0;
  double latency_s = 0.0;  // a fix stamped t reports where the antenna was at t − latency
  int satellites = 14;
  double hdop = 0.6;
  int fix_quality = 4;                     // GGA quality: 1 standalone, 2 differential, 4 RTK fixed
  double utc_start_unix_s = 1773583200.0;  // t = 0 of the simulation: 2026-03-15 14:00:00 UTC
  void Visit(core::FieldVisitor& v);       // every field with its range
  void Validate() const;                   // InputError naming each field out of range (core::ValidateOptions)
  void ApplyPreset();                      // sets every field from `preset` (custom leaves them)
};

struct GpsSample {
  double t_s = 0.0;                                        // simulation time of the fix
  Eigen::Vector3d true_enu = Eigen::Vector3d::Zero();      // the antenna at t_s
  Eigen::Vector3d reported_enu = Eigen::Vector3d::Zero();  // what the fix says
  core::GnssFix fix;                                       // as written to NMEA
};

using PositionAtTime = std::function<Eigen::Vector3d(double t_s)>;

// Fixes at t0 + k / rate_hz for t ≤ t1 of the antenna path `antenna_enu`.
std::vector<GpsSample> SimulateGps(const GpsOptions& options, const core::LocalFrame& frame, const PositionAtTime& antenna_enu,
                                   double t0_s, double t1_s, std::uint64_t seed);

}  // namespace grove::sensors
