// The grove's local ENU frame (x east, y north, z up) about its origin, and WGS84 (GeographicLib).
#pragma once

#include <Eigen/Core>
#include <memory>

namespace grove::core {

struct Geodetic {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // height above the WGS84 ellipsoid
};

class LocalFrame {
 public:
  explicit LocalFrame(const Geodetic& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame& other);
  LocalFrame& operator=(const LocalFrame& other);

  Geodetic ToGeodetic(const Eigen::Vector3d& p_in_enu) const;
  Eigen::Vector3d ToEnu(const Geodetic& g) const;
  const Geodetic& origin() const { return origin_; }

 private:
  struct Impl;
  Geodetic origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::core
