// Canopies from the above-ground cloud: grouped automatically (Euclidean clustering: returns
// closer than a radius are one canopy) or by a planting map (each return to the nearest planted
// tree within reach), then measured: volume by the dissertation's sum of 3D Delaunay tetrahedra
// (eq A-19; over the whole tetrahedralisation that is the convex hull), by the convex hull
// itself (Qhull), and by an alpha shape carved from the outside (the tetrahedra whose circumsphere
// is wider than α removed where they open onto the outside: concave, its cavities filled), and
// height as the top return above the ground.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "algos/volumetry/point_cloud.h"

namespace grove::algos {

struct ClusterOptions {
  double radius_m = 0.35;  // returns closer than this join one canopy
  int min_points = 30;     // smaller groups are not canopies of their own
  // A smaller group's returns within this of a canopy's return join the nearest canopy (the
  // sparse extreme returns that define a hull); farther ones are clutter. 0: all dropped.
  double attach_m = 1.0;
};

// Each group lists indices into `points`, the largest first (ties by the smallest index), each
// in increasing order.
std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3d>& points, const ClusterOptions& options);

// Each point to the nearest of `trees` (x, y) within max_distance_m; groups by tree (empty where
// a tree got no return).
std::vector<std::vector<int>> AssignToTrees(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector2d>& trees,
                                            double max_distance_m);

struct CanopyMeasure {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int points = 0;
  double delaunay_m3 = 0.0;              // Σ |tetrahedron| over the Delaunay tetrahedralisation
  double convex_hull_m3 = 0.0;           // Qhull's hull volume
  double alpha_shape_m3 = 0.0;           // Σ over the tetrahedra left when those wider than alpha_m (circum-
                                         // radius) are carved from the outside in
  double height_m = 0.0;                 // the highest return above the ground
  double length_m = 0.0, width_m = 0.0;  // horizontal spread (5–95 %) along and across its long axis
  bool ok = false;                       // false: fewer than 4 points or no volume
};

CanopyMeasure MeasureCanopy(const std::vector<Eigen::Vector3d>& points, const GroundPlane& ground, double alpha_m);

}  // namespace grove::algos
