// Convex-hull volume of a point set (Qhull).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace grove::scenes {

// nullopt when the points span no volume (fewer than 4, coplanar).
std::optional<double> ConvexHullVolume(const std::vector<Eigen::Vector3d>& points);

}  // namespace grove::scenes
