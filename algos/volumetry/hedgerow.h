// A canopy that forms a wall (a vineyard row, a fruit wall) measured as a hedgerow, the way the
// sprayer-calibration literature does (Llorens et al. 2011; PROTOLIDAR's Height_canopy,
// Width_canopy and TRV): per metre of row, the canopy's height, its width across the row and the
// area of its cross-section, and per row their means and the tree-row volume
// TRV = H · W · 10 000 / row spacing (m³ per hectare).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "algos/volumetry/point_cloud.h"

namespace grove::algos {

struct HedgerowOptions {
  double slice_m = 1.0;                 // along the row
  double band_m = 0.1;                  // in height, for the cross-section
  double row_gap_m = 1.0;               // returns further apart across the rows than this are two rows
  double min_row_share = 0.1;           // a row with fewer returns than this share of the largest row's is
                                        // stray returns (of a far row, through gaps), not a row
  int min_points = 10;                  // a slice with fewer returns holds no canopy
  std::optional<double> row_spacing_m;  // known (the log's or the grove's); else between the rows found
  // The sensor's direction of travel (unit), when known: the rows run along it (the vehicle
  // drives the alleys between them), unless the returns' major axis lies within 10° of it and is
  // kept, the finer estimate of the rows' own direction. A block as wide across its rows as
  // along them, or wider, has its major axis anywhere. Without it, along the major axis.
  std::optional<Eigen::Vector2d> travel;
};

// The axis a path mostly runs along (unit, x ≥ 0): the length-weighted mean of its segments'
// doubled heading angles, so that the two directions of a serpentine's alleys add up and its
// short turns weigh little. nullopt for a path shorter than 1 cm.
std::optional<Eigen::Vector2d> MainTravelAxis(const std::vector<Eigen::Vector3d>& path);

struct HedgerowSlice {
  int row = 0;
  double along_m = 0.0;           // the slice's start along the row, from the row's first return
  double height_m = 0.0;          // the highest return above the ground
  double width_m = 0.0;           // across the row: the 5–95 % spread of the slice's returns
  double cross_section_m2 = 0.0;  // Σ over height bands of each band's extent across × band_m
  int points = 0;
};

struct HedgerowRow {
  double centre_across_m = 0.0;                                  // the row's line, across the rows' direction
  double length_m = 0.0;                                         // from its first to its last return along the row
  double continuity = 0.0;                                       // the share of its slices that hold canopy
  double height_m = 0.0, width_m = 0.0, cross_section_m2 = 0.0;  // means over the slices with canopy
  double volume_m3 = 0.0;                                        // Σ cross-section × slice_m
  std::optional<double> trv_m3_per_ha;                           // none without a row spacing
};

struct Hedgerows {
  Eigen::Vector2d along = Eigen::Vector2d::UnitX();  // the rows' direction (principal axis, x ≥ 0)
  std::optional<double> row_spacing_m;
  std::vector<HedgerowRow> rows;  // by their line across, increasing
  std::vector<HedgerowSlice> slices;
};

// Whether the canopy is a wall: rows found, each with canopy in at least `min_continuity` of its
// metres (4-m-pitch tree rows of 1–1.5-m crowns: 0.81–0.88 in 1-m slices).
bool IsWall(const Hedgerows& h, double min_continuity = 0.9);

// `points`: the canopies' returns in the world.
Hedgerows MeasureHedgerows(const std::vector<Eigen::Vector3d>& points, const GroundPlane& ground, const HedgerowOptions& options);

}  // namespace grove::algos
