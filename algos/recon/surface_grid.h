// The dissertation's surface approximation (Fig 8-29): reconstructed vertices resampled on a 2D
// grid across the viewing direction, each cell the median depth of its vertices (which evens out
// biased vertices and overrules wrong ones), empty cells filled by inverse-distance weighting of
// the defined cells within a radius, and the grid meshed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/reconstruction.h"

namespace grove::algos {

struct SurfaceGridOptions {
  double cell_m = 0.02;
  int fill_radius_cells = 2;      // 0: no filling
  double extent_quantile = 0.02;  // the grid spans these quantiles of the vertices (outliers left out)
  int max_cells = 1000000;        // the cell grows until the grid fits
};

// `view_direction`: the cameras' mean optical axis (the grid's w). Returns nu = nv = 0 for fewer
// than 3 vertices.
core::SurfaceGrid FitSurfaceGrid(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view_direction,
                                 const SurfaceGridOptions& options);

// Two triangles per 2×2 block of defined cells (one where only three are defined).
std::vector<std::array<int, 3>> GridTriangles(const core::SurfaceGrid& grid, std::vector<Eigen::Vector3d>* vertices);

}  // namespace grove::algos
