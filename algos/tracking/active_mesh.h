// The dissertation's active mesh tracker (ch. 6, eqs 6-1 … 6-9): the features are the nodes of
// their Delaunay mesh, and each node moves by the forces of its neighbours — an external force,
// each neighbour's measured motion weighted by β (nearer neighbours weigh more, 6-5 … 6-7), and
// an internal, elastic force along the edge weighted by γ, the edge's relative change of length
// (6-8, 6-9) — mixed a = 0.85 : b = 0.15 (6-4) and scaled by α (6-1 … 6-3). A node whose feature
// vanishes keeps moving with the mesh.
//
// α, two ways (`alpha:`):
// - as_printed: eq 6-3, α = ‖F⁽ᵏ⁾ − F⁽ᵏ⁻¹⁾‖ / ‖S‖, whose free neighbour index j we read as summed,
//   as in 6-2: α = ‖Sᵢ⁽ᵏ⁾ − Sᵢ⁽ᵏ⁻¹⁾‖ / ‖Sᵢ⁽ᵏ⁾‖ (Sᵢ⁽⁰⁾ = 0, so the first step has α = 1; α = 0 where
//   S = 0). A node then moves by the change of its resultant force, in the force's direction: a
//   steady motion stops it after the first frame.
// - normalised (the testbed's repair): α = 1 / (a Σⱼ βⱼ), which moves every node by exactly a
//   rigid translation of the features — the dissertation's own test motion.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace grove::algos {

enum class TrackState { kTracked, kHeld, kLost };

enum class MeshAlpha { kNormalised, kAsPrinted };

struct ActiveMeshOptions {
  double a = 0.85;  // external weight (6-4)
  double b = 0.15;  // internal weight
  MeshAlpha alpha = MeshAlpha::kNormalised;
};

class ActiveMesh {
 public:
  // The nodes at frame 0 (their Delaunay mesh is built once, on these positions).
  ActiveMesh(const std::vector<Eigen::Vector2d>& initial, const ActiveMeshOptions& options = {});

  // One frame: the tracker's measurement P̂ of each node (nullopt: not measured — occluded or
  // lost). A node none of whose neighbours is measured is lost unless measured itself.
  void Step(const std::vector<std::optional<Eigen::Vector2d>>& measured);

  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }
  const std::vector<TrackState>& states() const { return states_; }
  const std::vector<std::vector<int>>& neighbours() const { return neighbours_; }

 private:
  ActiveMeshOptions options_;
  std::vector<Eigen::Vector2d> positions_;  // P⁽ᵏ⁾, the mesh's estimates
  std::vector<TrackState> states_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<Eigen::Vector2d> last_force_;  // Sᵢ⁽ᵏ⁻¹⁾, for α as printed
};

}  // namespace grove::algos
