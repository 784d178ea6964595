#include "core/ply.h"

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

}  // namespace grove::core
