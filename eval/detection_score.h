// Scoring fruit detections against the fruit each frame truly shows: a fruit counts as visible
// when at least 30 % of its projected disk carries its id in truth/ids. Recall per ripe and
// unripe fruit (a visible fruit is found when a detection falls inside its projected disk),
// precision as the share of detections whose pixel shows a fruit.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace grove::eval {

class CameraTruth;

struct FrameFruit {
  int frame = 0;
  std::vector<Eigen::Vector2d> detections;
};

struct FruitDetectionScore {
  int visible_ripe = 0, visible_unripe = 0, found_ripe = 0, found_unripe = 0;
  int detections = 0, on_fruit = 0;
  double recall_ripe = 0.0, recall_unripe = 0.0, precision = 0.0;
};

// What the detection stage reports: fruit by detector (shape: leaf detection's round patches, the
// dissertation's colour-independent way; colour: the orange-blob baseline) and the leaf features.
struct DetectionReport {
  std::map<std::string, FruitDetectionScore> fruit;
  double leaf_patches_per_frame = 0.0;
  int frames = 0;
  int segment_size_px = 0;  // the one used (chosen automatically when the scenario says 0)
  struct Enhancement {
    double corners_per_frame = 0.0;
    double coverage = 0.0;   // mean share of a 4 × 4 grid holding a corner
  };
  std::map<std::string, Enhancement> enhancement;  // by method (algos/detection/enhancement.h)
};

FruitDetectionScore ScoreFruitDetections(const std::vector<FrameFruit>& frames, CameraTruth& truth,
                                         double min_visible_fraction = 0.3);

}  // namespace grove::eval
