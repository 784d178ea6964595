// Ray casting with Embree 3 over a RayGeometry: ray streams, leaves alpha-tested in an
// intersection filter, each hit's range recomputed in double precision from the hit primitive.
#pragma once

#include <memory>
#include <span>

#include "sensors/ray_geometry.h"

namespace grove::sensors {

class EmbreeCaster {
 public:
  // `geometry` must outlive the caster. Throws core::RuntimeError when Embree fails.
  explicit EmbreeCaster(const RayGeometry& geometry);
  ~EmbreeCaster();
  EmbreeCaster(const EmbreeCaster&) = delete;
  EmbreeCaster& operator=(const EmbreeCaster&) = delete;

  // hits[i] for rays[i]; safe to call from several threads at once.
  void Trace(std::span<const Ray> rays, std::span<RayHit> hits) const;
  // The same rays through Embree alone, without our bookkeeping; returns how many hit.
  // For measuring the raw stream rate.
  size_t TraceRaw(std::span<const Ray> rays) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::sensors
