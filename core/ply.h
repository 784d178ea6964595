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

// A point cloud with extra per-point properties (each a name and one value per point), written as
// doubles, or as ints when every value is integral.
struct PlyProperty {
  std::string name;
  std::vector<double> values;
};
void WritePlyPoints(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points,
                    const std::vector<PlyProperty>& properties);

}  // namespace grove::core
