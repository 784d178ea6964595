// Canopy envelopes: the closed surface a crown's leaves grow under, and its exact volume.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "scenes/mesh.h"

namespace grove::scenes {

// The crown's shadow straight down on the ground.
struct Footprint {
  double area_m2 = 0.0;
  double radius_m = 0.0;  // farthest horizontal reach from the crown's axis
};

class Crown {
 public:
  virtual ~Crown() = default;
  // A closed, outward-facing triangulation; `level` (0…7) sets its resolution.
  virtual Mesh Surface(int level) const = 0;
  // The part of the surface that foliage grows under (all of it, or a height field's top).
  virtual Mesh FoliageSurface(int level) const { return Surface(level); }
  // The enclosed volume by quadrature of the shape function at `order` nodes per axis, m³.
  virtual double VolumeByQuadrature(int order) const = 0;
  // The highest point of the envelope, m.
  virtual double TopZ() const = 0;
  virtual Footprint GroundFootprint() const = 0;

  // VolumeByQuadrature refined until two orders agree to 1e-7, m³.
  double Volume() const;
  // Volume of the envelope's convex hull, m³: hulls of surface samples at two resolutions
  // (levels 4 and 5), Richardson-extrapolated for their O(h²) shortfall; within ~1e-5 of the
  // limit (a level-6 sample alone falls ~2e-4 short).
  double HullVolume() const;
};

// The crown of a tree: an ellipsoid of horizontal radius R and vertical semi-axis c whose unit
// radius in each direction u is r̂(u) = max(0.25, 1 + Σ_k a_k exp(−θ_k(u)² / 2w_k²)), θ_k being
// the angle between u and bump k's direction. Star-shaped about its centre.
class GaussianCrown final : public Crown {
 public:
  struct Bump {
    Eigen::Vector3d direction;  // unit
    double amplitude = 0.0;     // relative to the radius
    double width_rad = 0.5;
  };
  // Scales and places the shape so that its lowest point is at `bottom_z` and its top at
  // `top_z`, centred over `base_xy`.
  GaussianCrown(const Eigen::Vector2d& base_xy, double radius, double bottom_z, double top_z, std::vector<Bump> bumps);

  double UnitRadius(const Eigen::Vector3d& u) const;
  Eigen::Vector3d SurfacePoint(const Eigen::Vector3d& u) const;
  const Eigen::Vector3d& center() const { return center_; }
  const Eigen::Vector3d& semi_axes() const { return semi_axes_; }

  Mesh Surface(int level) const override;
  double VolumeByQuadrature(int order) const override;
  double TopZ() const override { return top_z_; }
  // The outline's radius is maximised per azimuth over 1024 azimuths (area within ~1e-5).
  Footprint GroundFootprint() const override;

 private:
  // The max (sign +1) or min (sign −1) of r̂(u)·u_z over the sphere.
  double ExtremeHeight(double sign) const;

  std::vector<Bump> bumps_;
  Eigen::Vector3d center_;
  Eigen::Vector3d semi_axes_;
  double top_z_ = 0.0;
};

// The dissertation's original virtual canopy: a mixed-Gaussian height field over a disc of
// radius R, z(p) = bottom + s·max(0, g(p)), g = exp(−|p|²/2(R/2)²) + Σ_k a_k exp(−|p−c_k|²/2w_k²),
// s chosen so the highest point is at `top_z`; closed by a rim wall and a flat base.
class HeightFieldCrown final : public Crown {
 public:
  struct Bump {
    Eigen::Vector2d offset;  // from the disc centre, m
    double amplitude = 0.0;  // relative to the central Gaussian
    double width_m = 0.5;
  };
  HeightFieldCrown(const Eigen::Vector2d& base_xy, double radius, double bottom_z, double top_z, std::vector<Bump> bumps);

  // Height above the base at offset p from the centre (|p| ≤ R), m.
  double HeightAt(const Eigen::Vector2d& p) const;

  Mesh Surface(int level) const override;
  Mesh FoliageSurface(int level) const override;
  double VolumeByQuadrature(int order) const override;
  double TopZ() const override { return bottom_z_ + scale_; }
  Footprint GroundFootprint() const override;  // the disc

 private:
  double Shape(const Eigen::Vector2d& p) const;  // g(p) clamped at 0
  Mesh Build(int level, bool with_base) const;

  Eigen::Vector2d base_xy_;
  double radius_;
  double bottom_z_;
  double scale_ = 1.0;  // s / max g, so HeightAt's maximum is top_z − bottom_z
  std::vector<Bump> bumps_;
};

// Gauss–Legendre nodes and weights on [-1, 1].
void GaussLegendre(int n, std::vector<double>* nodes, std::vector<double>* weights);

}  // namespace grove::scenes
