#include "sensors/ray_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/plucker.h"

namespace grove::sensors {

RayGeometry RayGeometry::FromGrove(const scenes::Grove& grove) {
  RayGeometry g;
  for (const scenes::Part& part : grove.parts) {
    if (part.id_class == core::IdClass::kFruit) continue;  // traced as exact spheres below
    if (part.occluder != 0) continue;                      // they move: OccluderCaster
    RaySurface s;
    s.mesh = &part.mesh;
    if (part.material == scenes::Material::kLeaf) s.alpha_texture = &grove.leaf_atlas;
    g.surfaces.push_back(s);
  }
  for (const scenes::FruitTruth& f : grove.fruits) g.spheres.push_back({f.center, f.radius_m, f.id});
  return g;
}

bool RayGeometry::Opaque(size_t surface, std::uint32_t triangle, double u, double v) const {
  const RaySurface& s = surfaces[surface];
  if (s.alpha_texture == nullptr || s.mesh->uvs.empty()) return true;
  const auto& t = s.mesh->triangles[triangle];
  const Eigen::Vector2d uv = (1.0 - u - v) * s.mesh->uvs[t[0]].cast<double>() + u * s.mesh->uvs[t[1]].cast<double>() +
                             v * s.mesh->uvs[t[2]].cast<double>();
  const core::Image& img = *s.alpha_texture;
  // Nearest texel, clamped at the edges (the atlas's sampler clamps too).
  const int x = std::clamp(static_cast<int>(std::floor(uv.x() * img.width)), 0, img.width - 1);
  const int y = std::clamp(static_cast<int>(std::floor(uv.y() * img.height)), 0, img.height - 1);
  return img.data[(static_cast<size_t>(y) * img.width + x) * img.channels + 3] >= 128;
}

size_t RayGeometry::TriangleCount() const {
  size_t n = 0;
  for (const RaySurface& s : surfaces) n += s.mesh->TriangleCount();
  return n;
}

double RangeToTriangle(const Ray& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double denom = n.dot(ray.direction);
  if (denom == 0.0) return std::numeric_limits<double>::infinity();
  return n.dot(a - ray.origin) / denom;
}

double RangeToSphere(const Ray& ray, const RaySphere& sphere) {
  // the nearest point of the beam's line to the centre, then back along the beam.
  const core::Line line{ray.direction, ray.origin.cross(ray.direction)};
  const Eigen::Vector3d nearest = core::ClosestPointOnLine(sphere.center, line);
  const double d2 = (nearest - sphere.center).squaredNorm();
  const double r2 = sphere.radius_m * sphere.radius_m;
  if (d2 > r2) return std::numeric_limits<double>::infinity();
  const double along = (nearest - ray.origin).dot(ray.direction);
  const double half = std::sqrt(r2 - d2);
  if (along - half > 0.0) return along - half;
  if (along + half > 0.0) return along + half;  // the origin is inside the sphere
  return std::numeric_limits<double>::infinity();
}

}  // namespace grove::sensors
