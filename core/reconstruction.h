// What a reconstruction method hands to scoring: vertices tied to the pixel they came from.
// Vocabulary shared by algos/ (which makes them) and eval/ (which scores them against truth).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace grove::core {

// A correspondence between a frame and the next, in delivered (distorted) pixel coordinates.
struct PixelMatch {
  Eigen::Vector2d p1, p2;
};

struct ReconstructedPoint {
  int frame = 0;                                     // the pair's first frame (the second is frame + 1)
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();   // the feature as detected in `frame` (before any
  Eigen::Vector2d pixel2 = Eigen::Vector2d::Zero();  //   experiment noise) and its match in frame + 1
  Eigen::Vector3d world = Eigen::Vector3d::Zero();   // the estimate, world frame
  int views = 2;                                     // frames it was triangulated from (a track: frame, frame + 1, …)
};

// A surface resampled on a regular grid across the viewing direction w (Fig 8-29): cell (i, j)'s
// point is origin + (i + ½)·cell_m·u + (j + ½)·cell_m·v + depth(i, j)·w.
struct SurfaceGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY(),
                  w = Eigen::Vector3d::UnitZ();
  double cell_m = 0.0;
  int nu = 0, nv = 0;         // 0: no surface
  std::vector<double> depth;  // nu·nv, row-major in j; valid where defined
  std::vector<char> defined;
  std::vector<int> support;  // vertices in the cell (0: filled from neighbours)
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * static_cast<size_t>(nu) + static_cast<size_t>(i); }
  // The cell a point falls in (the one rule both the fit and the scoring use), or false outside.
  bool CellOf(const Eigen::Vector3d& p, int* i, int* j) const {
    const Eigen::Vector3d d = p - origin;
    const double a = std::floor(d.dot(u) / cell_m), b = std::floor(d.dot(v) / cell_m);
    if (!(a >= 0 && b >= 0 && a < nu && b < nv)) return false;
    *i = static_cast<int>(a), *j = static_cast<int>(b);
    return true;
  }
  Eigen::Vector3d Point(int i, int j) const {
    return origin + (i + 0.5) * cell_m * u + (j + 0.5) * cell_m * v + depth[Index(i, j)] * w;
  }
};

struct MethodResult {
  std::string matches;  // the front end that gave its correspondences
  std::vector<ReconstructedPoint> points;
  SurfaceGrid surface;                  // the vertices resampled, when asked for
  int attempted = 0;                    // correspondences offered to the method
  std::map<std::string, int> failures;  // by cause, e.g. near_parallel, degenerate
};

}  // namespace grove::core
