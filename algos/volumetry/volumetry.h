// The scouting vehicle's volumetry (dissertation ch. 9), end to end on what the robot logged:
// GPS fixes → path spline → every return to the world → ground out → canopies grouped → each
// canopy's volume (three definitions) and height.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "algos/volumetry/canopies.h"
#include "algos/volumetry/gps_path.h"
#include "algos/volumetry/point_cloud.h"
#include "core/config.h"

namespace grove::algos {

enum class CanopyGrouping { kCluster, kPlantingMap };  // planting_map: the grove's nominal planting grid
constexpr std::array<std::string_view, 2> ChoiceNames(CanopyGrouping) {
  return {"cluster", "planting_map"};
}

// mounting: the LADAR's known height below the path; ransac: a plane fitted to the returns (a
// LADAR that sees the ground).
enum class GroundModel { kMounting, kRansac };
constexpr std::array<std::string_view, 2> ChoiceNames(GroundModel) {
  return {"mounting", "ransac"};
}

// The headline: trees (per-canopy volumes), hedgerow (per metre of row), or auto: hedgerow where
// every row is a wall (canopy in ≥ 90 % of its metres), else trees.
enum class CanopyStructure { kAuto, kTrees, kHedgerow };
constexpr std::array<std::string_view, 3> ChoiceNames(CanopyStructure) {
  return {"auto", "trees", "hedgerow"};
}

struct VolumetryOptions {
  bool enabled = false;
  double fix_sigma_m = -1.0;  // the spline's target residual; < 0: each fix's nominal σ by quality
  CanopyGrouping grouping = CanopyGrouping::kCluster;
  double cluster_radius_m = 0.35;
  int min_points = 30;
  double attach_m = 1.0;               // cluster: sparse returns this near a canopy join it (0: dropped)
  double planting_map_radius_m = 2.0;  // planting_map: farthest a return may lie from its tree
  GroundModel ground = GroundModel::kMounting;
  double ground_cut_m = 0.2;   // the dissertation's height cut
  double alpha_m = 1.0;        // the alpha shape's largest circumradius
  double raster_cell_m = 0.5;  // the GeoTIFFs' cell (m)
  CanopyStructure structure = CanopyStructure::kAuto;
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

struct VolumetryInputs {
  std::vector<core::LadarBeam> beams;
  std::vector<TimedFix> fixes;
  Eigen::Matrix3d vehicle_from_ladar = Eigen::Matrix3d::Identity();  // the mounting rotation
  double max_range_m = 81.0;
  bool spinning = false;
  double ladar_height_m = 0.8;                // above the ground (axle height + mounting), for ground: mounting
  std::vector<Eigen::Vector2d> planting_map;  // planted tree positions, for grouping: planting_map
};

struct Canopy {
  CanopyMeasure measure;
  std::vector<int> members;  // indices into VolumetryResult::cloud
  int planted = -1;          // planting_map: the tree's index in the map
};

struct VolumetryResult {
  GpsPath path;
  std::vector<CloudPoint> cloud;  // every return, in the world
  GroundPlane ground;
  std::vector<int> above;  // the returns above the height cut (indices into cloud)
  std::vector<Canopy> canopies;
};

VolumetryResult RunVolumetry(const VolumetryInputs& inputs, const VolumetryOptions& options);

}  // namespace grove::algos
