// The canopies as GIS layers: points with volume and height as GeoJSON (WGS84 lon/lat, RFC 7946;
// GDAL and QGIS read it), and an inverse-distance-weighted variability raster of a canopy value
// (Fig 9-17) as an 8-bit PNG with its world file (.pgw, degrees) for EPSG:4326.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "core/png.h"

namespace grove::algos {

struct GisPoint {
  Eigen::Vector2d enu;                                  // x east, y north (m)
  std::vector<std::pair<std::string, double>> values;  // properties
};

std::string PointsGeoJson(const std::vector<GisPoint>& points, const core::LocalFrame& frame);

struct IdwRaster {
  core::Image image;       // grey: 0 = no data, 1…255 the value from min to max
  double min_value = 0.0, max_value = 0.0;
  std::string world_file;  // .pgw: pixel size and upper-left centre in degrees (EPSG:4326)
};

// GDAL's sidecar (<image>.aux.xml) naming the raster's frame: WGS 84 geographic, EPSG:4326.
inline constexpr const char* kWgs84AuxXml =
    "<PAMDataset>\n  <SRS dataAxisToSRSAxisMapping=\"2,1\">GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\","
    "6378137,298.257223563]],PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433],AUTHORITY[\"EPSG\",\"4326\"]]"
    "</SRS>\n</PAMDataset>\n";

// value(p) = Σ wᵢ vᵢ / Σ wᵢ with wᵢ = 1 / dᵢ^power, over the cells within max_distance_m of a
// point; `margin_m` around the points' extent.
IdwRaster MakeIdwRaster(const std::vector<Eigen::Vector2d>& at, const std::vector<double>& values,
                        const core::LocalFrame& frame, double cell_m, double margin_m = 3.0, double power = 2.0,
                        double max_distance_m = 6.0);

}  // namespace grove::algos
