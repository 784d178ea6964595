#include "core/ply.h"

#include <cmath>
#include <cstdio>

#include "core/file_io.h"

namespace grove::core {

void WritePlyMesh(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<std::array<int, 3>>& triangles) {
  std::string text = "ply\nformat ascii 1.0\ncomment Virtual Grove\nelement vertex " +
                     std::to_string(vertices.size()) + "\nproperty double x\nproperty double y\nproperty double z\n" +
                     "element face " + std::to_string(triangles.size()) + "\nproperty list uchar int vertex_indices\n" +
                     "end_header\n";
  char line[128];
  for (const Eigen::Vector3d& v : vertices) {
    std::snprintf(line, sizeof(line), "%.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    text += line;
  }
  for (const auto& t : triangles) {
    std::snprintf(line, sizeof(line), "3 %d %d %d\n", t[0], t[1], t[2]);
    text += line;
  }
  WriteFileAtomic(file, text);
}

void WritePlyPoints(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points,
                    const std::vector<PlyProperty>& properties) {
  std::vector<bool> integral;
  std::string text = "ply\nformat ascii 1.0\ncomment Virtual Grove\nelement vertex " + std::to_string(points.size()) +
                     "\nproperty double x\nproperty double y\nproperty double z\n";
  for (const PlyProperty& p : properties) {
    bool ints = true;
    for (double v : p.values) ints = ints && v == std::floor(v) && std::abs(v) < 2e9;
    integral.push_back(ints);
    text += std::string("property ") + (ints ? "int " : "double ") + p.name + "\n";
  }
  text += "end_header\n";
  char field[64];
  for (size_t i = 0; i < points.size(); ++i) {
    std::snprintf(field, sizeof(field), "%.9g %.9g %.9g", points[i].x(), points[i].y(), points[i].z());
    text += field;
    for (size_t k = 0; k < properties.size(); ++k) {
      const double v = properties[k].values[i];
      if (integral[k]) std::snprintf(field, sizeof(field), " %d", static_cast<int>(v));
      else std::snprintf(field, sizeof(field), " %.9g", v);
      text += field;
    }
    text += "\n";
  }
  WriteFileAtomic(file, text);
}

}  // namespace grove::core
