#include "sensors/ladar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/pose.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "core/recording.h"
#include "core/tum.h"

namespace grove::sensors {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = core::kRadiansPerDegree;
constexpr size_t kBeamsPerTask = 512;

}  // namespace

void LadarNoiseOptions::Visit(core::FieldVisitor& v) {
  v.Real("range_sigma_m", range_sigma_m, 0.0, 5.0);
  v.Real("range_sigma_per_m", range_sigma_per_m, 0.0, 0.1);
  v.Real("incidence_sigma_m", incidence_sigma_m, 0.0, 1.0);
  v.Real("dropout_probability", dropout_probability, 0.0, 1.0);
  v.Real("calibration_scale", calibration_scale, 0.5, 2.0);
  v.Real("calibration_offset_m", calibration_offset_m, -5.0, 5.0);
}

void LadarOptions::Visit(core::FieldVisitor& v) {
  v.Choice("pattern", pattern);
  v.Real("fov_deg", fov_deg, 1.0, 360.0);
  v.Real("start_angle_deg", start_angle_deg, -360.0, 360.0);
  v.Integer("beams", beams, 1, 100000);
  v.Integer("channels", channels, 1, 256);
  v.RealInterval("vertical_fov_deg", vertical_fov_deg, -90.0, 90.0);
  v.Integer("azimuth_steps", azimuth_steps, 1, 100000);
  v.Real("rate_hz", rate_hz, 0.1, 100.0);
  v.Real("max_range_m", max_range_m, 0.5, 1000.0);
  v.Integer("threads", threads, 0, 256);
  v.Section("noise", [&](core::FieldVisitor& s) { noise.Visit(s); });
}

void LadarOptions::Validate() const {
  core::ValidateOptions(*this, "sensors.ladar");
}

BeamPattern MakeBeamPattern(const LadarOptions& o) {
  BeamPattern p;
  const double period = 1.0 / o.rate_hz;
  if (o.pattern == ScanPattern::kLine2d) {
    const double step = o.beams > 1 ? o.fov_deg * kDegToRad / (o.beams - 1) : 0.0;
    for (int i = 0; i < o.beams; ++i) {
      const double offset = i * step;
      const double angle = o.start_angle_deg * kDegToRad + offset;
      p.directions.emplace_back(0.0, std::cos(angle), std::sin(angle));
      p.time_offsets_s.push_back(offset / (2.0 * kPi) * period);  // the mirror turns once a scan
      p.angles_rad.push_back(angle);
      p.elevations_rad.push_back(0.0);
    }
    return p;
  }
  const double lo = o.vertical_fov_deg.min * kDegToRad, hi = o.vertical_fov_deg.max * kDegToRad;
  for (int k = 0; k < o.azimuth_steps; ++k) {
    const double azimuth = 2.0 * kPi * k / o.azimuth_steps;
    for (int c = 0; c < o.channels; ++c) {
      const double elevation = o.channels > 1 ? lo + (hi - lo) * c / (o.channels - 1) : 0.5 * (lo + hi);
      p.directions.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                std::sin(elevation));
      p.time_offsets_s.push_back(period * k / o.azimuth_steps);
      p.angles_rad.push_back(azimuth);
      p.elevations_rad.push_back(elevation);
    }
  }
  return p;
}

double NoisyRange(const LadarOptions& o, bool hit, double clean_range_m, double cos_incidence, core::Rng& rng) {
  if (!hit || rng.Uniform() < o.noise.dropout_probability) return o.max_range_m;
  const double z = rng.Normal();
  const LadarNoiseOptions& n = o.noise;
  const double sigma =
      n.range_sigma_m + n.range_sigma_per_m * clean_range_m + n.incidence_sigma_m * (1.0 / std::max(cos_incidence, 0.05) - 1.0);
  const double reported = n.calibration_scale * (clean_range_m + sigma * z) + n.calibration_offset_m;
  return std::clamp(reported, 0.0, o.max_range_m);
}

