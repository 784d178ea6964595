// How real a grove looks to its sensors, measured as field studies measure citrus canopies: the
// gap fraction through a crown (from the LADAR's beams, from a camera's silhouette) and the leaf
// area index by Beer–Lambert inversion of a gap fraction.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/recording.h"

namespace grove::eval {

// The LAI that lets a share `gap_fraction` of the beams through at zenith angle θ (rad):
// −ln(P)·cos θ / G, G the leaves' projection function (0.5: a spherical leaf-angle distribution,
// as field studies assume for citrus). nullopt where P is 0 (no beam through: LAI unbounded), not
// in (0, 1], or θ not in [0, π/2).
std::optional<double> BeerLambertLai(double gap_fraction, double zenith_rad, double projection = 0.5);

// The share of `hits` (what each beam that crosses the canopy hit, core/ids.h; 0 nothing) that
// no part of the canopy stopped: `canopy(id)` says which ids are the canopy's. nullopt for no beams.
std::optional<double> BeamGapFraction(std::span<const std::uint32_t> hits, const std::function<bool(std::uint32_t)>& canopy);

// The sky a camera sees through a crown: of the pixels of an ids image (width × height, row after
// row) inside the crown's silhouette — on each row, from the first to the last pixel that
// `crown(id)` claims — the share that shows the sky (id 0). nullopt when no pixel is the crown's.
std::optional<double> SilhouetteGapFraction(std::span<const std::uint32_t> ids, int width, int height,
                                            const std::function<bool(std::uint32_t)>& crown);

class CameraTruth;

// What a run's frames show of the grove, beside the published citrus ranges (issue 41): the sky
// seen through each crown that fills enough of a frame (its silhouette gap fraction), and how
// many fruit each frame shows at least 30 % of (the fruit-detection scorer's count).
struct CameraRealism {
  int frames = 0;
  int crown_views = 0;  // (frame, tree) pairs whose crown covers at least kMinCrownPixels
  std::optional<double> sky_in_crown_median, sky_in_crown_p95;
  std::optional<double> fruit_visible_per_frame_median, fruit_visible_per_frame_max;
};
inline constexpr int kMinCrownPixels = 2000;
CameraRealism MeasureCameraRealism(CameraTruth& truth);

// What the whole-tree views (truth/tree_views/, sim/recorders.h) show, beside CitDet's whole-tree
// photographs and the published fruit visibility of citrus trees: per view, the fruit it shows at
// least kTreeViewSeenFraction of (any tree's, as a photograph's boxes are); per viewed tree, the
// share of its own fruit one view shows (the median over its views) and its two views together.
struct TreeViewRealism {
  int views = 0, trees = 0;
  std::optional<double> fruit_seen_median, fruit_seen_max;                         // per view
  std::optional<double> share_seen_one_view_median, share_seen_both_views_median;  // per tree
};
inline constexpr double kTreeViewSeenFraction = 0.1;  // of a fruit's projected disk
TreeViewRealism MeasureTreeViewRealism(const std::filesystem::path& run_dir, std::span<const core::TrueFruit> fruits);

// What the grove's truth holds, beside the published citrus ranges: fruit per tree, fruit
// diameter, leaf area and LAI (leaf area over the crown's footprint), medians over the trees.
struct GroveRealism {
  int trees = 0;
  std::optional<double> fruit_per_tree_median, fruit_diameter_mm_median;
  std::optional<double> leaf_area_m2_median, lai_median;  // none for a table without leaf areas
};
GroveRealism MeasureGroveRealism(std::span<const core::TrueCanopy> canopies, std::span<const core::TrueFruit> fruits);
// A tree's true LAI: its one-sided leaf area over its footprint's area; none without either.
std::optional<double> TrueLai(const core::TrueCanopy& canopy);

// Leaf area in a box by voxel Beer–Lambert inversion of a LADAR's beams, as ground-based LiDAR
// studies of orchard trees estimate it: in each voxel the maximum-likelihood leaf area density,
// contacts / (G · Σ the beams' path lengths inside it) (Pimont et al. 2018, exact for leaves
// scattered at random), times the voxel's volume, summed over the voxels the beams saw: those
// their paths cross for at least the voxel's own size in all (below it one grazing contact
// would count as a dense voxel). A voxel not seen counts 0, as in the field: what the scanner's
// beams did not reach (behind the crown's front, between its scan lines) is not estimated.
class VoxelLeafArea {
 public:
  VoxelLeafArea(const Eigen::Vector3d& low, const Eigen::Vector3d& high, double voxel_m);
  // A beam from `origin` along the unit `direction`, ending at `range_m` (its return, or its max
  // range); `contact`: it ended on plant matter there (leaf, fruit, wood), not ground or nothing.
  void Add(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double range_m, bool contact);
  double LeafArea(double projection = 0.5) const;  // m², one-sided
  double SeenShare() const;                        // of the voxels, those seen
  long long beams() const { return beams_; }       // beams that entered the box

