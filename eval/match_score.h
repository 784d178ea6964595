// The matcher scored on its own: each accepted match against the true correspondence of its
// first pixel (that pixel's surface point carried into the next frame by the true depth and
// poses), the share of the detected corners that have a visible correspondence at all, and the
// recall against a truth grid.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/reconstruction.h"

namespace grove::eval {

class CameraTruth;

struct PairMatchesToScore {
  int frame = 0;                          // the pair: frame with frame + 1
  std::vector<Eigen::Vector2d> corners;   // what the front end tried to match (may be empty)
  std::vector<core::PixelMatch> matches;  // what it accepted
};

struct MatchScore {
  int pairs = 0, corners = 0, matches = 0;
  // Of the accepted matches: those whose first pixel shows sky (not scored), and those whose
  // surface is hidden or outside the next frame (no true correspondence: wrong by definition).
  int no_truth = 0, hidden = 0;
  // Distance (px) of each scored match to its true correspondence; a hidden one counts as wrong.
  std::optional<double> median_error_px, p95_error_px;
  std::optional<double> within_1px, within_2px, within_5px;  // precision: share of scored matches
  std::optional<double> corners_visible;                     // corners whose surface is visible in the next frame
  // Cells of a grid_px grid whose centre has a visible correspondence, that hold an accepted match
  // within 2 px of its truth.
  std::optional<double> recall_2px;
  int recall_cells = 0;
  std::map<std::string, int> rejects;  // the front end's own count of what it refused, by cause
};

MatchScore ScoreMatches(const std::vector<PairMatchesToScore>& pairs, CameraTruth& truth, int grid_px = 12);

}  // namespace grove::eval
