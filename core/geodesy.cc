#include "core/geodesy.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cstdio>

#include "core/config.h"
#include "core/error.h"

namespace grove::core {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian frame;
};

LocalFrame::LocalFrame(const Geodetic& origin)
    : origin_(origin),
      impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.alt_m)})) {}

LocalFrame::~LocalFrame() = default;

LocalFrame::LocalFrame(const LocalFrame& other) : LocalFrame(other.origin_) {}

LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

Geodetic LocalFrame::ToGeodetic(const Eigen::Vector3d& p) const {
  Geodetic g;
  impl_->frame.Reverse(p.x(), p.y(), p.z(), g.lat_deg, g.lon_deg, g.alt_m);
  return g;
}

Eigen::Vector3d LocalFrame::ToEnu(const Geodetic& g) const {
  Eigen::Vector3d p;
  impl_->frame.Forward(g.lat_deg, g.lon_deg, g.alt_m, p.x(), p.y(), p.z());
  return p;
}

Geodetic FromUtm(const Utm& u, double alt_m) {
  Geodetic g;
  g.alt_m = alt_m;
  try {
    GeographicLib::UTMUPS::Reverse(u.zone, u.north, u.easting_m, u.northing_m, g.lat_deg, g.lon_deg);
  } catch (const GeographicLib::GeographicErr& e) {
    const std::string where = "UTM zone " + std::to_string(u.zone) + (u.north ? "N" : "S") + ", E " + FormatReal(u.easting_m) +
                              " m, N " + FormatReal(u.northing_m) + " m: ";
    throw InputError(Problem{"", 0, 0, "", where + e.what()});
  }
  return g;
}

Utm ToUtm(const Geodetic& g, int zone, bool north) {
  Utm u;
  u.zone = zone;
  u.north = north;
  double gamma = 0.0, k = 0.0;
  int z = 0;
  bool n = north;
  try {
    GeographicLib::UTMUPS::Forward(g.lat_deg, g.lon_deg, z, n, u.easting_m, u.northing_m, gamma, k, zone);
  } catch (const GeographicLib::GeographicErr& e) {
    throw InputError(Problem{"", 0, 0, "", std::string("UTM: ") + e.what()});
  }
  if (n != north) {  // the other hemisphere's false northing
    u.northing_m += north ? -10000000.0 : 10000000.0;
  }
  return u;
}

}  // namespace grove::core