void SimulateLadar(const LadarOptions& o, const EmbreeCaster& caster, std::uint64_t seed,
                   const core::PoseAtTime& world_from_ladar, double t0_s, int scans,
                   const std::function<void(std::span<const BeamRecord>)>& sink, const OccluderCaster* occluders,
                   int first_scan) {
  o.Validate();
  const BeamPattern pattern = MakeBeamPattern(o);
  const size_t per_scan = pattern.directions.size();
  const int threads = core::ResolveThreads(o.threads);
  const std::uint64_t stream_key = core::Rng::StreamKey(seed, "sensors.ladar");
  std::vector<BeamRecord> block;
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  std::vector<double> times;
  const int scans_per_block = static_cast<int>(std::max<size_t>(1, kBeamsPerBlock / per_scan));
  for (int first = std::max(0, first_scan); first < scans; first += scans_per_block) {
    const int count = std::min(scans_per_block, scans - first);
    const size_t n = per_scan * count;
    block.resize(n);  // every record is written in full below
    rays.resize(n);
    hits.resize(n);
    times.resize(n);
    core::ParallelFor(n, kBeamsPerTask, threads, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) {
        const int scan = first + static_cast<int>(i / per_scan);
        const size_t beam = i % per_scan;
        const double t = t0_s + scan / o.rate_hz + pattern.time_offsets_s[beam];
        const core::Rigid3d pose = world_from_ladar(t);
        rays[i] = Ray{pose.translation, pose.rotation * pattern.directions[beam], o.max_range_m};
        BeamRecord& r = block[i];
        r.t_s = times[i] = t;
        r.scan = scan;
        r.beam = static_cast<int>(beam);
        r.angle_rad = pattern.angles_rad[beam];
        r.elevation_rad = pattern.elevations_rad[beam];
        r.ray = rays[i];
      }
      caster.Trace(std::span<const Ray>(rays.data() + begin, end - begin), std::span<RayHit>(hits.data() + begin, end - begin));
      if (occluders && !occluders->empty()) {
        occluders->Trace(std::span<const Ray>(rays.data() + begin, end - begin),
                         std::span<const double>(times.data() + begin, end - begin),
                         std::span<RayHit>(hits.data() + begin, end - begin));
      }
      for (size_t i = begin; i < end; ++i) {
        BeamRecord& r = block[i];
        const RayHit& h = hits[i];
        core::Rng rng = core::Rng::Stream(stream_key, static_cast<std::uint64_t>(r.scan) * per_scan + r.beam);
        r.id = h.id;
        r.clean_range_m = h.hit() ? h.range_m : o.max_range_m;
        const double cos_incidence = h.hit() ? std::abs(h.normal.dot(r.ray.direction)) : 1.0;
        r.range_m = NoisyRange(o, h.hit(), h.range_m, cos_incidence, rng);
      }
    });
    for (int s = 0; s < count; ++s) sink(std::span<const BeamRecord>(block.data() + s * per_scan, per_scan));
  }
}

namespace {
constexpr const char* kPosesComment = "world_from_ladar at the start of each scan";
}  // namespace

LadarRecorder::LadarRecorder(const LadarOptions& options, const std::filesystem::path& stream_to)
    : scans_(options.pattern != ScanPattern::kLine2d) {
  if (stream_to.empty()) return;
  scans_.Stream(stream_to);
  clean_.Stream(stream_to);
}

void LadarRecorder::Add(std::span<const BeamRecord> scan, const core::Rigid3d& world_from_ladar_at_start) {
  if (scan.empty()) return;
  for (const BeamRecord& r : scan) {
    scans_.Add({r.t_s, r.scan, r.beam, r.angle_rad, r.elevation_rad, r.range_m});
    clean_.Add({r.t_s, r.scan, r.beam, r.clean_range_m, r.id, r.ray.origin, r.ray.direction});
  }
  poses_.push_back({scan.front().t_s, world_from_ladar_at_start});
}

void LadarRecorder::Write(const std::filesystem::path& run_dir) {
  scans_.Write(run_dir);
  clean_.Write(run_dir);
  core::WritePoses(run_dir, core::files::kTrueLadarPoses, kPosesComment, poses_);
}

}  // namespace grove::sensors
