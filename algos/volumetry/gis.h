// The canopies as GIS rasters on a UTM grid (square cells in metres; the zone of the frame's
// origin): the canopy volume each cell holds (m³ per cell) and the inverse-distance-weighted
// variability map of the canopies' volumes (Fig 9-17). app/gis_layers writes them as GeoTIFF.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geodesy.h"

namespace grove::algos {

struct UtmGrid {
  int zone = 31;
  bool north = true;
  double west_m = 0.0, north_m = 0.0;  // the upper-left corner (easting, northing)
  double cell_m = 1.0;
  int width = 0, height = 0;
  std::vector<float> values;  // row-major from the north, west to east; NaN: no data
};

// The UTM zone and hemisphere of the frame's origin.
std::pair<int, bool> UtmZoneOf(const core::LocalFrame& frame);

// A grid of `cell_m` cells covering `points` (x east, y north in the frame, m) and `margin_m`
// around them, every value NaN; with no point, around the frame's origin.
UtmGrid GridAround(const std::vector<Eigen::Vector2d>& points, const core::LocalFrame& frame, double cell_m, double margin_m);

// m³ per cell: over each cell, the vertical extent of each canopy's convex hull above the cell's
// centre times the cell's area, summed over the canopies (midpoint rule: the cells sum to the
// hulls' volumes as the cells shrink); NaN where no canopy lies above.
UtmGrid CanopyVolumeGrid(const std::vector<std::vector<Eigen::Vector3d>>& canopies, const core::LocalFrame& frame, double cell_m,
                         double margin_m = 1.0);

// value(p) = Σ wᵢ vᵢ / Σ wᵢ with wᵢ = 1 / dᵢ^power over the points within max_distance_m of the
// cell's centre (NaN where none is).
UtmGrid IdwGrid(const std::vector<Eigen::Vector2d>& at, const std::vector<double>& values, const core::LocalFrame& frame,
                double cell_m, double margin_m = 3.0, double power = 2.0, double max_distance_m = 6.0);

}  // namespace grove::algos
