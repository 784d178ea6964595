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

// A Universal Transverse Mercator position (WGS84).
struct Utm {
  int zone = 31;      // 1…60
  bool north = true;  // the hemisphere
  double easting_m = 0.0, northing_m = 0.0;
};

// UTM ↔ WGS84 (GeographicLib's UTMUPS, Krüger's series: nanometre-exact). A position outside the
// zone's valid range throws InputError naming the coordinates.
Geodetic FromUtm(const Utm& utm, double alt_m);
Utm ToUtm(const Geodetic& g, int zone, bool north);

}  // namespace grove::core
