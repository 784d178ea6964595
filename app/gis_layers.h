// The volumetry's GIS layers as a GIS user opens them: Float32 GeoTIFFs (GDAL) with their UTM
// frame, NoData and unit, and the canopies as GeoJSON points (RFC 7946, WGS84) with ids to join
// on. Both are written atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "algos/volumetry/gis.h"
#include "core/geodesy.h"

namespace grove::app {

inline constexpr float kGeoTiffNoData = -9999.0f;

// One band, Float32, NaN written as kGeoTiffNoData; `unit` (e.g. "m3") as the band's unit type,
// `description` as its description. Throws std::runtime_error when GDAL refuses.
void WriteGeoTiff(const std::filesystem::path& file, const algos::UtmGrid& grid, const std::string& unit,
                  const std::string& description);

struct CanopyFeature {
  int canopy = 0;
  std::optional<int> row, tree;  // the true tree it holds one to one (none: a real log, or none)
  double x_m = 0.0, y_m = 0.0;   // its centroid in the frame
  double convex_hull_m3 = 0.0, delaunay_m3 = 0.0, alpha_shape_m3 = 0.0;
  double height_m = 0.0, width_m = 0.0;
  std::optional<double> azimuth_coverage, height_coverage;  // of its true tree (none: no truth)
  int points = 0;
};

// A FeatureCollection of Points at the canopies' centroids, each with its ids and measures.
std::string CanopiesGeoJson(const std::vector<CanopyFeature>& canopies, const core::LocalFrame& frame);

}  // namespace grove::app
