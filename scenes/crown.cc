#include "scenes/crown.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/hull.h"

namespace grove::scenes {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMinUnitRadius = 0.25;

// Directions for searching a crown's extremes, made once.
const std::vector<Eigen::Vector3d>& SearchDirections() {
  static const std::vector<Eigen::Vector3d> dirs = [] {
    const Mesh sphere = UnitIcosphere(5);
    std::vector<Eigen::Vector3d> d;
    d.reserve(sphere.positions.size());
    for (const auto& p : sphere.positions) d.push_back(p.cast<double>().normalized());
    return d;
  }();
  return dirs;
}

// Hill-climbs f from x0 over a 2-parameter chart x0 + a·e1 + b·e2, halving the step to `tol`.
template <class F, class V>
V Refine(const F& f, V x, const V& e1, const V& e2, double step, double tol, const auto& project) {
  double best = f(x);
  while (step > tol) {
    bool improved = false;
    for (const V& dir : {V(e1), V(-e1), V(e2), V(-e2)}) {
      const V candidate = project(V(x + step * dir));
      const double value = f(candidate);
      if (value > best) {
        best = value;
        x = candidate;
        improved = true;
      }
    }
    if (!improved) step *= 0.5;
  }
  return x;
}

}  // namespace

double Crown::Volume() const {
  double previous = VolumeByQuadrature(16);
  for (int order = 32; order <= 2048; order *= 2) {
    const double v = VolumeByQuadrature(order);
    if (std::abs(v - previous) <= 1e-7 * std::abs(v)) return v;
    previous = v;
  }
  return previous;
}

double Crown::HullVolume() const {
  const auto sampled = [&](int level) {
    const Mesh m = Surface(level);
    std::vector<Eigen::Vector3d> points;
    points.reserve(m.positions.size());
    for (const auto& p : m.positions) points.push_back(p.cast<double>());
    return core::ConvexHullVolume(points).value_or(0.0);
  };
  const double coarse = sampled(4), fine = sampled(5);
  return fine + (fine - coarse) / 3.0;  // halving the spacing quarters the shortfall
}

void GaussLegendre(int n, std::vector<double>* nodes, std::vector<double>* weights) {
  nodes->assign(n, 0.0);
  weights->assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-15) break;
    }
    (*nodes)[i] = -x;
    (*nodes)[n - 1 - i] = x;
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    (*weights)[i] = w;
    (*weights)[n - 1 - i] = w;
  }
}

// --- GaussianCrown ---------------------------------------------------------------------------

GaussianCrown::GaussianCrown(const Eigen::Vector2d& base_xy, double radius, double bottom_z, double top_z,
                             std::vector<Bump> bumps)
    : bumps_(std::move(bumps)) {
  for (Bump& b : bumps_) b.direction.normalize();
  const double z_max = ExtremeHeight(+1.0);
  const double z_min = ExtremeHeight(-1.0);
  const double c = (top_z - bottom_z) / (z_max - z_min);
  semi_axes_ = {radius, radius, c};
  center_ = {base_xy.x(), base_xy.y(), bottom_z - c * z_min};
  top_z_ = center_.z() + c * z_max;
}

double GaussianCrown::UnitRadius(const Eigen::Vector3d& u) const {
  double r = 1.0;
  for (const Bump& b : bumps_) {
    const double angle = std::acos(std::clamp(u.dot(b.direction), -1.0, 1.0));
    r += b.amplitude * std::exp(-angle * angle / (2.0 * b.width_rad * b.width_rad));
  }
  return std::max(kMinUnitRadius, r);
}

Eigen::Vector3d GaussianCrown::SurfacePoint(const Eigen::Vector3d& u) const {
  return center_ + semi_axes_.cwiseProduct(UnitRadius(u) * u);
}

double GaussianCrown::ExtremeHeight(double sign) const {
  const auto height = [&](const Eigen::Vector3d& u) { return sign * UnitRadius(u) * u.z(); };
  const auto& dirs = SearchDirections();
  Eigen::Vector3d best = dirs[0];
  for (const auto& u : dirs) {
    if (height(u) > height(best)) best = u;
  }
  Eigen::Vector3d e1 = best.unitOrthogonal();
  Eigen::Vector3d e2 = best.cross(e1);
  best = Refine(height, best, e1, e2, 0.02, 1e-10, [](const Eigen::Vector3d& u) { return Eigen::Vector3d(u.normalized()); });
  return sign * height(best);
}