 private:
  Eigen::Vector3d low_;
  double voxel_;
  Eigen::Vector3i cells_;
  std::vector<double> path_;  // Σ path length per voxel, m
  std::vector<int> contacts_;
  long long beams_ = 0;
};
inline constexpr double kLaiVoxelM = 0.25;  // a scan every 0.2 m at 1 m/s and 5 Hz crosses each one

// What a run's LADAR sees of the grove, beside the published citrus ranges (issue 41), per tree
// (truth/canopies.csv): the gap fraction through its crown — of the beams whose line passes its
// crown's core (within half the footprint radius of the trunk's axis, between 40 % and 70 % of the
// tree's height) and that reached it, the share no part of the tree stopped — and its LAI by
// VoxelLeafArea over its footprint's box (of 0.25 m voxels) divided by its footprint's area,
// against its true LAI (one-sided leaf area over the same area). A contact is a return from the
// tree itself — its fruit and wood count as leaves, as a field scanner counts them — and a beam
// stopped by a neighbour's crown where the boxes of a hedgerow overlap is a path without one (the
// truth's ids keep the neighbours' leaves out of the tree's, which a field study cannot).
struct LadarRealism {
  long long beams = 0;
  int trees = 0;                                                // in truth/canopies.csv
  int trees_crossed = 0;                                        // with at least kMinCoreBeams beams through the core
  std::optional<double> gap_fraction_median, gap_fraction_p95;  // over the crossed trees
  int trees_scanned = 0;  // with a leaf area estimate (some voxel of its box seen) and a true LAI
  std::optional<double> lai_median, lai_true_median;
  std::optional<double> lai_error_median_pct, lai_error_p95_abs_pct;  // (estimate / truth − 1)·100 per tree, as the volumes
  std::optional<double> voxels_seen_median;                           // of the boxes' voxels, those seen
};
inline constexpr int kMinCoreBeams = 20;

class LadarRealismMeter {
 public:
  explicit LadarRealismMeter(std::vector<core::TrueCanopy> canopies);
  void Add(const core::CleanBeam& beam);
  LadarRealism Result() const;

 private:
  struct Tree {
    core::TrueCanopy truth;
    VoxelLeafArea voxels;
    long long core_beams = 0, core_through = 0;
  };
  void Visit(Tree& tree, const core::CleanBeam& beam);
  std::vector<Tree> trees_;
  Eigen::Vector2d grid_low_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;  // the trees whose box overlaps each cell (dilated by half a cell)
  std::vector<long long> seen_;          // the last beam each tree was visited by
  long long beams_ = 0;
};
// The run's truth/ladar_clean.csv through a LadarRealismMeter of its trees (truth/canopies.csv).
LadarRealism MeasureLadarRealism(const std::filesystem::path& run_dir, std::vector<core::TrueCanopy> canopies);

}  // namespace grove::eval
