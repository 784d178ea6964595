// The dissertation's own LADAR simulation (ch. 9, eqs 9-1 and 9-2), kept as the reference that
// the Embree caster is tested against and measured beside: each facet's plane is cut by the
// beam's Plücker line (9-1); the point counts when the angles it makes with the facet's three
// corners sum to 360° (9-2); the nearest such point is the return. Facets whose centre lies more
// than `prune_deg` (25° in the dissertation) off the scan plane are skipped, unless they reach
// within `slab_m` of it: the dissertation's rule alone drops large facets such as the ground.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/plucker.h"
#include "sensors/ray_geometry.h"

namespace grove::sensors {

class PluckerCaster {
 public:
  explicit PluckerCaster(const RayGeometry& geometry, double prune_deg = 25.0, double slab_m = 0.1);

  // Traces one scan. With a non-zero `scan_plane_normal` the facets off the scan plane through
  // rays[0].origin are pruned first; with zero every facet is a candidate.
  void Trace(std::span<const Ray> rays, std::span<RayHit> hits,
             const Eigen::Vector3d& scan_plane_normal = Eigen::Vector3d::Zero()) const;

 private:
  struct Facet {
    Eigen::Vector3d a, b, c, centroid;
    core::Plane plane;
    std::uint32_t surface, triangle, id;
  };
  const RayGeometry& geometry_;
  double prune_sin_;
  double slab_m_;
  std::vector<Facet> facets_;
};

}  // namespace grove::sensors
