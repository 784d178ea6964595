#include "algos/volumetry/canopies.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "core/hull.h"
#include "core/statistics.h"

namespace grove::algos {
namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The cell of a cubic grid of `size` that holds p.
using Cell = std::tuple<long, long, long>;
Cell CellOf(const Eigen::Vector3d& p, double size) {
  return {static_cast<long>(std::floor(p.x() / size)), static_cast<long>(std::floor(p.y() / size)),
          static_cast<long>(std::floor(p.z() / size))};
}

// The circumradius of a tetrahedron, or infinity when it is flat.
double Circumradius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  Eigen::Matrix3d m;
  m.row(0) = (b - a).transpose(), m.row(1) = (c - a).transpose(), m.row(2) = (d - a).transpose();
  const Eigen::Vector3d rhs(0.5 * (b - a).squaredNorm(), 0.5 * (c - a).squaredNorm(), 0.5 * (d - a).squaredNorm());
  const double det = m.determinant();
  if (std::abs(det) < 1e-18) return std::numeric_limits<double>::infinity();
  return m.inverse().operator*(rhs).norm();
}

}  // namespace

std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3d>& points, const ClusterOptions& o) {
  const double r = o.radius_m, r2 = r * r;
  std::map<Cell, std::vector<int>> cells;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) cells[CellOf(points[i], r)].push_back(i);
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [key, members] : cells) {
    const auto [cx, cy, cz] = key;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dz = -1; dz <= 1; ++dz) {
          const auto other = cells.find({cx + dx, cy + dy, cz + dz});
          if (other == cells.end() || other->first < key) continue;  // each pair of cells once
          for (int i : members) {
            for (int j : other->second) {
              if ((other->first == key && j <= i) || (points[i] - points[j]).squaredNorm() > r2) continue;
              const int a = Find(parent, i), b = Find(parent, j);
              if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
          }
        }
      }
    }
  }
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) groups[Find(parent, i)].push_back(i);
  std::vector<std::vector<int>> out;
  std::vector<int> sparse;
  for (auto& [root, members] : groups) {
    if (static_cast<int>(members.size()) >= o.min_points) {
      out.push_back(std::move(members));
    } else {
      sparse.insert(sparse.end(), members.begin(), members.end());
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  if (o.attach_m > 0 && !out.empty()) {
    // The canopies' returns on a grid of attach_m cells; each sparse return to the canopy of the
    // nearest within attach_m (ties: the earlier canopy, then the earlier return).
    const double a = o.attach_m;
    std::map<Cell, std::vector<std::pair<int, int>>> grid;  // (canopy, point)
    for (int c = 0; c < static_cast<int>(out.size()); ++c) {
      for (int i : out[static_cast<size_t>(c)]) grid[CellOf(points[i], a)].emplace_back(c, i);
    }
    std::vector<std::vector<int>> joined(out.size());
    for (int i : sparse) {
      const auto [cx, cy, cz] = CellOf(points[i], a);
      int best = -1;
      double best_d2 = a * a;
      for (long dx = -1; dx <= 1; ++dx) {
        for (long dy = -1; dy <= 1; ++dy) {
          for (long dz = -1; dz <= 1; ++dz) {
            const auto cell_it = grid.find({cx + dx, cy + dy, cz + dz});
            if (cell_it == grid.end()) continue;
            for (const auto& [c, j] : cell_it->second) {
              const double d2 = (points[i] - points[j]).squaredNorm();
              if (d2 < best_d2 || (d2 == best_d2 && best >= 0 && c < best)) best = c, best_d2 = d2;
            }
          }
        }
      }
      if (best >= 0) joined[static_cast<size_t>(best)].push_back(i);
    }
    for (size_t c = 0; c < out.size(); ++c) {
      out[c].insert(out[c].end(), joined[c].begin(), joined[c].end());
      std::sort(out[c].begin(), out[c].end());
    }
  }
  return out;
}

std::vector<std::vector<int>> AssignToTrees(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector2d>& trees,
                                            double max_distance_m) {
  std::vector<std::vector<int>> out(trees.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    int best = -1;
    double best_d = max_distance_m;
    for (int t = 0; t < static_cast<int>(trees.size()); ++t) {
      const double d = (points[i].head<2>() - trees[t]).norm();
      if (d <= best_d) best = t, best_d = d;
    }
    if (best >= 0) out[best].push_back(i);
  }
  return out;
}

CanopyMeasure MeasureCanopy(const std::vector<Eigen::Vector3d>& points, const GroundPlane& ground, double alpha_m) {
  CanopyMeasure m;
  m.points = static_cast<int>(points.size());
  if (points.size() < 4) return m;
  for (const Eigen::Vector3d& p : points) {
    m.centroid += p;
    m.height_m = std::max(m.height_m, ground.Height(p));
  }
  m.centroid /= static_cast<double>(points.size());
  // The footprint's axes (principal directions of x, y) and the spread along each.
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d d = (p - m.centroid).head<2>();
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(scatter);
  std::vector<double> along, across;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d d = (p - m.centroid).head<2>();
    along.push_back(axes.eigenvectors().col(1).dot(d));
    across.push_back(axes.eigenvectors().col(0).dot(d));
  }
  m.length_m = core::Quantile(along, 0.95) - core::Quantile(along, 0.05);
  m.width_m = core::Quantile(across, 0.95) - core::Quantile(across, 0.05);
  const auto tetrahedra = core::DelaunayTetrahedra(points);
  std::vector<double> volume(tetrahedra.size());
  std::vector<bool> large(tetrahedra.size());
  for (size_t k = 0; k < tetrahedra.size(); ++k) {
    const auto& t = tetrahedra[k];
    const Eigen::Vector3d &a = points[t[0]], &b = points[t[1]], &c = points[t[2]], &d = points[t[3]];
    volume[k] = std::abs((b - a).cross(c - a).dot(d - a)) / 6.0;  // eq A-19
    m.delaunay_m3 += volume[k];
    large[k] = Circumradius(a, b, c, d) > alpha_m;
  }
  // The alpha shape carved from the outside: a large tetrahedron goes when it is open to the
  // outside — on the hull's surface, or through a face of one that went — and stays when small
  // ones enclose it, so the crown's hollow inside (a LADAR sees its shell) is filled.
  std::map<std::array<std::uint32_t, 3>, std::vector<size_t>> faces;
  for (size_t k = 0; k < tetrahedra.size(); ++k) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f{};
      for (int i = 0, j = 0; i < 4; ++i) {
        if (i != skip) f[static_cast<size_t>(j++)] = tetrahedra[k][static_cast<size_t>(i)];
      }
      std::sort(f.begin(), f.end());
      faces[f].push_back(k);
    }
  }
  std::vector<bool> carved(tetrahedra.size(), false);
  std::vector<size_t> open;
  for (const auto& [face, by] : faces) {
    if (by.size() == 1 && large[by[0]] && !carved[by[0]]) carved[by[0]] = true, open.push_back(by[0]);
  }
  std::vector<std::vector<size_t>> neighbours(tetrahedra.size());
  for (const auto& [face, by] : faces) {
    if (by.size() == 2) neighbours[by[0]].push_back(by[1]), neighbours[by[1]].push_back(by[0]);
  }
  while (!open.empty()) {
    const size_t k = open.back();
    open.pop_back();
    for (size_t n : neighbours[k]) {
      if (large[n] && !carved[n]) carved[n] = true, open.push_back(n);
    }
  }
  for (size_t k = 0; k < tetrahedra.size(); ++k) {
    if (!carved[k]) m.alpha_shape_m3 += volume[k];
  }
  m.convex_hull_m3 = core::ConvexHullVolume(points).value_or(0.0);
  m.ok = m.convex_hull_m3 > 0.0;
  return m;
}

}  // namespace grove::algos
