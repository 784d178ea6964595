#include "core/pose.h"
#include "sensors/plucker_caster.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grove::sensors {
namespace {

constexpr double kAngleSumTolerance = 1e-7;  // rad, on the 360° of eq 9-2

double AngleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {  // eq 9-2
  return std::acos(std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0));
}

}  // namespace

PluckerCaster::PluckerCaster(const RayGeometry& geometry, double prune_deg, double slab_m)
    : geometry_(geometry), prune_sin_(std::sin(core::Radians(prune_deg))), slab_m_(slab_m) {
  for (std::uint32_t s = 0; s < geometry.surfaces.size(); ++s) {
    const scenes::Mesh& mesh = *geometry.surfaces[s].mesh;
    for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
      const auto& tri = mesh.triangles[t];
      Facet f;
      f.a = mesh.positions[tri[0]].cast<double>();
      f.b = mesh.positions[tri[1]].cast<double>();
      f.c = mesh.positions[tri[2]].cast<double>();
      const std::optional<core::Plane> plane = core::PlaneThroughPoints(f.a, f.b, f.c);
      if (!plane) continue;  // a degenerate facet reflects nothing
      f.plane = *plane;
      f.centroid = (f.a + f.b + f.c) / 3.0;
      f.surface = s;
      f.triangle = t;
      f.id = mesh.ids[tri[0]];
      facets_.push_back(f);
    }
  }
}

void PluckerCaster::Trace(std::span<const Ray> rays, std::span<RayHit> hits, const Eigen::Vector3d& scan_plane_normal) const {
  std::vector<const Facet*> candidates;
  candidates.reserve(facets_.size());
  const bool prune = scan_plane_normal.squaredNorm() > 0 && !rays.empty();
  const Eigen::Vector3d normal = prune ? scan_plane_normal.normalized() : Eigen::Vector3d::Zero();
  for (const Facet& f : facets_) {
    if (prune) {
      const Eigen::Vector3d to = f.centroid - rays[0].origin;
      const double da = (f.a - rays[0].origin).dot(normal), db = (f.b - rays[0].origin).dot(normal),
                   dc = (f.c - rays[0].origin).dot(normal);
      const bool reaches_plane = std::min({da, db, dc}) <= slab_m_ && std::max({da, db, dc}) >= -slab_m_;
      const bool near_plane = std::abs(to.dot(normal)) <= prune_sin_ * to.norm();
      if (!near_plane && !reaches_plane) continue;
    }
    candidates.push_back(&f);
  }
  for (size_t i = 0; i < rays.size(); ++i) {
    const Ray& ray = rays[i];
    const core::Line beam{ray.direction, ray.origin.cross(ray.direction)};
    RayHit best;
    for (const Facet* f : candidates) {
      const std::optional<Eigen::Vector3d> p = core::IntersectLinePlane(beam, f->plane);  // eq 9-1
      if (!p) continue;
      const double range = (*p - ray.origin).dot(ray.direction);
      if (!(range > 0.0) || range > ray.max_range_m || range >= best.range_m) continue;
      const Eigen::Vector3d pa = f->a - *p, pb = f->b - *p, pc = f->c - *p;
      const double sum = AngleBetween(pa, pb) + AngleBetween(pb, pc) + AngleBetween(pc, pa);
      if (std::abs(sum - 2.0 * std::numbers::pi) > kAngleSumTolerance) continue;  // outside the facet
      // Barycentric (u, v) of p for the shared alpha test.
      const Eigen::Vector3d n = (f->b - f->a).cross(f->c - f->a);
      const double u = (*p - f->a).cross(f->c - f->a).dot(n) / n.squaredNorm();
      const double v = (f->b - f->a).cross(*p - f->a).dot(n) / n.squaredNorm();
      if (!geometry_.Opaque(f->surface, f->triangle, u, v)) continue;
      best.range_m = range;
      best.id = f->id;
      best.normal = n.normalized();
      if (best.normal.dot(ray.direction) > 0) best.normal = -best.normal;
    }
    for (const RaySphere& s : geometry_.spheres) {
      const double range = RangeToSphere(ray, s);
      if (range <= ray.max_range_m && range < best.range_m) {
        best.range_m = range;
        best.id = s.id;
        best.normal = (ray.origin + range * ray.direction - s.center) / s.radius_m;
      }
    }
    hits[i] = best;
  }
}

}  // namespace grove::sensors
