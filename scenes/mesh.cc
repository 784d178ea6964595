#include "scenes/mesh.h"

#include <cmath>
#include <map>
#include <mutex>
#include <utility>

namespace grove::scenes {

// Möller–Trumbore on every triangle.
std::optional<double> FirstHit(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  std::optional<double> nearest;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>(), e1 = mesh.positions[t[1]].cast<double>() - a,
                          e2 = mesh.positions[t[2]].cast<double>() - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double dist = e2.dot(q) / det;
    if (dist > 0.0 && (!nearest || dist < *nearest)) nearest = dist;
  }
  return nearest;
}

void Mesh::Append(const Mesh& other) {
  const auto offset = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  ids.insert(ids.end(), other.ids.begin(), other.ids.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void Mesh::ShrinkToFit() {
  positions.shrink_to_fit();
  normals.shrink_to_fit();
  uvs.shrink_to_fit();
  ids.shrink_to_fit();
  triangles.shrink_to_fit();
}

void Mesh::ComputeNormals() {
  std::vector<Eigen::Vector3d> sum(positions.size(), Eigen::Vector3d::Zero());
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = positions[t[0]].cast<double>();
    const Eigen::Vector3d n = (positions[t[1]].cast<double>() - a).cross(positions[t[2]].cast<double>() - a);
    for (std::uint32_t i : t) sum[i] += n;
  }
  normals.resize(positions.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    const double length = sum[i].norm();
    normals[i] = length > 0 ? Eigen::Vector3f((sum[i] / length).cast<float>()) : Eigen::Vector3f::UnitZ();
  }
}

double Mesh::EnclosedVolume() const {
  double volume = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = positions[t[0]].cast<double>();
    const Eigen::Vector3d b = positions[t[1]].cast<double>();
    const Eigen::Vector3d c = positions[t[2]].cast<double>();
    volume += a.dot(b.cross(c));
  }
  return volume / 6.0;
}

namespace {

Mesh BuildIcosphere(int level) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, phi, 0},  {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi},  {0, 1, phi},
                                    {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1},  {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<std::uint32_t, 3>> faces = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
      {3, 9, 4},  {3, 4, 2}, {3, 2, 6}, {3, 6, 8},  {3, 8, 9},   {4, 9, 5}, {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(v.size()));
      if (inserted) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  Mesh mesh;
  mesh.positions.reserve(v.size());
  for (const auto& p : v) mesh.positions.push_back(p.cast<float>());
  mesh.normals = mesh.positions;
  mesh.triangles = std::move(faces);
  return mesh;
}

}  // namespace

Mesh UnitIcosphere(int level) {
  // Built once per level: crowns ask for the same few levels thousands of times.
  static std::mutex mutex;
  static std::map<int, Mesh> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(level);
  if (it == cache.end()) it = cache.emplace(level, BuildIcosphere(level)).first;
  return it->second;
}

}  // namespace grove::scenes
