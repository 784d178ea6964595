#include "eval/cloud_checks.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <unordered_map>

#include "core/pose.h"
#include "core/statistics.h"

namespace grove::eval {
namespace {

constexpr double kCell_m = 0.25;           // the neighbour grid
constexpr double kNeighbourhood_m = 0.25;  // a surface patch: the second half's points this near
constexpr int kMinPatch = 6;
constexpr size_t kMaxCompared = 20000;  // first-half points sampled evenly

struct CellKey {
  long x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  size_t operator()(const CellKey& k) const { return static_cast<size_t>(k.x * 73856093L ^ k.y * 19349663L ^ k.z * 83492791L); }
};

CellKey KeyOf(const Eigen::Vector3d& p) {
  return {static_cast<long>(std::floor(p.x() / kCell_m)), static_cast<long>(std::floor(p.y() / kCell_m)),
          static_cast<long>(std::floor(p.z() / kCell_m))};
}

// The tilt (deg) from the vertical of the line x = a + b z, y = c + e z through `group` by least
// squares; nullopt when the group is not a trunk by the options' measures. The group is first cut
// to the trunk heights by horizontal planes through the ground below its centre: planes parallel
// to a sloping ground would let the trunk's far side reach higher than its near side, and lean it.
std::optional<double> TrunkTilt(const std::vector<Eigen::Vector3d>& group, const Eigen::Vector3d& up, double d_up,
                                const CloudCheckOptions& o) {
  if (group.empty()) return std::nullopt;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : group) centre += p;
  centre /= static_cast<double>(group.size());
  const double ground_z = (d_up - up.x() * centre.x() - up.y() * centre.y()) / up.z();
  std::vector<Eigen::Vector3d> cut;
  for (const Eigen::Vector3d& p : group) {
    const double h = p.z() - ground_z;
    if (h >= o.trunk_low_m && h <= o.trunk_high_m) cut.push_back(p);
  }
  if (static_cast<int>(cut.size()) < o.trunk_min_points) return std::nullopt;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  double lo = cut[0].z(), hi = cut[0].z();
  for (const Eigen::Vector3d& p : cut) m += p, lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  m /= static_cast<double>(cut.size());
  if (hi - lo < o.trunk_min_span_m) return std::nullopt;
  double szz = 0, sxz = 0, syz = 0;
  for (const Eigen::Vector3d& p : cut) {
    if (std::hypot(p.x() - m.x(), p.y() - m.y()) > o.trunk_max_radius_m) return std::nullopt;
    const Eigen::Vector3d q = p - m;
    szz += q.z() * q.z(), sxz += q.x() * q.z(), syz += q.y() * q.z();
  }
  if (!(szz > 1e-9)) return std::nullopt;
  return core::Degrees(std::atan(std::hypot(sxz / szz, syz / szz)));
}

struct Agreement {
  int compared = 0;
  std::optional<double> median_m;  // none when fewer than 50 were compared
};

// How well groups of returns agree where they see the same surfaces: the median distance from a
// return to the least-squares plane of the other group's returns within kNeighbourhood_m (at least
// kMinPatch of them). One way (from group 0 to group 1) or both ways (from every group ≥ 0 to all
// the others); group −1 takes no part. At most kMaxCompared returns, sampled evenly.
Agreement SurfaceAgreement(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& group, bool both_ways) {
  std::unordered_map<CellKey, std::vector<size_t>, CellHash> targets;
  std::vector<size_t> from;
  for (size_t i = 0; i < points.size(); ++i) {
    if (group[i] < 0) continue;
    if (both_ways || group[i] == 0) from.push_back(i);
    if (both_ways || group[i] == 1) targets[KeyOf(points[i])].push_back(i);
  }
  const size_t stride = std::max<size_t>(1, from.size() / kMaxCompared);
  std::vector<double> distances;
  for (size_t k = 0; k < from.size(); k += stride) {
    const Eigen::Vector3d& p = points[from[k]];
    const int own = group[from[k]];
    const CellKey key = KeyOf(p);
    std::vector<Eigen::Vector3d> patch;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = targets.find({key.x + dx, key.y + dy, key.z + dz});
          if (it == targets.end()) continue;
          for (size_t j : it->second) {
            if (group[j] != own && (points[j] - p).norm() <= kNeighbourhood_m) patch.push_back(points[j]);
          }
        }
      }
    }
    if (static_cast<int>(patch.size()) < kMinPatch) continue;
    // The patch's plane (least squares): its normal is the scatter's smallest direction.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& q : patch) mean += q;
    mean /= static_cast<double>(patch.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const auto& q : patch) scatter += (q - mean) * (q - mean).transpose();
    const Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    distances.push_back(std::abs(n.dot(p - mean)));
  }
  Agreement a;
  a.compared = static_cast<int>(distances.size());
  if (distances.size() >= 50) a.median_m = core::Median(distances);
  return a;
}

}  // namespace

