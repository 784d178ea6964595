#include "sensors/gps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/pose.h"
#include "core/geoid.h"
#include "core/rng.h"

namespace grove::sensors {
void GpsOptions::ApplyPreset() {
  struct Values {
    double h, v, bias, tau, mp_p, mp_jump, latency;
    int sats;
    double hdop;
    int quality;
  };
  Values x{};
  if (preset == GpsPreset::kRtk) {
    x = {0.01, 0.02, 0.005, 60.0, 0.0, 0.0, 0.0, 14, 0.6, 4};
  } else if (preset == GpsPreset::kDgps) {
    x = {0.25, 0.5, 0.3, 120.0, 0.005, 1.0, 0.05, 10, 0.9, 2};
  } else if (preset == GpsPreset::kStandalone) {
    x = {1.5, 3.0, 2.0, 300.0, 0.02, 5.0, 0.1, 8, 1.5, 1};
  } else {
    return;
  }
  horizontal_sigma_m = x.h;
  vertical_sigma_m = x.v;
  bias_sigma_m = x.bias;
  bias_correlation_s = x.tau;
  multipath_probability = x.mp_p;
  multipath_jump_m = x.mp_jump;
  latency_s = x.latency;
  satellites = x.sats;
  hdop = x.hdop;
  fix_quality = x.quality;
}

void GpsOptions::Visit(core::FieldVisitor& v) {
  v.Choice("preset", preset);
  if (v.Reading()) ApplyPreset();
  v.Real("rate_hz", rate_hz, 0.01, 100.0);
  v.Real("horizontal_sigma_m", horizontal_sigma_m, 0.0, 100.0);
  v.Real("vertical_sigma_m", vertical_sigma_m, 0.0, 100.0);
  v.Real("bias_sigma_m", bias_sigma_m, 0.0, 100.0);
  v.Real("bias_correlation_s", bias_correlation_s, 0.1, 1e6);
  v.Real("multipath_probability", multipath_probability, 0.0, 1.0);
  v.Real("multipath_jump_m", multipath_jump_m, 0.0, 1000.0);
  v.Real("latency_s", latency_s, 0.0, 10.0);
  v.Integer("satellites", satellites, 0, 99);
  v.Real("hdop", hdop, 0.1, 99.0);
  v.Integer("fix_quality", fix_quality, 1, 8);
  v.Real("utc_start_unix_s", utc_start_unix_s, 0.0, 4102444800.0);
}

void GpsOptions::Validate() const {
  core::ValidateOptions(*this, "sensors.gps");
}

std::vector<GpsSample> SimulateGps(const GpsOptions& o, const core::LocalFrame& frame, const PositionAtTime& antenna_enu,
                                   double t0_s, double t1_s, std::uint64_t seed) {
  o.Validate();
  core::Rng rng = core::Rng::Stream(seed, "sensors.gps");
  const double dt = 1.0 / o.rate_hz;
  const double phi = std::exp(-dt / o.bias_correlation_s);
  const double drive = o.bias_sigma_m * std::sqrt(1.0 - phi * phi);
  Eigen::Vector3d bias = o.bias_sigma_m * core::NormalVector3(rng);
  std::vector<GpsSample> out;
  for (long k = 0;; ++k) {
    const double t = t0_s + k * dt;
    if (t > t1_s + 1e-9) break;
    if (k > 0) bias = phi * bias + drive * core::NormalVector3(rng);
    const Eigen::Vector3d white =
        core::NormalVector3(rng).cwiseProduct(Eigen::Vector3d(o.horizontal_sigma_m, o.horizontal_sigma_m, o.vertical_sigma_m));
    const bool jump = rng.Bernoulli(o.multipath_probability);
    const Eigen::Vector2d jump_2d = o.multipath_jump_m * core::NormalVector2(rng);
    const Eigen::Vector3d multipath(jump_2d.x(), jump_2d.y(), 0.0);
    GpsSample s;
    s.t_s = t;
    s.true_enu = antenna_enu(t);
    const double t_seen = t - o.latency_s;
    s.reported_enu = antenna_enu(t_seen) + bias + white + (jump ? multipath : Eigen::Vector3d::Zero());
    // Velocity over ground from the antenna's motion around t_seen, inside the path's span: before
    // its start the antenna stands where it starts, and a central difference there halves the speed.
    const double h = 0.05;
    const double a = std::clamp(t_seen - h, t0_s, std::max(t0_s, t1_s - 2.0 * h)), b = a + 2.0 * h;
    const Eigen::Vector3d velocity = (antenna_enu(b) - antenna_enu(a)) / (b - a);
    s.fix.unix_time_s = o.utc_start_unix_s + t;
    s.fix.has_date = true;
    s.fix.position = frame.ToGeodetic(s.reported_enu);
    s.fix.geoid_separation_m = core::Egm96Separation(s.fix.position.lat_deg, s.fix.position.lon_deg);
    s.fix.quality = o.fix_quality;
    s.fix.satellites = o.satellites;
    s.fix.hdop = o.hdop;
    s.fix.speed_mps = velocity.head<2>().norm();
    double course = core::Degrees(std::atan2(velocity.x(), velocity.y()));  // from north, clockwise
    if (course < 0) course += 360.0;
    s.fix.course_deg = s.fix.speed_mps > 1e-6 ? course : 0.0;
    out.push_back(s);
  }
  return out;
}

}  // namespace grove::sensors
