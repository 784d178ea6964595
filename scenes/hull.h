// Convex hulls and Delaunay triangulations (Qhull).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace grove::scenes {

// nullopt when the points span no volume (fewer than 4, coplanar).
std::optional<double> ConvexHullVolume(const std::vector<Eigen::Vector3d>& points);

// The Delaunay triangulation of 2D points, each triangle counter-clockwise, indices into
// `points`. Empty when the points span no area.
std::vector<std::array<std::uint32_t, 3>> DelaunayTriangles(const std::vector<Eigen::Vector2d>& points);

}  // namespace grove::scenes
