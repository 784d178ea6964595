// What a ray can hit: the grove's triangle surfaces (leaves alpha-tested through their
// texture, so a beam passes where the camera sees a gap) and its fruit as exact spheres.
// Every ray caster (Embree and the dissertation's Plücker reference) traces this same geometry.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/png.h"
#include "scenes/grove.h"
#include "scenes/mesh.h"

namespace grove::sensors {

struct RaySurface {
  const scenes::Mesh* mesh = nullptr;          // borrowed; ids per vertex
  const core::Image* alpha_texture = nullptr;  // RGBA; texels with alpha < 128 let rays through
};

struct RaySphere {
  Eigen::Vector3d center;
  double radius_m = 0.0;
  std::uint32_t id = 0;
};

struct RayGeometry {
  std::vector<RaySurface> surfaces;
  std::vector<RaySphere> spheres;

  // The static grove as the sensors see it: every part but the fruit meshes and the swaying
  // occluders (sensors/occluder_caster.h), and the fruit as spheres.
  static RayGeometry FromGrove(const scenes::Grove& grove);

  // Whether triangle `triangle` of surface `surface` is solid at barycentric (u, v), where the
  // point is (1 − u − v)·v0 + u·v1 + v·v2. The one alpha test all casters share.
  bool Opaque(size_t surface, std::uint32_t triangle, double u, double v) const;
  size_t TriangleCount() const;
};

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
  double max_range_m = std::numeric_limits<double>::infinity();
};

struct RayHit {
  double range_m = std::numeric_limits<double>::infinity();  // along the ray; inf: nothing
  std::uint32_t id = 0;                                      // DESIGN.md's id; 0: nothing
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();          // unit, facing the ray
  bool hit() const { return id != 0; }
};

// The exact range of a ray to a triangle's plane and to a sphere, in double precision.
double RangeToTriangle(const Ray& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
double RangeToSphere(const Ray& ray, const RaySphere& sphere);  // inf when it misses

}  // namespace grove::sensors
