#include "algos/recon/interest_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/statistics.h"

namespace grove::algos {
using core::Median;

double InterestPointManager::Stability(const std::deque<double>& samples) {
  if (samples.size() < 2) return std::numeric_limits<double>::infinity();
  double mean_diff = 0.0, mean = 0.0;
  for (size_t i = 1; i < samples.size(); ++i) mean_diff += samples[i] - samples[i - 1];
  mean_diff /= static_cast<double>(samples.size() - 1);
  for (double s : samples) mean += s;
  mean /= static_cast<double>(samples.size());
  double var = 0.0;
  for (double s : samples) var += (s - mean) * (s - mean);
  return std::abs(mean_diff) + std::sqrt(var / static_cast<double>(samples.size()));
}

// The band lies along the edges the dominant flow moves points toward; it is edge_band_px thick,
// or as thick as the fastest point moves, whichever is more. Outside the frame always counts.
bool InterestPointManager::InEdgeBand(const Eigen::Vector2d& p, const Eigen::Vector2d& flow) const {
  const double w = options_.width - 1.0, h = options_.height - 1.0;
  if (p.x() < 0 || p.y() < 0 || p.x() > w || p.y() > h) return true;
  const double bx = std::max(options_.edge_band_px, std::abs(flow.x()));
  const double by = std::max(options_.edge_band_px, std::abs(flow.y()));
  const Eigen::Vector2d& d = dominant_flow_;
  return (d.x() < 0 && p.x() < bx) || (d.x() > 0 && p.x() > w - bx) || (d.y() < 0 && p.y() < by) || (d.y() > 0 && p.y() > h - by);
}

void InterestPointManager::Remove(int frame, int id, PointEvent why) {
  cf_.erase(id);
  be_.erase(id);
  events_.push_back({frame, why, id});
  if (bm_.erase(id) > 0) events_.push_back({frame, PointEvent::kBaseRemoved, id});
}

void InterestPointManager::Track(int frame, const std::map<int, Eigen::Vector2d>& tracked) {
  std::vector<int> lost;
  std::vector<double> fx, fy;
  double fastest = 0.0;
  for (auto& [id, p] : cf_) {
    const auto it = tracked.find(id);
    if (it == tracked.end()) {
      lost.push_back(id);
      continue;
    }
    p.flow = it->second - p.pixel;
    p.pixel = it->second;
    fx.push_back(p.flow.x()), fy.push_back(p.flow.y());
    fastest = std::max(fastest, p.flow.cwiseAbs().maxCoeff());
  }
  for (int id : lost) Remove(frame, id, PointEvent::kRemovedLost);
  dominant_flow_ = Eigen::Vector2d(Median(fx), Median(fy));
  // The band is as thick as the fastest motion along the flow's direction.
  const Eigen::Vector2d band_flow =
      options_.band_follows_flow ? Eigen::Vector2d(fastest * dominant_flow_.cwiseSign()) : Eigen::Vector2d::Zero();
  std::vector<int> edge;
  for (const auto& [id, p] : cf_) {
    if (InEdgeBand(p.pixel, band_flow)) edge.push_back(id);
  }
  for (int id : edge) Remove(frame, id, PointEvent::kRemovedEdge);
  // Overlap: the younger of two points closer than min_distance goes (ids grow with age).
  std::vector<int> overlapping;
  for (auto a = cf_.begin(); a != cf_.end(); ++a) {
    for (auto b = std::next(a); b != cf_.end(); ++b) {
      if ((a->second.pixel - b->second.pixel).norm() < options_.min_distance_px) overlapping.push_back(b->first);
    }
  }
  std::sort(overlapping.begin(), overlapping.end());
  overlapping.erase(std::unique(overlapping.begin(), overlapping.end()), overlapping.end());
  for (int id : overlapping) {
    if (cf_.count(id)) Remove(frame, id, PointEvent::kRemovedOverlap);
  }
}

std::vector<int> InterestPointManager::Select(int frame, const std::vector<Eigen::Vector2d>& candidates) {
  // Fig 8-4: the norm of the difference to the nearest existing point, sorted, largest first.
  std::vector<std::pair<double, size_t>> by_distance;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (InEdgeBand(candidates[i], Eigen::Vector2d::Zero())) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [id, p] : cf_) nearest = std::min(nearest, (candidates[i] - p.pixel).norm());
    if (nearest >= options_.min_distance_px) by_distance.emplace_back(nearest, i);
  }
  std::stable_sort(by_distance.begin(), by_distance.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<int> added;
  std::vector<Eigen::Vector2d> taken;
  for (const auto& [distance, i] : by_distance) {
    if (static_cast<int>(cf_.size()) >= options_.target_points) break;
    const Eigen::Vector2d& c = candidates[i];  // (clang 14 cannot capture a structured binding)
    const bool clear = std::all_of(taken.begin(), taken.end(),
                                   [&](const Eigen::Vector2d& t) { return (t - c).norm() >= options_.min_distance_px; });
    if (!clear) continue;
    const int id = next_id_++;
    cf_[id] = InterestPoint{candidates[i], Eigen::Vector2d::Zero(), frame, {}};
    taken.push_back(candidates[i]);
    added.push_back(id);
    events_.push_back({frame, PointEvent::kSelected, id});
  }
  return added;
}

void InterestPointManager::Reproject(int frame, const std::map<int, double>& reprojection_px) {
  for (const auto& [id, error] : reprojection_px) {
    const auto it = cf_.find(id);
    if (it == cf_.end()) continue;
    if (!(error <= options_.max_reprojection_px)) {  // NaN counts as over
      Remove(frame, id, PointEvent::kRemovedReprojection);
      continue;
    }
    auto& samples = it->second.reprojection_px;
    samples.push_back(error);
    while (static_cast<int>(samples.size()) > options_.stability_window) samples.pop_front();
    if (!bm_.count(id) && be_.insert(id).second) events_.push_back({frame, PointEvent::kCandidate, id});
  }
  if (static_cast<int>(bm_.size()) >= options_.min_base_points) return;
  // Base-vertex selection: the converged candidates join BM, and this frame becomes the base frame.
  std::vector<int> stable;
  for (int id : be_) {
    const auto& samples = cf_.at(id).reprojection_px;
    if (static_cast<int>(samples.size()) == options_.stability_window && Stability(samples) < options_.base_stability_px) {
      stable.push_back(id);
    }
  }
  if (static_cast<int>(bm_.size() + stable.size()) < options_.min_base_points) return;
  base_frame_ = frame;
  for (auto& [id, pixel] : bm_) pixel = cf_.at(id).pixel;  // held points are re-based on the new frame
  for (int id : stable) {
    be_.erase(id);
    bm_[id] = cf_.at(id).pixel;
    events_.push_back({frame, PointEvent::kBaseSelected, id});
  }
}

}  // namespace grove::algos