Mesh GaussianCrown::Surface(int level) const {
  Mesh mesh = UnitIcosphere(level);
  for (auto& p : mesh.positions) p = SurfacePoint(p.cast<double>().normalized()).cast<float>();
  mesh.ComputeNormals();
  return mesh;
}

Footprint GaussianCrown::GroundFootprint() const {
  // A = diag(R, R, c) keeps azimuths, so the outline's radius at azimuth φ is the largest
  // R·r̂(u)·sin θ over the directions u(θ, φ) of that azimuth.
  constexpr int kAzimuths = 1024, kPolarSteps = 128;
  Footprint f;
  for (int k = 0; k < kAzimuths; ++k) {
    const double phi = 2.0 * kPi * k / kAzimuths;
    const auto reach = [&](double theta) {
      const Eigen::Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      return semi_axes_.x() * UnitRadius(u) * std::sin(theta);
    };
    double best_theta = 0.0, best = 0.0;
    for (int i = 1; i < kPolarSteps; ++i) {
      const double theta = kPi * i / kPolarSteps;
      if (reach(theta) > best) best = reach(theta), best_theta = theta;
    }
    const double step = kPi / kPolarSteps;
    best = reach(Refine(reach, best_theta, 1.0, 1.0, step, 1e-10, [](double t) { return t; }));
    f.area_m2 += 0.5 * best * best * (2.0 * kPi / kAzimuths);
    f.radius_m = std::max(f.radius_m, best);
  }
  return f;
}

double GaussianCrown::VolumeByQuadrature(int order) const {
  // V = (1/3) ∫ r(u)³ dΩ, and r = A·r̂ with A = diag(R, R, c) gives V = det(A)/3 ∫ r̂³ dΩ.
  std::vector<double> z, w;
  GaussLegendre(order, &z, &w);
  const int sectors = 2 * order;
  double integral = 0.0;
  for (int i = 0; i < order; ++i) {
    const double s = std::sqrt(1.0 - z[i] * z[i]);
    double ring = 0.0;
    for (int j = 0; j < sectors; ++j) {
      const double phi = 2.0 * kPi * j / sectors;
      const double r = UnitRadius({s * std::cos(phi), s * std::sin(phi), z[i]});
      ring += r * r * r;
    }
    integral += w[i] * ring * (2.0 * kPi / sectors);
  }
  return semi_axes_.prod() * integral / 3.0;
}

// --- HeightFieldCrown ------------------------------------------------------------------------

HeightFieldCrown::HeightFieldCrown(const Eigen::Vector2d& base_xy, double radius, double bottom_z, double top_z,
                                   std::vector<Bump> bumps)
    : base_xy_(base_xy), radius_(radius), bottom_z_(bottom_z), bumps_(std::move(bumps)) {
  const auto shape = [&](const Eigen::Vector2d& p) { return p.norm() <= radius_ ? Shape(p) : -1.0; };
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  const int n = 64;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Eigen::Vector2d p(radius_ * (2.0 * i / n - 1.0), radius_ * (2.0 * j / n - 1.0));
      if (shape(p) > shape(best)) best = p;
    }
  }
  best = Refine(shape, best, Eigen::Vector2d::UnitX().eval(), Eigen::Vector2d::UnitY().eval(), radius_ / n, 1e-10 * radius_,
                [](const Eigen::Vector2d& p) { return p; });
  scale_ = (top_z - bottom_z) / Shape(best);
}

double HeightFieldCrown::Shape(const Eigen::Vector2d& p) const {
  const double sigma = 0.5 * radius_;
  double g = std::exp(-p.squaredNorm() / (2.0 * sigma * sigma));
  for (const Bump& b : bumps_) {
    g += b.amplitude * std::exp(-(p - b.offset).squaredNorm() / (2.0 * b.width_m * b.width_m));
  }
  return std::max(0.0, g);
}

double HeightFieldCrown::HeightAt(const Eigen::Vector2d& p) const {
  return scale_ * Shape(p);
}

