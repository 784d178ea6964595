#include "algos/tracking/active_tree.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace grove::algos {

ActiveTree::ActiveTree(const std::vector<std::vector<Eigen::Vector2d>>& layers) {
  std::vector<size_t> first(layers.size() + 1, 0);
  for (size_t l = 0; l < layers.size(); ++l) first[l + 1] = first[l] + layers[l].size();
  for (size_t l = 0; l < layers.size(); ++l) {
    for (size_t i = 0; i < layers[l].size(); ++i) {
      positions_.push_back(layers[l][i]);
      layer_.push_back(static_cast<int>(l));
      // The Voronoi cell it lies in on the layer above: that layer's nearest feature.
      int parent = -1;
      if (l + 1 < layers.size() && !layers[l + 1].empty()) {
        double best = 0.0;
        for (size_t j = 0; j < layers[l + 1].size(); ++j) {
          const double d = (layers[l + 1][j] - layers[l][i]).squaredNorm();
          if (parent < 0 || d < best) parent = static_cast<int>(first[l + 1] + j), best = d;
        }
      }
      parent_.push_back(parent);
    }
  }
  states_.assign(positions_.size(), TrackState::kTracked);
  order_.resize(positions_.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return layer_[a] > layer_[b]; });
}

void ActiveTree::Step(const std::vector<std::optional<Eigen::Vector2d>>& measured) {
  // The frame's scratch, kept between frames (no allocation once the first frame is done).
  std::vector<Eigen::Vector2d>& before = before_;
  before = positions_;
  // A top node that is not measured moves with its measured children's mean flow.
  std::vector<Eigen::Vector2d>& child_flow = child_flow_;
  std::vector<int>& child_count = child_count_;
  child_flow.assign(positions_.size(), Eigen::Vector2d::Zero());
  child_count.assign(positions_.size(), 0);
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (parent_[i] >= 0 && measured[i]) child_flow[parent_[i]] += *measured[i] - before[i], ++child_count[parent_[i]];
  }
  for (int i : order_) {
    if (states_[i] == TrackState::kLost) continue;
    const std::optional<Eigen::Vector2d> own =
        measured[i] ? std::optional<Eigen::Vector2d>(*measured[i] - before[i]) : std::nullopt;
    const int p = parent_[i];
    const bool parent_alive = p >= 0 && states_[p] != TrackState::kLost;
    if (!parent_alive) {  // a top node (or an orphan): its own flow, else its children's
      if (own) {
        positions_[i] = before[i] + *own, states_[i] = TrackState::kTracked;
      } else if (child_count[i] > 0) {
        positions_[i] = before[i] + child_flow[i] / child_count[i], states_[i] = TrackState::kHeld;
      } else {
        states_[i] = TrackState::kLost;
      }
      continue;
    }
    const Eigen::Vector2d upper = positions_[p] - before[p];  // the parent's new motion
    if (!own) {
      positions_[i] = before[i] + upper, states_[i] = TrackState::kHeld;
      continue;
    }
    // Weights from the angle between the two flows, summing to 1.
    const double norms = own->norm() * upper.norm();
    const double cos_angle = norms > 1e-12 ? std::clamp(own->dot(upper) / norms, -1.0, 1.0) : 1.0;
    const double external = 0.5 * (1.0 + cos_angle);
    positions_[i] = before[i] + external * *own + (1.0 - external) * upper;
    states_[i] = TrackState::kTracked;
  }
}

}  // namespace grove::algos
