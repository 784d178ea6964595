// Scoring mosaics against truth: the camera path each method implies (its frames' centres in
// mosaic pixels) against the true image-motion path, the median true flow of the canopy (leaf,
// fruit and trunk pixels: the face the translation model assumes) between neighbouring frames
// (true depth and poses, occlusion known) summed from the first frame (Fig 7-8), in pixels
// and in metres at the canopy's median depth; the drift of the vertical error per 10 m of travel,
// and the path's own vertical deviation (Fig 7-13's gradual deviation).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "eval/panorama_score.h"

namespace grove::eval {

class CameraTruth;

struct TrueImagePath {
  std::vector<Eigen::Vector2d> centres;  // frame centres in the first frame's pixels
  std::vector<double> travel_m;          // camera distance travelled since the first frame
  double depth_m = 0.0;                  // median true depth at the frames' centre pixels
};

// For Recording frames `frames` (in order, each one after the last).
TrueImagePath TrueImagePathOf(CameraTruth& truth, const std::vector<int>& frames);

struct MosaicScore {
  std::string status = "ok";
  int frames = 0;
  int lost_pairs = 0;
  bool has_path = false;
  double path_error_px = 0.0;                  // mean |estimated − true| centre over the frames
  double final_path_error_px = 0.0;            // at the last frame
  double path_error_m = 0.0;                   // path_error_px at the canopy's median depth
  double drift_px_per_10m = 0.0;               // slope of the vertical error against the travel, × 10 m
  double vertical_deviation_px_per_10m = 0.0;  // slope of the estimated path's own y
  int tiles = 0;
  double seam_discord = -1.0;             // the method's own (algos::MosaicRun); negative: not known
  double level_deg = 0.0;                 // crop_edge_gps: the roll it took out
  std::optional<PanoramaScore> panorama;  // against truth/panorama.*, when the run has one
};

// `centres` (one per frame of `path`, in mosaic pixels; empty when the method gives none) are
// compared after moving the first onto the true path's first. A mosaic levelled by `level_rad`
// (frames and path turned by −level_rad, crop_edge_gps) is turned back for the comparison; its
// vertical deviation is its own, level one.
MosaicScore ScoreMosaicPath(const std::vector<Eigen::Vector2d>& centres, const TrueImagePath& path, double fx,
                            double level_rad = 0.0);

}  // namespace grove::eval
