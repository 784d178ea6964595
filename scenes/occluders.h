// Swaying occluders: leafy branches hanging into the alleys between the camera and the canopy,
// each a rigid body swinging about its pivot in the wind, so that occlusion in a camera
// sequence is geometry (something really in front, moving on its own), not deleted measurements.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/config.h"
#include "core/pose.h"
#include "scenes/mesh.h"

namespace grove::scenes {

struct OccluderOptions {             // the grove's `occluders:` section
  double spacing_m = 0.0;            // along each side of each row; 0: no occluders
  double offset_m = 2.2;             // from the row's centre line into the alley, both sides
  double pivot_height_m = 2.0;       // where a branch hangs from
  double length_m = 0.8;             // pivot to the branch tip
  int leaves = 120;                  // per branch, the grove's leaf size and atlas
  double sway_amplitude_deg = 10.0;  // swing across the alley; a third of it along the row
  double sway_period_s = 2.0;        // each branch's own period lies within ±20 % of it
  void Visit(core::FieldVisitor& v);
};

struct OccluderTruth {
  int number = 0;  // 1-based; the tree bits of its ids
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  double length_m = 0.0;
  // Swings about world y (the tip moves along the row: across a camera facing the row) and,
  // a third as wide, about world x (towards and away from it).
  double amplitude_rad[2] = {0.0, 0.0};
  double period_s[2] = {1.0, 1.0};
  double phase_rad[2] = {0.0, 0.0};
};

// world_from_rest at time t: the branch as built (hanging straight down) turned about its pivot.
core::Rigid3d OccluderPose(const OccluderTruth& occluder, double t_s);

// The occluders of a grove whose rows lie at y = row · row_spacing and span x in [x0, x1]:
// both sides of each row, `spacing_m` apart (jittered by a quarter of it). Throws
// core::InputError when there would be more than the id scheme's 4095.
std::vector<OccluderTruth> PlaceOccluders(const OccluderOptions& options, int rows, double row_spacing_m, double x0, double x1,
                                          std::uint64_t seed);

// An occluder in its rest pose: the stick (instance 0, a thin cylinder from the pivot down)
// and its leaves (instances 1…), spread along the lower 85 % within 18 cm of the stick.
Mesh OccluderStick(const OccluderTruth& occluder);
Mesh OccluderLeaves(const OccluderTruth& occluder, int leaves, double leaf_length_m, std::uint64_t seed);

}  // namespace grove::scenes
