#include "algos/volumetry/hedgerow.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/pose.h"
#include "core/statistics.h"

namespace grove::algos {

std::optional<Eigen::Vector2d> MainTravelAxis(const std::vector<Eigen::Vector3d>& path) {
  Eigen::Vector2d doubled = Eigen::Vector2d::Zero();  // Σ |d| (cos 2θ, sin 2θ) = Σ (dx² − dy², 2 dx dy) / |d|
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = (path[i] - path[i - 1]).head<2>();
    const double n = d.norm();
    if (n == 0.0) continue;
    doubled += Eigen::Vector2d(d.x() * d.x() - d.y() * d.y(), 2.0 * d.x() * d.y()) / n;
    length += n;
  }
  if (length < 0.01 || doubled.norm() == 0.0) return std::nullopt;
  const double theta = 0.5 * std::atan2(doubled.y(), doubled.x());
  Eigen::Vector2d axis(std::cos(theta), std::sin(theta));
  if (axis.x() < 0 || (axis.x() == 0 && axis.y() < 0)) axis = -axis;
  return axis;
}

Hedgerows MeasureHedgerows(const std::vector<Eigen::Vector3d>& points, const GroundPlane& ground, const HedgerowOptions& o) {
  Hedgerows out;
  if (points.size() < 2) return out;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  out.along = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);  // the major axis
  if (o.travel && std::abs(out.along.dot(*o.travel)) < std::cos(core::Radians(10.0))) out.along = *o.travel;
  if (out.along.x() < 0 || (out.along.x() == 0 && out.along.y() < 0)) out.along = -out.along;
  const Eigen::Vector2d across(-out.along.y(), out.along.x());
  // The rows: the returns sorted across, cut where a gap is wider than row_gap_m.
  std::vector<size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  const auto c = [&](size_t i) { return across.dot(points[i].head<2>()); };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return c(a) < c(b); });
  std::vector<std::vector<size_t>> rows(1);
  for (size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && c(order[k]) - c(order[k - 1]) > o.row_gap_m) rows.emplace_back();
    rows.back().push_back(order[k]);
  }
  size_t largest = 0;
  for (const auto& r : rows) largest = std::max(largest, r.size());
  std::erase_if(rows, [&](const std::vector<size_t>& r) { return static_cast<double>(r.size()) < o.min_row_share * largest; });
  for (size_t r = 0; r < rows.size(); ++r) {
    const std::vector<size_t>& members = rows[r];
    std::vector<double> a, cross;
    for (size_t i : members) a.push_back(out.along.dot(points[i].head<2>())), cross.push_back(c(i));
    const double first = *std::min_element(a.begin(), a.end()), last = *std::max_element(a.begin(), a.end());
    HedgerowRow row;
    row.centre_across_m = core::Median(cross);
    row.length_m = last - first;
    const int n_slices = std::max(1, static_cast<int>(std::ceil(row.length_m / o.slice_m)));
    std::vector<std::vector<size_t>> slice(static_cast<size_t>(n_slices));
    for (size_t k = 0; k < members.size(); ++k) {
      slice[static_cast<size_t>(std::min(n_slices - 1, static_cast<int>((a[k] - first) / o.slice_m)))].push_back(k);
    }
    int with_canopy = 0;
    for (int s = 0; s < n_slices; ++s) {
      const std::vector<size_t>& in = slice[static_cast<size_t>(s)];
      if (static_cast<int>(in.size()) < o.min_points) continue;
      HedgerowSlice hs;
      hs.row = static_cast<int>(r);
      hs.along_m = s * o.slice_m;
      hs.points = static_cast<int>(in.size());
      std::vector<double> across_in;
      std::map<long, std::pair<double, double>> bands;  // band → (least, most across)
      for (size_t k : in) {
        const Eigen::Vector3d& p = points[members[k]];
        const double h = ground.Height(p);
        hs.height_m = std::max(hs.height_m, h);
        across_in.push_back(cross[k]);
        const long b = static_cast<long>(std::floor(h / o.band_m));
        auto [it, added] = bands.try_emplace(b, cross[k], cross[k]);
        if (!added)
          it->second.first = std::min(it->second.first, cross[k]), it->second.second = std::max(it->second.second, cross[k]);
      }
      hs.width_m = core::Quantile(across_in, 0.95) - core::Quantile(across_in, 0.05);
      for (const auto& [b, extent] : bands) hs.cross_section_m2 += (extent.second - extent.first) * o.band_m;
      row.height_m += hs.height_m, row.width_m += hs.width_m, row.cross_section_m2 += hs.cross_section_m2;
      row.volume_m3 += hs.cross_section_m2 * o.slice_m;
      ++with_canopy;
      out.slices.push_back(hs);
    }
    if (with_canopy > 0) row.height_m /= with_canopy, row.width_m /= with_canopy, row.cross_section_m2 /= with_canopy;
    row.continuity = static_cast<double>(with_canopy) / n_slices;
    out.rows.push_back(row);
  }
  out.row_spacing_m = o.row_spacing_m;
  if (!out.row_spacing_m && out.rows.size() >= 2) {
    std::vector<double> gaps;
    for (size_t r = 1; r < out.rows.size(); ++r) gaps.push_back(out.rows[r].centre_across_m - out.rows[r - 1].centre_across_m);
    out.row_spacing_m = core::Median(gaps);
  }
  if (out.row_spacing_m && *out.row_spacing_m > 0) {
    for (HedgerowRow& row : out.rows) row.trv_m3_per_ha = row.height_m * row.width_m * 10000.0 / *out.row_spacing_m;
  }
  return out;
}

bool IsWall(const Hedgerows& h, double min_continuity) {
  return !h.rows.empty() &&
         std::all_of(h.rows.begin(), h.rows.end(), [&](const HedgerowRow& r) { return r.continuity >= min_continuity; });
}

}  // namespace grove::algos
