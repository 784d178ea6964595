#include "core/geodesy.h"

#include <GeographicLib/LocalCartesian.hpp>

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

}  // namespace grove::core
