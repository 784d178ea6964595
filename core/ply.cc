#include "core/ply.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/file_io.h"

namespace grove::core {

void WritePlyMesh(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<std::array<int, 3>>& triangles) {
  std::string text = "ply\nformat ascii 1.0\ncomment Virtual Grove\nelement vertex " + std::to_string(vertices.size()) +
                     "\nproperty double x\nproperty double y\nproperty double z\n" + "element face " +
                     std::to_string(triangles.size()) + "\nproperty list uchar int vertex_indices\n" + "end_header\n";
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

namespace {

const char* PlyName(PlyType t) {
  switch (t) {
    case PlyType::kInt32:
      return "int";
    case PlyType::kUint32:
      return "uint";
    case PlyType::kFloat32:
      return "float";
    case PlyType::kFloat64:
      return "double";
  }
  return "double";
}

template <typename T>
void Append(std::string& out, T v) {  // little-endian, as x86 and ARM hold it
  static_assert(std::endian::native == std::endian::little);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

void AppendAs(std::string& out, const PlyProperty& p, double v) {
  const auto whole = [&](double low, double high) {
    if (!(v == std::floor(v) && v >= low && v <= high)) {
      throw std::invalid_argument("PLY property " + p.name + ": " + std::to_string(v) + " is no " + PlyName(p.type));
    }
  };
  switch (p.type) {
    case PlyType::kInt32:
      whole(-2147483648.0, 2147483647.0), Append(out, static_cast<std::int32_t>(v));
      break;
    case PlyType::kUint32:
      whole(0.0, 4294967295.0), Append(out, static_cast<std::uint32_t>(v));
      break;
    case PlyType::kFloat32:
      Append(out, static_cast<float>(v));
      break;
    case PlyType::kFloat64:
      Append(out, v);
      break;
  }
}

}  // namespace

void WritePlyPoints(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points,
                    const std::vector<PlyProperty>& properties) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment Virtual Grove\nelement vertex " +
                    std::to_string(points.size()) + "\nproperty float x\nproperty float y\nproperty float z\n";
  for (const PlyProperty& p : properties) {
    if (p.values.size() != points.size()) {
      throw std::invalid_argument("PLY property " + p.name + ": " + std::to_string(p.values.size()) + " values for " +
                                  std::to_string(points.size()) + " points");
    }
    out += std::string("property ") + PlyName(p.type) + " " + p.name + "\n";
  }
  out += "end_header\n";
  for (size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) Append(out, static_cast<float>(points[i][k]));
    for (const PlyProperty& p : properties) AppendAs(out, p, p.values[i]);
  }
  WriteFileAtomic(file, out);
}

}  // namespace grove::core
