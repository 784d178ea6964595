// Triangle meshes as the renderer, the ray caster and the glTF file share them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace grove::scenes {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;               // world frame, m
  std::vector<Eigen::Vector3f> normals;                 // unit, per vertex
  std::vector<Eigen::Vector2f> uvs;                     // texture coordinates; empty for untextured meshes
  std::vector<std::uint32_t> ids;                       // per vertex, DESIGN.md's 32-bit id
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside

  size_t VertexCount() const { return positions.size(); }
  size_t TriangleCount() const { return triangles.size(); }
  // Appends `other` (same attributes present), offsetting its indices.
  void Append(const Mesh& other);
  // Frees the arrays' growth slack (a mesh built by Append holds up to twice its size).
  void ShrinkToFit();
  // Sets every normal to the area-weighted mean of its faces' normals.
  void ComputeNormals();
  // Volume enclosed by a closed, outward-facing mesh (divergence theorem), m³.
  double EnclosedVolume() const;
};

// A unit icosphere: the icosahedron subdivided `level` times, vertices projected on the sphere.
// Its triangulation is the spherical Delaunay triangulation of its vertices.
Mesh UnitIcosphere(int level);

// The distance along the unit `direction` from `origin` to the nearest triangle in front of it
// (either side facing), or nullopt. A linear scan: for planning, not for sensors.
std::optional<double> FirstHit(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

}  // namespace grove::scenes
