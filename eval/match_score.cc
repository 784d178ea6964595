#include "eval/match_score.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/statistics.h"
#include "eval/camera_truth.h"

namespace grove::eval {
namespace {

// The error of a match without a true correspondence: it ranks last and is within no bound.
constexpr double kWrong = 1e9;

// Where the surface seen through `pixel` of `frame` is in frame + 1, when visible there.
std::optional<Eigen::Vector2d> TrueCorrespondence(CameraTruth& truth, int frame, const Eigen::Vector2d& pixel, bool* sky) {
  const auto world = truth.PointThrough(frame, pixel);
  *sky = !world;
  if (!world) return std::nullopt;
  const auto seen = ProjectTrue(truth, truth.Carry(*world, truth.IdAt(frame, pixel), frame, frame + 1), frame + 1);
  if (!seen || !seen->visible) return std::nullopt;
  return seen->pixel;
}

}  // namespace

MatchScore ScoreMatches(const std::vector<PairMatchesToScore>& pairs, CameraTruth& truth, int grid_px) {
  MatchScore s;
  std::vector<double> errors;
  int visible_corners = 0, scored_corners = 0, covered = 0;
  const int width = truth.camera().width, height = truth.camera().height;
  const int columns = (width + grid_px - 1) / grid_px;
  for (const PairMatchesToScore& pair : pairs) {
    if (pair.frame + 1 >= truth.frames()) continue;
    ++s.pairs;
    s.corners += static_cast<int>(pair.corners.size());
    s.matches += static_cast<int>(pair.matches.size());
    bool sky = false;
    for (const Eigen::Vector2d& c : pair.corners) {
      const bool visible = TrueCorrespondence(truth, pair.frame, c, &sky).has_value();
      if (sky) continue;
      ++scored_corners;
      visible_corners += visible;
    }
    std::set<int> good_cells;  // cells holding a match within 2 px
    for (const core::PixelMatch& m : pair.matches) {
      const auto expected = TrueCorrespondence(truth, pair.frame, m.p1, &sky);
      if (sky) {
        ++s.no_truth;
        continue;
      }
      if (!expected) {
        ++s.hidden;
        errors.push_back(kWrong);
        continue;
      }
      const double e = (m.p2 - *expected).norm();
      errors.push_back(std::isfinite(e) ? e : kWrong);
      if (e <= 2.0) {
        const int i = static_cast<int>(std::floor(m.p1.x() / grid_px)), j = static_cast<int>(std::floor(m.p1.y() / grid_px));
        if (i >= 0 && j >= 0 && i < columns) good_cells.insert(j * columns + i);
      }
    }
    for (int v = grid_px / 2, j = 0; v < height; v += grid_px, ++j) {
      for (int u = grid_px / 2, i = 0; u < width; u += grid_px, ++i) {
        if (!TrueCorrespondence(truth, pair.frame, Eigen::Vector2d(u, v), &sky)) continue;
        ++s.recall_cells;
        covered += good_cells.count(j * columns + i) > 0;
      }
    }
  }
  if (!errors.empty()) {
    s.median_error_px = core::Quantile(errors, 0.5);
    s.p95_error_px = core::Quantile(errors, 0.95);
    const auto share = [&](double bound) {
      return static_cast<double>(std::count_if(errors.begin(), errors.end(), [&](double e) { return e <= bound; })) /
             static_cast<double>(errors.size());
    };
    s.within_1px = share(1.0), s.within_2px = share(2.0), s.within_5px = share(5.0);
  }
  if (scored_corners > 0) s.corners_visible = static_cast<double>(visible_corners) / scored_corners;
  if (s.recall_cells > 0) s.recall_2px = static_cast<double>(covered) / s.recall_cells;
  return s;
}

}  // namespace grove::eval
