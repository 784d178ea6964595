#include "core/hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace grove::core {

namespace {

// Runs Qhull on `dim`-dimensional points with `options`; `use` reads the result while it lives.
template <class Use>
bool RunQhull(int dim, std::vector<coordT>& coords, const char* options, const Use& use) {
  FILE* quiet = std::fopen("/dev/null", "w");
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, quiet);
  char flags[64];
  std::snprintf(flags, sizeof(flags), "%s", options);
  const int status = qh_new_qhull(qh, dim, static_cast<int>(coords.size() / dim), coords.data(), False, flags, nullptr, quiet);
  if (status == 0) use(qh);
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  return status == 0;
}

}  // namespace

std::optional<double> ConvexHullVolume(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  std::optional<double> volume;
  RunQhull(3, coords, "qhull FA Qt", [&](qhT* qh) {  // FA: the hull's total area and volume
    if (qh->totvol > 0.0) volume = qh->totvol;
  });
  return volume;
}

std::vector<Eigen::Vector4d> ConvexHullPlanes(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector4d> planes;
  if (points.size() < 4) return planes;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  RunQhull(3, coords, "qhull Qt", [&](qhT* qh) {
    facetT* facet;
    FORALLfacets {
      planes.emplace_back(facet->normal[0], facet->normal[1], facet->normal[2], facet->offset);
    }
  });
  std::sort(planes.begin(), planes.end(), [](const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 4, b.data(), b.data() + 4);
  });  // independent of Qhull's facet order
  return planes;
}

std::optional<std::pair<double, double>> VerticalExtent(const std::vector<Eigen::Vector4d>& planes, double x, double y) {
  if (planes.empty()) return std::nullopt;
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& p : planes) {
    const double rest = p[0] * x + p[1] * y + p[3];  // n_z z + rest ≤ 0
    if (std::abs(p[2]) < 1e-12) {
      if (rest > 0) return std::nullopt;
    } else if (p[2] > 0) {
      high = std::min(high, -rest / p[2]);
    } else {
      low = std::max(low, -rest / p[2]);
    }
  }
  if (!(low < high) || !std::isfinite(low) || !std::isfinite(high)) return std::nullopt;
  return std::make_pair(low, high);
}

std::vector<std::array<std::uint32_t, 3>> DelaunayTriangles(const std::vector<Eigen::Vector2d>& points) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  if (points.size() < 3) return triangles;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 2);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y()});
  const auto n = static_cast<std::uint32_t>(points.size());
  // d: Delaunay; Qt: triangulate cocircular facets; Qbb: scale the lifted coordinate; Qz: add a
  // point at infinity, which keeps cocircular input (rings of samples) well conditioned.
  RunQhull(2, coords, "qhull d Qt Qbb Qz", [&](qhT* qh) {
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      std::array<std::uint32_t, 3> t{};
      int k = 0;
      bool finite = true;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        if (id < 0 || static_cast<std::uint32_t>(id) >= n || k >= 3) {
          finite = false;
          break;
        }
        t[k++] = static_cast<std::uint32_t>(id);
      }
      if (!finite || k != 3) continue;
      const Eigen::Vector2d a = points[t[1]] - points[t[0]], b = points[t[2]] - points[t[0]];
      if (a.x() * b.y() - a.y() * b.x() < 0) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }
  });
  std::sort(triangles.begin(), triangles.end());  // independent of Qhull's facet order
  return triangles;
}

std::vector<std::array<std::uint32_t, 4>> DelaunayTetrahedra(const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;
  if (points.size() < 4) return tetrahedra;
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  const auto n = static_cast<std::uint32_t>(points.size());
  // QJ: joggle the input instead of triangulating degenerate facets (rings, spheres and scan
  // planes of samples are common here and make Qt crawl); the volumes move by ~1e-11.
  RunQhull(3, coords, "qhull d QJ Qbb", [&](qhT* qh) {
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      std::array<std::uint32_t, 4> t{};
      int k = 0;
      bool finite = true;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        if (id < 0 || static_cast<std::uint32_t>(id) >= n || k >= 4) {
          finite = false;
          break;
        }
        t[k++] = static_cast<std::uint32_t>(id);
      }
      if (!finite || k != 4) continue;
      const Eigen::Vector3d& o = points[t[0]];
      const double det = (points[t[1]] - o).cross(points[t[2]] - o).dot(points[t[3]] - o);
      if (det == 0.0) continue;  // flat (Qt's triangulated coplanar facets)
      if (det < 0) std::swap(t[2], t[3]);
      tetrahedra.push_back(t);
    }
  });
  std::sort(tetrahedra.begin(), tetrahedra.end());  // independent of Qhull's facet order
  return tetrahedra;
}

}  // namespace grove::core