std::vector<double> TrunkTilts(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal, double d,
                               const CloudCheckOptions& o) {
  if (!(std::abs(normal.normalized().z()) > 0.5)) return {};  // a ground steeper than 60°: no trunks to stand on it
  const double sign = normal.z() < 0 ? -1.0 : 1.0;            // heights above the ground, whichever way the normal points
  const double scale = 1.0 / normal.norm();
  const Eigen::Vector3d up = sign * scale * normal;
  const double d_up = sign * scale * d;
  // Grouped from a band a little wider than the trunk heights, for TrunkTilt to cut level.
  const double margin = o.trunk_max_radius_m * std::tan(std::acos(up.z())) + 1e-6;
  std::map<std::pair<long, long>, std::vector<Eigen::Vector3d>> cells;  // ordered: the groups come out in one order
  for (const Eigen::Vector3d& p : points) {
    const double h = up.dot(p) - d_up;
    if (!(h >= o.trunk_low_m - margin && h <= o.trunk_high_m + margin)) continue;
    cells[{static_cast<long>(std::floor(p.x() / o.trunk_cell_m)), static_cast<long>(std::floor(p.y() / o.trunk_cell_m))}]
        .push_back(p);
  }
  // Groups of touching cells (8-neighbours), each grown from its first unvisited cell (by x, then y).
  std::vector<double> tilts;
  std::map<std::pair<long, long>, bool> seen;
  for (const auto& [start, unused] : cells) {
    if (seen[start]) continue;
    std::vector<Eigen::Vector3d> group;
    std::vector<std::pair<long, long>> todo = {start};
    seen[start] = true;
    while (!todo.empty()) {
      const auto cell = todo.back();
      todo.pop_back();
      const std::vector<Eigen::Vector3d>& in = cells.at(cell);
      group.insert(group.end(), in.begin(), in.end());
      for (long dx = -1; dx <= 1; ++dx) {
        for (long dy = -1; dy <= 1; ++dy) {
          const std::pair<long, long> next{cell.first + dx, cell.second + dy};
          if (!cells.count(next) || seen[next]) continue;
          seen[next] = true;
          todo.push_back(next);
        }
      }
    }
    if (const auto tilt = TrunkTilt(group, up, d_up, o)) tilts.push_back(*tilt);
  }
  return tilts;
}

std::vector<Pass> SplitPasses(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& xyz, double min_length_m) {
  constexpr double kStep_m = 0.3;  // headings from moves at least this long: steadier than fix to fix
  const double keep = std::cos(core::Radians(60.0));
  std::vector<Pass> passes;
  Pass current;
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();  // the current pass's first; zero: none yet
  double length = 0.0;
  size_t anchor = 0;
  const auto close = [&] {
    if (heading != Eigen::Vector2d::Zero() && length >= min_length_m) passes.push_back(current);
  };
  for (size_t i = 1; i < std::min(t.size(), xyz.size()); ++i) {
    const Eigen::Vector2d move = (xyz[i] - xyz[anchor]).head<2>();
    if (move.norm() < kStep_m) continue;
    const Eigen::Vector2d direction = move.normalized();
    if (heading == Eigen::Vector2d::Zero() || direction.dot(heading) < keep) {  // a pass begins
      close();
      heading = direction, current = {t[anchor], t[i]}, length = 0.0;
    }
    current.t1_s = t[i], length += move.norm(), anchor = i;
  }
  close();
  if (passes.empty() && heading != Eigen::Vector2d::Zero()) passes.push_back({t.front(), t[anchor]});
  return passes;
}

std::optional<double> MedianHeightAbove(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal, double d) {
  const double up = normal.z() < 0.0 ? -1.0 : 1.0, norm = normal.norm();
  std::vector<double> heights;
  for (const Eigen::Vector3d& p : points) heights.push_back(up * (normal.dot(p) - d) / norm);
  return core::TryQuantile(heights, 0.5);
}

CloudChecks CheckCloud(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& times,
                       const Eigen::Vector3d& normal, double d, const CloudCheckOptions& options,
                       const std::vector<Pass>& passes) {
  CloudChecks c;
  const double band = options.ground_band_m;
  double sum2 = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double h = normal.dot(p) - d;
    if (std::abs(h) > band) continue;
    sum2 += h * h;
    ++c.ground_points;
  }
  if (c.ground_points > 0) {
    c.ground_rms_m = std::sqrt(sum2 / c.ground_points);
    c.ground_tilt_deg = core::Degrees(std::acos(std::clamp(std::abs(normal.normalized().z()), 0.0, 1.0)));
  }
  if (options.trunks) {
    const std::vector<double> tilts = TrunkTilts(points, normal, d, options);
    c.trunks = static_cast<int>(tilts.size());
    if (!tilts.empty()) c.trunk_tilt_deg = core::Median(tilts);
  }
  if (points.size() < 2 || times.size() != points.size()) return c;
  // The halves: before and after the median time.
  std::vector<double> sorted = times;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double split = sorted[sorted.size() / 2];
  std::vector<int> half(points.size());
  for (size_t i = 0; i < points.size(); ++i) half[i] = times[i] < split ? 0 : 1;
  const Agreement halves = SurfaceAgreement(points, half, false);
  c.compared_points = halves.compared;
  c.halves_agreement_m = halves.median_m;
  // The passes: each return to the pass its time lies in (none in the turns between them); a pass
  // counts when it holds returns (a survey track may run far beyond the log).
  std::vector<int> pass(points.size(), -1);
  std::vector<int> held(passes.size(), 0);
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t k = 0; k < passes.size(); ++k) {
      if (times[i] >= passes[k].t0_s && times[i] <= passes[k].t1_s) pass[i] = static_cast<int>(k), ++held[k];
    }
  }
  c.passes = static_cast<int>(std::count_if(held.begin(), held.end(), [](int n) { return n > 0; }));
  if (c.passes >= 2) {
    const Agreement between = SurfaceAgreement(points, pass, true);
    c.pass_compared_points = between.compared;
    c.pass_agreement_m = between.median_m;
  }
  return c;
}

}  // namespace grove::eval
