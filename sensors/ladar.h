// LADAR: a 2D line scanner (the dissertation's 180°, 180 beams, 5 Hz, 81 m) or a multi-channel
// spinning 3D scanner. Each beam has its own timestamp and is cast from the sensor's pose at
// that instant; noise, dropout and a linear range calibration error are applied per beam from
// its own random stream, so output does not depend on the thread count.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/pose.h"
#include "core/recording.h"
#include "core/rng.h"
#include "sensors/embree_caster.h"
#include "sensors/occluder_caster.h"

namespace grove::sensors {

enum class ScanPattern { kLine2d, kSpinning3d };
constexpr std::array<std::string_view, 2> ChoiceNames(ScanPattern) {
  return {"line_2d", "spinning_3d"};
}

struct LadarNoiseOptions {
  double range_sigma_m = 0.01;       // constant part of the range σ
  double range_sigma_per_m = 0.0;    // grows with range: σ += this · range
  double incidence_sigma_m = 0.0;    // grows at grazing incidence: σ += this · (1/cos α − 1)
  double dropout_probability = 0.0;  // a beam that returns nothing
  double calibration_scale = 1.0;    // reported = scale · measured + offset (ch. 9's linear calibration)
  double calibration_offset_m = 0.0;
  void Visit(core::FieldVisitor& v);
};

// Ladar frame: x forward (the direction of travel), y left (along the rear axle), z up.
// line_2d scans the y–z plane counter-clockwise from +y; spinning_3d turns about z from +x.
struct LadarOptions {
  ScanPattern pattern = ScanPattern::kLine2d;
  double fov_deg = 180.0;                        // line_2d: the scanned field
  double start_angle_deg = 0.0;                  // line_2d: the first beam, from +y towards +z
  int beams = 180;                               // line_2d: beams spread evenly over the field, both ends included
  int channels = 16;                             // spinning_3d
  core::Interval vertical_fov_deg{-15.0, 15.0};  // spinning_3d: lowest and highest channel
  int azimuth_steps = 1800;                      // spinning_3d: firings per revolution
  double rate_hz = 5.0;                          // scans (revolutions) per second
  double max_range_m = 81.0;                     // no return reads as this
  int threads = 0;                               // 0: all cores
  LadarNoiseOptions noise;
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)

  int BeamsPerScan() const { return pattern == ScanPattern::kLine2d ? beams : channels * azimuth_steps; }
};

// One scan's beams in the ladar frame, with their time after the scan's start.
struct BeamPattern {
  std::vector<Eigen::Vector3d> directions;
  std::vector<double> time_offsets_s;
  std::vector<double> angles_rad;      // line_2d: scan angle; spinning_3d: azimuth
  std::vector<double> elevations_rad;  // spinning_3d only (0 for line_2d)
};
BeamPattern MakeBeamPattern(const LadarOptions& options);

// One beam as measured and as it truly was.
struct BeamRecord {
  double t_s = 0.0;
  int scan = 0;
  int beam = 0;
  double angle_rad = 0.0;
  double elevation_rad = 0.0;
  double range_m = 0.0;        // reported: noisy, calibrated; max_range_m when nothing returned
  double clean_range_m = 0.0;  // true range to the surface hit; max_range_m when nothing there
  std::uint32_t id = 0;        // what the beam hit (0: nothing within range)
  Ray ray;                     // the beam's true world ray
};

// The reported range of one beam (`hit` false: nothing within range), drawing from the beam's
// own stream: a uniform for the dropout, then a normal for the noise of a return.
double NoisyRange(const LadarOptions& options, bool hit, double clean_range_m, double cos_incidence, core::Rng& rng);

// Beams SimulateLadar traces together before they go to the sink (a whole scan when it has more).
inline constexpr size_t kBeamsPerBlock = 1 << 16;

// Simulates scans k = first_scan … scans − 1, starting at t0 + k / rate_hz, with the true pose
// world_from_ladar(t); `sink` receives each scan's beams in order. Each beam draws from its own
// stream (scan k, beam b), so a range of scans is the same as in the whole. `occluders`
// (optional) adds the swaying ones, each beam meeting them where they are at its own time.
void SimulateLadar(const LadarOptions& options, const EmbreeCaster& caster, std::uint64_t seed,
                   const core::PoseAtTime& world_from_ladar, double t0_s, int scans,
                   const std::function<void(std::span<const BeamRecord>)>& sink, const OccluderCaster* occluders = nullptr,
                   int first_scan = 0);

// Collects the Recording's files of a simulated LADAR (core/recording.h): ladar/scans.csv,
// truth/ladar_clean.csv and truth/ladar_poses.tum (world_from_ladar at each scan's start).
// With a `run_dir`, the two CSVs are written as the scans come (core::RowText::Stream), and
// Write() completes them there.
class LadarRecorder {
 public:
  explicit LadarRecorder(const LadarOptions& options, const std::filesystem::path& stream_to = {});
  void Add(std::span<const BeamRecord> scan, const core::Rigid3d& world_from_ladar_at_start);
  void Write(const std::filesystem::path& run_dir);

 private:
  core::LadarScansWriter scans_;
  core::CleanBeamsWriter clean_;
  std::vector<core::StampedPose> poses_;
};

}  // namespace grove::sensors
