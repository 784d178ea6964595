// Convex hulls and Delaunay triangulations in 2D and 3D (Qhull), shared by the grove's truth
// (scenes) and the volumetry (algos).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace grove::core {

// nullopt when the points span no volume (fewer than 4, coplanar).
std::optional<double> ConvexHullVolume(const std::vector<Eigen::Vector3d>& points);

// The hull's facets as planes (n, c): n · p + c ≤ 0 inside, n a unit outward normal. Empty when
// the points span no volume.
std::vector<Eigen::Vector4d> ConvexHullPlanes(const std::vector<Eigen::Vector3d>& points);

// The vertical extent [z_low, z_high] of the convex region ∩ planes above (x, y); none where the
// line misses it.
std::optional<std::pair<double, double>> VerticalExtent(const std::vector<Eigen::Vector4d>& planes, double x, double y);

// The Delaunay triangulation of 2D points, each triangle counter-clockwise, indices into
// `points`. Empty when the points span no area.
std::vector<std::array<std::uint32_t, 3>> DelaunayTriangles(const std::vector<Eigen::Vector2d>& points);

// The Delaunay tetrahedralisation of 3D points, each tetrahedron positively oriented, indices
// into `points`. Empty when the points span no volume.
std::vector<std::array<std::uint32_t, 4>> DelaunayTetrahedra(const std::vector<Eigen::Vector3d>& points);

}  // namespace grove::core
