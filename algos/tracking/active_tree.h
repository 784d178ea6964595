// The dissertation's multilayered active tree (ch. 6, Figs 6-5 … 6-12): features detected on each
// layer of a Gaussian pyramid; each feature belongs to the Voronoi cell of the nearest feature on
// the layer above, so the layers form a tree whose top nodes are the dominant (coarse) features.
// Each frame the top nodes move by their own measured flow (the external force); every lower node
// then mixes its own flow with its parent's new motion (the internal force), with weights from the
// angle between the two flows that sum to 1 — a flow that disagrees with its parent is trusted
// less — and a node that is not measured moves with its parent. Noise on a lower node reaches
// neither its neighbours nor the layers above.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "algos/tracking/active_mesh.h"

namespace grove::algos {

class ActiveTree {
 public:
  // `layers[l]`: the features of layer l (0 finest) in full-resolution pixels.
  explicit ActiveTree(const std::vector<std::vector<Eigen::Vector2d>>& layers);

  // One frame: each node's measured position (nullopt: not measured), nodes in layer order.
  void Step(const std::vector<std::optional<Eigen::Vector2d>>& measured);

  size_t size() const { return positions_.size(); }
  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }
  const std::vector<TrackState>& states() const { return states_; }
  const std::vector<int>& parents() const { return parent_; }  // −1 for the top layer
  const std::vector<int>& layers() const { return layer_; }

 private:
  std::vector<Eigen::Vector2d> positions_;
  std::vector<TrackState> states_;
  std::vector<int> parent_, layer_;
  std::vector<int> order_;                            // top layer first
  std::vector<Eigen::Vector2d> before_, child_flow_;  // Step's scratch
  std::vector<int> child_count_;
};

}  // namespace grove::algos
