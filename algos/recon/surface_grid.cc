#include "algos/recon/surface_grid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/statistics.h"

namespace grove::algos {
using core::Quantile;

core::SurfaceGrid FitSurfaceGrid(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view_direction,
                                 const SurfaceGridOptions& o) {
  core::SurfaceGrid g;
  std::vector<Eigen::Vector3d> finite;
  for (const Eigen::Vector3d& p : points) {
    if (p.allFinite()) finite.push_back(p);
  }
  if (finite.size() < 3 || view_direction.norm() < 1e-12) return g;
  g.w = view_direction.normalized();
  // u across the view and level where the view allows (v then points down or up the scene).
  const Eigen::Vector3d up = std::abs(g.w.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  g.u = up.cross(g.w).normalized();
  g.v = g.w.cross(g.u);
  std::vector<double> us, vs;
  for (const Eigen::Vector3d& p : finite) us.push_back(p.dot(g.u)), vs.push_back(p.dot(g.v));
  const double u0 = Quantile(us, o.extent_quantile), u1 = Quantile(us, 1.0 - o.extent_quantile);
  const double v0 = Quantile(vs, o.extent_quantile), v1 = Quantile(vs, 1.0 - o.extent_quantile);
  g.cell_m = o.cell_m;
  while ((std::floor((u1 - u0) / g.cell_m) + 1) * (std::floor((v1 - v0) / g.cell_m) + 1) > o.max_cells) g.cell_m *= 2;
  g.nu = static_cast<int>(std::floor((u1 - u0) / g.cell_m)) + 1;
  g.nv = static_cast<int>(std::floor((v1 - v0) / g.cell_m)) + 1;
  g.origin = u0 * g.u + v0 * g.v;
  const size_t cells = static_cast<size_t>(g.nu) * static_cast<size_t>(g.nv);
  std::vector<std::vector<double>> depths(cells);
  for (const Eigen::Vector3d& p : finite) {
    int i = 0, j = 0;
    if (g.CellOf(p, &i, &j)) depths[g.Index(i, j)].push_back((p - g.origin).dot(g.w));
  }
  g.depth.assign(cells, 0.0);
  g.defined.assign(cells, 0);
  g.support.assign(cells, 0);
  for (size_t c = 0; c < cells; ++c) {
    if (depths[c].empty()) continue;
    g.depth[c] = Quantile(depths[c], 0.5);
    g.defined[c] = 1;
    g.support[c] = static_cast<int>(depths[c].size());
  }
  // Fill the gaps from the cells that hold vertices (never from filled ones: order-free).
  const int r = o.fill_radius_cells;
  std::vector<double> filled = g.depth;
  std::vector<char> now = g.defined;
  for (int j = 0; j < g.nv && r > 0; ++j) {
    for (int i = 0; i < g.nu; ++i) {
      if (g.defined[g.Index(i, j)]) continue;
      double sum = 0.0, weights = 0.0;
      for (int dj = -r; dj <= r; ++dj) {
        for (int di = -r; di <= r; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= g.nu || b >= g.nv || !g.defined[g.Index(a, b)]) continue;
          const double weight = 1.0 / (di * di + dj * dj);
          sum += weight * g.depth[g.Index(a, b)], weights += weight;
        }
      }
      if (weights > 0) filled[g.Index(i, j)] = sum / weights, now[g.Index(i, j)] = 1;
    }
  }
  g.depth = std::move(filled);
  g.defined = std::move(now);
  return g;
}

std::vector<std::array<int, 3>> GridTriangles(const core::SurfaceGrid& g, std::vector<Eigen::Vector3d>* vertices) {
  std::map<size_t, int> index;
  const auto vertex = [&](int i, int j) {
    const auto [it, fresh] = index.emplace(g.Index(i, j), static_cast<int>(vertices->size()));
    if (fresh) vertices->push_back(g.Point(i, j));
    return it->second;
  };
  std::vector<std::array<int, 3>> triangles;
  for (int j = 0; j + 1 < g.nv; ++j) {
    for (int i = 0; i + 1 < g.nu; ++i) {
      const bool a = g.defined[g.Index(i, j)], b = g.defined[g.Index(i + 1, j)], c = g.defined[g.Index(i, j + 1)],
                 d = g.defined[g.Index(i + 1, j + 1)];
      if (a && b && c) triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
      if (b && d && c)
        triangles.push_back({vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      else if (!c && a && b && d)
        triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      else if (!b && a && c && d)
        triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  }
  return triangles;
}

}  // namespace grove::algos
