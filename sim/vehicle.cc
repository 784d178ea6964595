#include "core/pose.h"
#include "sim/vehicle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grove::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSpacing_m = 0.05;

void AppendLine(std::vector<Eigen::Vector2d>* path, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSpacing_m)));
  for (int i = path->empty() ? 0 : 1; i <= n; ++i) path->push_back(a + (b - a) * (i / double(n)));
}

// A half circle from `from` about `center`, turning left (+1) or right (−1).
void AppendTurn(std::vector<Eigen::Vector2d>* path, const Eigen::Vector2d& center, const Eigen::Vector2d& from, int side) {
  const double r = (from - center).norm();
  const double a0 = std::atan2(from.y() - center.y(), from.x() - center.x());
  const int n = std::max(4, static_cast<int>(std::ceil(kPi * r / kSpacing_m)));
  for (int i = 1; i <= n; ++i) {
    const double a = a0 + side * kPi * i / n;
    path->push_back(center + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
}

}  // namespace

std::vector<Eigen::Vector2d> PlanVehiclePath(const VehicleOptions& o, const scenes::GroveOptions& g) {
  const double x0 = -o.start_margin_m - g.canopy.radius_m.max;
  const double x1 = (g.trees_per_row - 1) * g.tree_spacing_m + o.start_margin_m + g.canopy.radius_m.max;
  const auto alley_y = [&](int k) { return (k - 0.5) * g.row_spacing_m; };
  std::vector<Eigen::Vector2d> path;
  const int alleys = o.path == VehiclePath::kAlley ? 1 : o.alleys;
  for (int i = 0; i < alleys; ++i) {
    const double y = alley_y(o.first_alley + o.alley_step * i);
    const bool eastward = i % 2 == 0;
    const Eigen::Vector2d a(eastward ? x0 : x1, y), b(eastward ? x1 : x0, y);
    AppendLine(&path, a, b);
    if (i + 1 < alleys) {  // a U-turn alley_step alleys over, around the row end
      const Eigen::Vector2d center(b.x(), y + 0.5 * o.alley_step * g.row_spacing_m);
      AppendTurn(&path, center, b, eastward ? +1 : -1);
    }
  }
  return path;
}

PoseTrack DriveVehicle(const VehicleOptions& o, const std::vector<Eigen::Vector2d>& path, double step_s) {
  PoseTrack track;
  if (path.size() < 2) return track;
  const double deg = core::kRadiansPerDegree;
  Eigen::Vector2d p = path.front();
  double heading = std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x());
  size_t nearest = 0;
  const double limit = o.duration_s > 0 ? o.duration_s : 1e9;
  for (long k = 0;; ++k) {
    const double t = k * step_s;
    // Vibration and sway on top of the planar pose.
    const double w = 2.0 * kPi * o.vibration.frequency_hz * t, s = 2.0 * kPi * o.vibration.sway_frequency_hz * t;
    const double z = o.axle_height_m + o.vibration.amplitude_m * std::sin(w);
    const double roll = o.vibration.roll_amplitude_deg * deg * std::sin(s);
    const double yaw = heading + o.vibration.yaw_amplitude_deg * deg * std::sin(s + 0.5);
    track.Add(t, core::Rigid3d::FromRollPitchYaw(roll, 0.0, yaw, Eigen::Vector3d(p.x(), p.y(), z)));
    if (t >= limit) break;
    // Pure pursuit: steer towards the path point one lookahead ahead of the nearest.
    while (nearest + 1 < path.size() && (path[nearest + 1] - p).norm() <= (path[nearest] - p).norm()) ++nearest;
    if (nearest + 1 >= path.size() && (path.back() - p).norm() < o.speed_mps * step_s) break;
    size_t goal = nearest;
    while (goal + 1 < path.size() && (path[goal] - p).norm() < o.lookahead_m) ++goal;
    const Eigen::Vector2d to = path[goal] - p;
    const double alpha = std::atan2(to.y(), to.x()) - heading;
    const double steer = std::atan2(2.0 * o.wheelbase_m * std::sin(alpha), std::max(to.norm(), 1e-6));
    // Bicycle kinematics about the rear axle.
    p += o.speed_mps * step_s * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    heading += o.speed_mps * step_s * std::tan(std::clamp(steer, -0.7, 0.7)) / o.wheelbase_m;
  }
  return track;
}

}  // namespace grove::sim
