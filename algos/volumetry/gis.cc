#include "algos/volumetry/gis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/hull.h"

namespace grove::algos {
namespace {

// Each cell's centre in the frame (x east, y north), row-major from the north.
std::vector<Eigen::Vector2d> CellCentres(const UtmGrid& g, const core::LocalFrame& frame) {
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(static_cast<size_t>(g.width) * static_cast<size_t>(g.height));
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const core::Utm utm{g.zone, g.north, g.west_m + (i + 0.5) * g.cell_m, g.north_m - (j + 0.5) * g.cell_m};
      centres.push_back(frame.ToEnu(core::FromUtm(utm, frame.origin().alt_m)).head<2>());
    }
  }
  return centres;
}

}  // namespace

std::pair<int, bool> UtmZoneOf(const core::LocalFrame& frame) {
  const core::Geodetic& o = frame.origin();
  const int zone = std::clamp(static_cast<int>(std::floor((o.lon_deg + 180.0) / 6.0)) + 1, 1, 60);
  return {zone, o.lat_deg >= 0.0};
}

UtmGrid GridAround(const std::vector<Eigen::Vector2d>& points, const core::LocalFrame& frame, double cell_m, double margin_m) {
  UtmGrid g;
  std::tie(g.zone, g.north) = UtmZoneOf(frame);
  g.cell_m = cell_m;
  double west = std::numeric_limits<double>::infinity(), east = -west, south = west, north = -west;
  // No point (no canopy was found): an empty layer about the frame's origin.
  const std::vector<Eigen::Vector2d> around = points.empty() ? std::vector<Eigen::Vector2d>{Eigen::Vector2d::Zero()} : points;
  for (const Eigen::Vector2d& p : around) {
    const core::Utm u = core::ToUtm(frame.ToGeodetic(Eigen::Vector3d(p.x(), p.y(), 0.0)), g.zone, g.north);
    west = std::min(west, u.easting_m), east = std::max(east, u.easting_m);
    south = std::min(south, u.northing_m), north = std::max(north, u.northing_m);
  }
  // Corners on whole multiples of the cell, so that runs of one grove share their grid.
  g.west_m = std::floor((west - margin_m) / cell_m) * cell_m;
  g.north_m = std::ceil((north + margin_m) / cell_m) * cell_m;
  g.width = std::max(1, static_cast<int>(std::ceil((east + margin_m - g.west_m) / cell_m)));
  g.height = std::max(1, static_cast<int>(std::ceil((g.north_m - (south - margin_m)) / cell_m)));
  g.values.assign(static_cast<size_t>(g.width) * static_cast<size_t>(g.height), std::numeric_limits<float>::quiet_NaN());
  return g;
}

UtmGrid CanopyVolumeGrid(const std::vector<std::vector<Eigen::Vector3d>>& canopies, const core::LocalFrame& frame, double cell_m,
                         double margin_m) {
  std::vector<Eigen::Vector2d> footprint;
  for (const auto& c : canopies) {
    for (const Eigen::Vector3d& p : c) footprint.push_back(p.head<2>());
  }
  UtmGrid g = GridAround(footprint, frame, cell_m, margin_m);
  const std::vector<Eigen::Vector2d> centres = CellCentres(g, frame);
  const double area = cell_m * cell_m;
  for (const auto& c : canopies) {
    const std::vector<Eigen::Vector4d> planes = core::ConvexHullPlanes(c);
    for (size_t k = 0; k < centres.size(); ++k) {
      const auto extent = core::VerticalExtent(planes, centres[k].x(), centres[k].y());
      if (!extent) continue;
      float& v = g.values[k];
      v = (std::isnan(v) ? 0.0f : v) + static_cast<float>((extent->second - extent->first) * area);
    }
  }
  return g;
}

UtmGrid IdwGrid(const std::vector<Eigen::Vector2d>& at, const std::vector<double>& values, const core::LocalFrame& frame,
                double cell_m, double margin_m, double power, double max_distance_m) {
  UtmGrid g = GridAround(at, frame, cell_m, margin_m);
  const std::vector<Eigen::Vector2d> centres = CellCentres(g, frame);
  for (size_t k = 0; k < centres.size(); ++k) {
    double sum = 0.0, weights = 0.0;
    for (size_t i = 0; i < at.size(); ++i) {
      const double d = (centres[k] - at[i]).norm();
      if (d > max_distance_m) continue;
      const double w = 1.0 / std::pow(std::max(d, 1e-6), power);
      sum += w * values[i], weights += w;
    }
    if (weights > 0) g.values[k] = static_cast<float>(sum / weights);
  }
  return g;
}

}  // namespace grove::algos
