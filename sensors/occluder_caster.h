// Rays against the grove's swaying occluders, each posed at the ray's own time: the ray is
// taken into the occluder's rest frame and traced there (rigid motion keeps the range). Each
// occluder is a few hundred facets, so it is scanned whole (the Plücker caster, unpruned).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "scenes/grove.h"
#include "sensors/plucker_caster.h"
#include "sensors/ray_geometry.h"

namespace grove::sensors {

class OccluderCaster {
 public:
  // `grove` must outlive the caster.
  explicit OccluderCaster(const scenes::Grove& grove);
  ~OccluderCaster();
  bool empty() const { return bodies_.empty(); }

  // Replaces hits[i] where rays[i] meets an occluder (at times_s[i]) nearer than hits[i] does.
  void Trace(std::span<const Ray> rays, std::span<const double> times_s, std::span<RayHit> hits) const;

 private:
  struct Body {
    const scenes::OccluderTruth* truth = nullptr;
    double reach_m = 0.0;  // every point of it lies within this of its pivot, in any pose
    RayGeometry geometry;
    std::unique_ptr<PluckerCaster> caster;  // a hundred facets: no Embree device each
  };
  std::vector<Body> bodies_;
};

}  // namespace grove::sensors
