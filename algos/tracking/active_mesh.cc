#include "algos/tracking/active_mesh.h"

#include <algorithm>
#include <set>

#include "core/hull.h"

namespace grove::algos {

ActiveMesh::ActiveMesh(const std::vector<Eigen::Vector2d>& initial, const ActiveMeshOptions& options)
    : options_(options),
      positions_(initial),
      states_(initial.size(), TrackState::kTracked),
      neighbours_(initial.size()),
      last_force_(initial.size(), Eigen::Vector2d::Zero()) {
  std::vector<std::set<int>> edges(initial.size());
  for (const auto& t : core::DelaunayTriangles(initial)) {
    for (int e = 0; e < 3; ++e) {
      const int u = static_cast<int>(t[e]), v = static_cast<int>(t[(e + 1) % 3]);
      edges[u].insert(v), edges[v].insert(u);
    }
  }
  for (size_t i = 0; i < initial.size(); ++i) neighbours_[i].assign(edges[i].begin(), edges[i].end());
}

void ActiveMesh::Step(const std::vector<std::optional<Eigen::Vector2d>>& measured) {
  const size_t n = positions_.size();
  std::vector<Eigen::Vector2d> next = positions_;
  for (size_t i = 0; i < n; ++i) {
    if (states_[i] == TrackState::kLost) continue;
    // The measured neighbours, and where node i is now: measured, or carried by their mean motion.
    std::vector<int> live;
    Eigen::Vector2d mean_motion = Eigen::Vector2d::Zero();
    for (int j : neighbours_[i]) {
      if (measured[j] && states_[j] != TrackState::kLost) live.push_back(j), mean_motion += *measured[j] - positions_[j];
    }
    if (live.empty()) {
      last_force_[i].setZero();
      states_[i] = measured[i] ? TrackState::kTracked : TrackState::kLost;
      if (measured[i]) next[i] = *measured[i];
      continue;
    }
    mean_motion /= static_cast<double>(live.size());
    const Eigen::Vector2d here = measured[i] ? *measured[i] : Eigen::Vector2d(positions_[i] + mean_motion);
    double d_sum = 0.0;
    std::vector<double> d(live.size());
    for (size_t k = 0; k < live.size(); ++k) d_sum += d[k] = (*measured[live[k]] - here).norm();  // 6-7
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    double beta_sum = 0.0;
    for (size_t k = 0; k < live.size(); ++k) {
      const int j = live[k];
      const double beta = live.size() == 1 || d_sum <= 0 ? 1.0 : 1.0 - d[k] / d_sum;  // 6-6
      const Eigen::Vector2d external = beta * (*measured[j] - positions_[j]);         // 6-5
      const double d_prev = (positions_[j] - positions_[i]).norm();                   // the edge at frame k − 1
      const double gamma = d[k] > 0 ? (d_prev - d[k]) / d[k] : 0.0;                   // 6-9
      const Eigen::Vector2d internal = gamma * (*measured[j] - here);                 // 6-8
      s += options_.a * external + options_.b * internal;                             // 6-4, 6-2
      beta_sum += beta;
    }
    double alpha = 0.0;  // see the header on eq 6-3
    if (options_.alpha == MeshAlpha::kNormalised) {
      alpha = 1.0 / (options_.a * beta_sum);
    } else if (s.norm() > 0.0) {
      alpha = (s - last_force_[i]).norm() / s.norm();
    }
    last_force_[i] = s;
    next[i] = positions_[i] + alpha * s;  // 6-1
    states_[i] = measured[i] ? TrackState::kTracked : TrackState::kHeld;
  }
  positions_ = std::move(next);
}

}  // namespace grove::algos
