#include "sensors/occluder_caster.h"

#include <algorithm>

namespace grove::sensors {

OccluderCaster::OccluderCaster(const scenes::Grove& grove) {
  bodies_.resize(grove.occluders.size());
  for (size_t k = 0; k < grove.occluders.size(); ++k) bodies_[k].truth = &grove.occluders[k];
  for (const scenes::Part& part : grove.parts) {
    if (part.occluder == 0) continue;
    Body& body = bodies_[static_cast<size_t>(part.occluder - 1)];
    body.geometry.surfaces.push_back({&part.mesh, part.material == scenes::Material::kLeaf ? &grove.leaf_atlas : nullptr});
    for (const Eigen::Vector3f& p : part.mesh.positions) {
      body.reach_m = std::max(body.reach_m, (p.cast<double>() - body.truth->pivot).norm());
    }
  }
  for (Body& body : bodies_) body.caster = std::make_unique<PluckerCaster>(body.geometry);
}

OccluderCaster::~OccluderCaster() = default;

void OccluderCaster::Trace(std::span<const Ray> rays, std::span<const double> times_s, std::span<RayHit> hits) const {
  for (size_t i = 0; i < rays.size(); ++i) {
    const Ray& ray = rays[i];
    for (const Body& body : bodies_) {
      // Skip bodies whose ball the ray misses or that lie beyond the current hit.
      const Eigen::Vector3d to_pivot = body.truth->pivot - ray.origin;
      const double along = to_pivot.dot(ray.direction);
      if ((to_pivot - along * ray.direction).squaredNorm() > body.reach_m * body.reach_m) continue;
      if (along - body.reach_m > std::min(hits[i].range_m, ray.max_range_m)) continue;
      const core::Rigid3d world_from_rest = scenes::OccluderPose(*body.truth, times_s[i]);
      const core::Rigid3d rest_from_world = world_from_rest.Inverse();
      const Ray local{rest_from_world * ray.origin, rest_from_world.rotation * ray.direction, ray.max_range_m};
      RayHit hit;
      body.caster->Trace(std::span<const Ray>(&local, 1), std::span<RayHit>(&hit, 1));
      if (hit.hit() && hit.range_m < hits[i].range_m) {
        hit.normal = world_from_rest.rotation * hit.normal;
        hits[i] = hit;
      }
    }
  }
}

}  // namespace grove::sensors
