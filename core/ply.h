// PLY as Open3D, PCL, CloudCompare and MeshLab read it: a triangle mesh (ASCII 1.0), or a point
// cloud with extra per-point properties (binary little-endian 1.0, fixed types).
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

// A point cloud as binary little-endian PLY: x y z as float (float32: steps under 8 µm within
// 100 m of the local frame's origin), then each property with the type it is declared with, the
// same in every run whatever its values. Throws std::invalid_argument for a value its type cannot
// hold exactly (a fraction or −1 in a uint, a value past the type's range) or a property whose
// count differs from the points'.
enum class PlyType { kInt32, kUint32, kFloat32, kFloat64 };  // PLY's int, uint, float, double
struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat64;
  std::vector<double> values;
};
void WritePlyPoints(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points,
                    const std::vector<PlyProperty>& properties);

}  // namespace grove::core
