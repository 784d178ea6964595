// Scoring the volumetry against the true canopies (truth/canopies.csv) and the true LADAR path
// (truth/ladar_poses.tum): which trees each measured canopy holds (found, merged, split), the
// volume error of each definition against the truth of the same definition (convex hull) and
// against the envelope, the height error, and the path error of the raw fixes and the spline.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/recording.h"
#include "eval/cloud_checks.h"

namespace grove::eval {

struct MeasuredCanopy {
  std::vector<Eigen::Vector2d> points_xy;   // its returns, for telling which trees it holds
  std::map<std::string, double> volume_m3;  // by method: delaunay, convex_hull, alpha_shape
  double height_m = 0.0, width_m = 0.0;
  std::vector<double> heights_m;  // its returns' heights above the ground
};

// What the returns saw of a true tree (truth needed: its trunk, footprint and top). Azimuth
// coverage: the share of twelve 30° sectors round its trunk whose returns in the crown's outer
// half (beyond half its footprint radius) number at least a tenth of the busiest sector's (a
// line scanner in one alley also sees the far side, over the crown and through gaps, but sparsely:
// 0.5–0.75 there, 1.0 from both alleys). Height coverage: the share of ten equal bands from the
// ground to its top holding a return. A canopy is fully seen at an azimuth coverage of at least
// kFullySeenAzimuthCoverage; the headline errors are over the fully seen, the partly seen apart.
inline constexpr double kFullySeenAzimuthCoverage = 0.9;

// The built-in volume definitions, and the true volume each is held to: the alpha shape follows
// the crown's concave envelope, the tetrahedra sum and the convex hull the leaves' hull.
inline constexpr const char* kVolumeMethods[] = {"delaunay", "convex_hull", "alpha_shape"};
inline double SameDefinition(const std::string& method, double hull_m3, double envelope_m3) {
  return method == "alpha_shape" ? envelope_m3 : hull_m3;
}

struct CanopyRow {  // one measured canopy against its tree (tree = -1: none or several)
  int canopy = 0, row = -1, tree = -1, trees_held = 0;
  std::map<std::string, double> volume_m3;
  double true_hull_m3 = 0.0, true_envelope_m3 = 0.0, height_m = 0.0, true_height_m = 0.0;
  double width_m = 0.0;                                  // across the canopy's long axis (5–95 %)
  double azimuth_coverage = 0.0, height_coverage = 0.0;  // of its tree
  bool fully_seen = false;                               // azimuth_coverage ≥ kFullySeenAzimuthCoverage
};

// One volume definition's errors over a set of canopies (signed: measured − true, % of true).
struct VolumeErrors {
  int n = 0;
  double mean_abs_pct = 0.0, median_pct = 0.0, median_abs_pct = 0.0, p95_abs_pct = 0.0, max_abs_pct = 0.0;
  double within_10pct_share = 0.0;  // |error| ≤ 10 %
};
VolumeErrors SummariseVolumeErrors(const std::vector<double>& signed_pct);

// The canopy as hedgerows (algos/volumetry/hedgerow.h), as measured: nothing is scored.
struct HedgerowRowSummary {
  double length_m = 0.0, continuity = 0.0, height_m = 0.0, width_m = 0.0, cross_section_m2 = 0.0, volume_m3 = 0.0;
  std::optional<double> trv_m3_per_ha;
};

struct VolumetryScore {
  bool has_truth = true;  // false for a real log (no truth/): only the measured canopies
  bool located = true;    // false for a log that says nothing of where it is (no GIS layers)
  int trees = 0, canopies = 0;
  int trees_found = 0;   // held by at least one canopy
  int trees_merged = 0;  // sharing a canopy with another tree
  int trees_split = 0;   // held by two canopies or more
  // Over the fully seen one-to-one canopies (`scored`):
  std::map<std::string, double> volume_error_pct;              // mean |V − truth| / truth, same definition
  std::map<std::string, double> volume_error_pct_vs_hull;      // mean |V − hull| / hull
  std::map<std::string, double> volume_error_pct_vs_envelope;  // mean |V − envelope| / envelope
  std::map<std::string, VolumeErrors> volume_errors;           // vs the same definition, robust
  double height_error_m = 0.0;                                 // mean |h − true h| (scored > 0)
  double height_error_max_m = 0.0;
  int scored = 0;  // one-to-one canopies, fully seen
  // The one-to-one canopies only partly seen, apart:
  int partly_seen = 0;
  std::map<std::string, VolumeErrors> volume_errors_partly_seen;
  // The block's totals: every measured canopy's volume against every true tree's, whatever the
  // one-to-one matching (a merged or split tree counts too).
  double true_total_hull_m3 = 0.0, true_total_envelope_m3 = 0.0;
  int path_fixes_scored = 0;  // the fixes inside the true path's span (the path ATEs' n)
  double path_ate_raw_m = 0.0, path_ate_spline_m = 0.0;
  std::vector<CanopyRow> rows;
  CloudChecks cloud;      // the cloud's own geometry (no truth needed): metrics' real.
  bool hedgerow = false;  // the headline the run line gives: per metre of row, not per canopy
  std::optional<double> row_spacing_m;
  std::vector<HedgerowRowSummary> hedgerows;  // always measured: metrics' hedgerow.
};

struct TimedPosition {
  double t_s = 0.0;
  Eigen::Vector3d p;
};

// `fixes`: the raw GPS positions in the grove's frame; `spline`: the fitted path. Without
// truth/canopies.csv (a real log) the canopies are listed as measured and nothing is scored.
VolumetryScore ScoreVolumetry(const std::vector<MeasuredCanopy>& canopies, const std::vector<TimedPosition>& fixes,
                              const std::function<Eigen::Vector3d(double)>& spline, const std::filesystem::path& run_dir);

// volumetry/canopies.csv: the per-canopy table (Table 9-1's columns and the truth beside them).
std::string CanopyTableCsv(const VolumetryScore& score);
// The table read back (`file`: its name in errors): each row's tree, volumes by method and whether
// it was fully seen.
std::vector<CanopyRow> ParseCanopyTable(const std::string& text, const std::string& file);

// ---- Volumes estimated elsewhere (grove score --kind volumes)

// One tree's estimate, placed by its position or named by its tree number.
struct TreeEstimate {
  std::string where;                        // "line 4", "features[3]": for the report
  std::optional<Eigen::Vector2d> xy;        // the grove's ENU frame, m
  std::optional<int> tree;                  // truth/canopies.csv's tree number, where no position is given
  std::map<std::string, double> volume_m3;  // by column; a column left empty is absent
  std::optional<double> height_m;
};

struct HeightErrors {  // measured − true top above the trunk's foot, m
  int n = 0;
  double median_m = 0.0, median_abs_m = 0.0, p95_abs_m = 0.0;
};

// Which true volume an estimate is held to: the convex hull of the tree's leaves (as the built-in
// convex-hull and Delaunay volumes are) or its crown's envelope (as the alpha shape is).
enum class TrueVolume { kHull, kEnvelope };

struct VolumeSet {  // one set of trees, scored
  int trees = 0;
  std::map<std::string, VolumeErrors> errors;  // by estimate column (and built-in method)
  VolumeErrors mean_tree;                      // the baseline: each of these trees given the grove's mean true volume
};

struct TreeVolumeScore {
  TrueVolume against = TrueVolume::kHull;
  int trees = 0, estimates = 0;
  int one_to_one = 0;    // estimates alone on their tree: the scored ones
  int unplaced = 0;      // no trunk within its crown's radius (or names no tree of the run)
  int shared_trees = 0;  // trees two estimates or more fall on: none of them scored
  int missed_trees = 0;  // trees no estimate falls on
  VolumeSet all;         // every one-to-one tree
  std::optional<HeightErrors> height;
  // On the trees the built-in volumetry scored (one to one, fully seen) that an estimate holds
  // one to one: the built-in methods against their own definition, the estimates against
  // `against`; none without a volumetry table in the run.
  std::optional<VolumeSet> beside_built_in;
};

// An estimate falls on the tree whose trunk is nearest its position, if within that tree's crown
// radius (truth/canopies.csv's footprint radius), or on the tree it names.
TreeVolumeScore ScoreTreeVolumes(const std::vector<TreeEstimate>& estimates, const std::vector<core::TrueCanopy>& truth,
                                 TrueVolume against, const std::vector<CanopyRow>* built_in);

}  // namespace grove::eval