Mesh HeightFieldCrown::Build(int level, bool with_base) const {
  const int rings = std::max(2, 1 << level);
  const int sectors = std::max(8, 4 << level);
  // Odd rings turn by half a sector so that no four samples share a circle.
  auto polar = [&](int ring, int sector) {
    const double r = radius_ * ring / rings;
    const double phi = 2.0 * kPi * (sector + 0.5 * (ring % 2)) / sectors;
    return Eigen::Vector2d(r * std::cos(phi), r * std::sin(phi));
  };
  auto at = [&](const Eigen::Vector2d& p, double z) {
    return Eigen::Vector3f(static_cast<float>(base_xy_.x() + p.x()), static_cast<float>(base_xy_.y() + p.y()),
                           static_cast<float>(z));
  };
  auto index = [&](int ring, int sector) {
    return ring == 0 ? 0u : static_cast<std::uint32_t>(1 + (ring - 1) * sectors + sector % sectors);
  };
  // Top: the height field over footprint samples (a centre and `rings` rings), meshed by the
  // Delaunay triangulation of the samples as in the dissertation's ch. 9.
  Mesh top;
  std::vector<Eigen::Vector2d> footprint = {Eigen::Vector2d::Zero()};
  for (int i = 1; i <= rings; ++i) {
    for (int j = 0; j < sectors; ++j) footprint.push_back(polar(i, j));
  }
  for (const auto& p : footprint) top.positions.push_back(at(p, bottom_z_ + HeightAt(p)));
  top.triangles = core::DelaunayTriangles(footprint);
  top.ComputeNormals();

  // Rim wall from the base up to the top's outer ring.
  Mesh wall;
  for (int j = 0; j < sectors; ++j) {
    wall.positions.push_back(at(polar(rings, j), bottom_z_));
    wall.positions.push_back(top.positions[index(rings, j)]);
  }
  for (int j = 0; j < sectors; ++j) {
    const std::uint32_t b0 = 2 * j, t0 = 2 * j + 1, b1 = 2 * ((j + 1) % sectors), t1 = b1 + 1;
    wall.triangles.push_back({b0, b1, t1});
    wall.triangles.push_back({b0, t1, t0});
  }
  wall.normals.resize(wall.positions.size());
  for (int j = 0; j < sectors; ++j) {
    const Eigen::Vector2d radial = polar(rings, j).normalized();
    wall.normals[2 * j] = wall.normals[2 * j + 1] = Eigen::Vector3f(radial.x(), radial.y(), 0.0f);
  }
  top.Append(wall);

  if (with_base) {
    Mesh base;
    base.positions.push_back(at({0, 0}, bottom_z_));
    for (int j = 0; j < sectors; ++j) base.positions.push_back(at(polar(rings, j), bottom_z_));
    for (int j = 0; j < sectors; ++j) {
      base.triangles.push_back({0, static_cast<std::uint32_t>(1 + (j + 1) % sectors), static_cast<std::uint32_t>(1 + j)});
    }
    base.normals.assign(base.positions.size(), Eigen::Vector3f(0, 0, -1));
    top.Append(base);
  }
  return top;
}

Mesh HeightFieldCrown::Surface(int level) const {
  return Build(level, true);
}

Mesh HeightFieldCrown::FoliageSurface(int level) const {
  return Build(level, false);
}

Footprint HeightFieldCrown::GroundFootprint() const {
  return {kPi * radius_ * radius_, radius_};
}

double HeightFieldCrown::VolumeByQuadrature(int order) const {
  std::vector<double> x, w;
  GaussLegendre(order, &x, &w);
  const int sectors = 2 * order;
  double integral = 0.0;
  for (int i = 0; i < order; ++i) {
    const double r = 0.5 * radius_ * (x[i] + 1.0);
    double ring = 0.0;
    for (int j = 0; j < sectors; ++j) {
      const double phi = 2.0 * kPi * j / sectors;
      ring += HeightAt({r * std::cos(phi), r * std::sin(phi)});
    }
    integral += 0.5 * radius_ * w[i] * r * ring * (2.0 * kPi / sectors);
  }
  return integral;
}

}  // namespace grove::scenes
