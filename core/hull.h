// Convex hulls and Delaunay triangulations in 2D and 3D (Qhull), shared by the grove's truth
// (scenes) and the volumetry (algos).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace grove::core {

// nullopt when the points span no volume (fewer than 4, coplanar).
std::optional<double> ConvexHullVolume(const std::vector<Eigen::Vector3d>& points);

// The Delaunay triangulation of 2D points, each triangle counter-clockwise, indices into
// `points`. Empty when the points span no area.
std::vector<std::array<std::uint32_t, 3>> DelaunayTriangles(const std::vector<Eigen::Vector2d>& points);

// The Delaunay tetrahedralisation of 3D points, each tetrahedron positively oriented, indices
// into `points`. Empty when the points span no volume.
std::vector<std::array<std::uint32_t, 4>> DelaunayTetrahedra(const std::vector<Eigen::Vector3d>& points);

}  // namespace grove::core
