#include "algos/volumetry/gis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace grove::algos {

std::string PointsGeoJson(const std::vector<GisPoint>& points, const core::LocalFrame& frame) {
  std::string out = "{\n  \"type\": \"FeatureCollection\",\n  \"features\": [";
  char text[128];
  for (size_t i = 0; i < points.size(); ++i) {
    const core::Geodetic g = frame.ToGeodetic(Eigen::Vector3d(points[i].enu.x(), points[i].enu.y(), 0.0));
    std::snprintf(text, sizeof(text), "%s\n    {\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", \"coordinates\": [%.9f, %.9f]}, ",
                  i ? "," : "", g.lon_deg, g.lat_deg);
    out += text;
    out += "\"properties\": {";
    for (size_t k = 0; k < points[i].values.size(); ++k) {
      const double v = points[i].values[k].second;
      std::snprintf(text, sizeof(text), "%s\"%s\": %.6g", k ? ", " : "", points[i].values[k].first.c_str(),
                    std::isfinite(v) ? v : 0.0);
      out += text;
    }
    out += "}}";
  }
  return out + "\n  ]\n}\n";
}

IdwRaster MakeIdwRaster(const std::vector<Eigen::Vector2d>& at, const std::vector<double>& values,
                        const core::LocalFrame& frame, double cell_m, double margin_m, double power,
                        double max_distance_m) {
  IdwRaster r;
  if (at.empty()) {
    r.image = core::Image::Make(1, 1, 1);
    return r;
  }
  Eigen::Vector2d lo = at[0], hi = at[0];
  for (const Eigen::Vector2d& p : at) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  lo.array() -= margin_m, hi.array() += margin_m;
  // The raster is square in degrees: the cell's size in degrees at the grove's latitude.
  const core::Geodetic g0 = frame.ToGeodetic(Eigen::Vector3d(lo.x(), lo.y(), 0.0));
  const core::Geodetic gx = frame.ToGeodetic(Eigen::Vector3d(lo.x() + 1.0, lo.y(), 0.0));
  const core::Geodetic gy = frame.ToGeodetic(Eigen::Vector3d(lo.x(), lo.y() + 1.0, 0.0));
  const double dlon = (gx.lon_deg - g0.lon_deg) * cell_m, dlat = (gy.lat_deg - g0.lat_deg) * cell_m;
  const int w = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m)));
  const int h = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m)));
  r.image = core::Image::Make(w, h, 1);
  r.min_value = *std::min_element(values.begin(), values.end());
  r.max_value = *std::max_element(values.begin(), values.end());
  const double span = r.max_value > r.min_value ? r.max_value - r.min_value : 1.0;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const Eigen::Vector2d c(lo.x() + (i + 0.5) * cell_m, hi.y() - (j + 0.5) * cell_m);  // row 0 north
      double sum = 0.0, weights = 0.0;
      for (size_t k = 0; k < at.size(); ++k) {
        const double d = (c - at[k]).norm();
        if (d > max_distance_m) continue;
        const double wk = 1.0 / std::pow(std::max(d, 1e-6), power);
        sum += wk * values[k], weights += wk;
      }
      if (weights > 0) {
        *r.image.Pixel8(i, j) = static_cast<std::uint8_t>(1 + std::lround(254.0 * (sum / weights - r.min_value) / span));
      }
    }
  }
  const core::Geodetic top_left = frame.ToGeodetic(Eigen::Vector3d(lo.x() + 0.5 * cell_m, hi.y() - 0.5 * cell_m, 0.0));
  char text[256];
  std::snprintf(text, sizeof(text), "%.12f\n0.0\n0.0\n%.12f\n%.12f\n%.12f\n", dlon, -dlat, top_left.lon_deg,
                top_left.lat_deg);
  r.world_file = text;
  return r;
}

}  // namespace grove::algos
