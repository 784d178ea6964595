// PLY (ASCII 1.0) as Open3D, PCL, CloudCompare and MeshLab read it: a triangle mesh, or a point
// cloud with extra per-point properties.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace grove::core {

// Written atomically; coordinates with 9 significant digits.
void WritePlyMesh(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<std::array<int, 3>>& triangles);

}  // namespace grove::core
