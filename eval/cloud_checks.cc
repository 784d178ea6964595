#include "eval/cloud_checks.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "core/statistics.h"

namespace grove::eval {
namespace {

constexpr double kCell_m = 0.25;        // the neighbour grid
constexpr double kNeighbourhood_m = 0.25;  // a surface patch: the second half's points this near
constexpr int kMinPatch = 6;
constexpr size_t kMaxCompared = 20000;  // first-half points sampled evenly

struct CellKey {
  long x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(k.x * 73856093L ^ k.y * 19349663L ^ k.z * 83492791L);
  }
};

CellKey KeyOf(const Eigen::Vector3d& p) {
  return {static_cast<long>(std::floor(p.x() / kCell_m)), static_cast<long>(std::floor(p.y() / kCell_m)),
          static_cast<long>(std::floor(p.z() / kCell_m))};
}

}  // namespace

CloudChecks CheckCloud(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& times,
                       const Eigen::Vector3d& normal, double d, double band) {
  CloudChecks c;
  double sum2 = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double h = normal.dot(p) - d;
    if (std::abs(h) > band) continue;
    sum2 += h * h;
    ++c.ground_points;
  }
  c.ground_rms_m = c.ground_points ? std::sqrt(sum2 / c.ground_points) : 0.0;
  c.ground_tilt_deg = std::acos(std::clamp(std::abs(normal.normalized().z()), 0.0, 1.0)) * 180.0 / std::numbers::pi;
  if (points.size() < 2 || times.size() != points.size()) return c;
  // The halves: before and after the median time.
  std::vector<double> sorted = times;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double split = sorted[sorted.size() / 2];
  std::unordered_map<CellKey, std::vector<size_t>, CellHash> second;
  std::vector<size_t> first;
  for (size_t i = 0; i < points.size(); ++i) {
    if (times[i] < split) {
      first.push_back(i);
    } else {
      second[KeyOf(points[i])].push_back(i);
    }
  }
  const size_t stride = std::max<size_t>(1, first.size() / kMaxCompared);
  std::vector<double> distances;
  for (size_t k = 0; k < first.size(); k += stride) {
    const Eigen::Vector3d& p = points[first[k]];
    const CellKey key = KeyOf(p);
    std::vector<Eigen::Vector3d> patch;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = second.find({key.x + dx, key.y + dy, key.z + dz});
          if (it == second.end()) continue;
          for (size_t j : it->second) {
            if ((points[j] - p).norm() <= kNeighbourhood_m) patch.push_back(points[j]);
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
  c.compared_points = static_cast<int>(distances.size());
  if (distances.size() >= 50) c.halves_agreement_m = core::Median(distances);
  return c;
}

}  // namespace grove::eval
