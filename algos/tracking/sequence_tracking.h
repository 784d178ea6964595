// Trackers run over a camera Recording's frames (what the dissertation left as future work):
// pyramidal Lucas–Kanade with the ch. 6/8 feature management (lost and edge-bound features
// deleted, new ones added farthest from the rest to keep the count); and, on one fixed node set
// (frame 0's corners), Lucas–Kanade alone (lk_nodes), the active mesh and the multilayered active
// tree (whose first layer is that set), all fed by the same gated Lucas–Kanade measurement: a
// measurement that does not track back to within max_forward_backward_px, whose patch residual
// exceeds max_residual, or that moves farther than max_step_px, is rejected (counted per tracker
// and cause). Measurement noise and per-frame
// dropout are experiment knobs applied to the trackers' inputs.
//
// The dissertation's models as printed run beside the repaired ones on the same node set
// (mesh_alpha, tree_noise: `both`; chosen alone, a variant takes its tracker's name and joins the
// common pairs), and `measurement: truth` replaces Lucas–Kanade by each
// feature's true position (the dissertation's virtual point sets: features consistently
// detected, so noise does not accumulate in the measurement itself; hidden or outside: not
// measured).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algos/tracking/active_mesh.h"
#include "algos/tracking/active_tree.h"
#include "core/config.h"
#include "core/recording.h"

namespace grove::algos {

enum class TrackerSet { kAll, kLk, kLkNodes, kActiveMesh, kActiveTree };  // the trackers run
constexpr std::array<std::string_view, 5> ChoiceNames(TrackerSet) {
  return {"all", "lk", "lk_nodes", "active_mesh", "active_tree"};
}

// A tracker's variants run: one alone, or both (the second under its own name).
enum class TreeNoiseRuns { kEqual, kPerLayer, kBoth };
constexpr std::array<std::string_view, 3> ChoiceNames(TreeNoiseRuns) {
  return {"equal", "per_layer", "both"};
}
enum class MeshAlphaRuns { kNormalised, kAsPrinted, kBoth };
constexpr std::array<std::string_view, 3> ChoiceNames(MeshAlphaRuns) {
  return {"normalised", "as_printed", "both"};
}

// lk: gated Lucas–Kanade; truth: each feature's true position.
enum class MeasurementSource { kLk, kTruth };
constexpr std::array<std::string_view, 2> ChoiceNames(MeasurementSource) {
  return {"lk", "truth"};
}

struct TrackingOptions {
  bool enabled = false;
  TrackerSet trackers = TrackerSet::kAll;
  int tree_layers = 3;    // active_tree: pyramid layers
  int features = 300;     // Harris corners kept (and, for lk, topped up to)
  bool mask_sky = true;   // no corners on or beside the sky (their surface is unknown)
  double noise_px = 0.0;  // Gaussian noise on every measurement (σ, px)
  // The tree's noise: equal on every layer, or per_layer as the dissertation gave it (σ / 2^l on
  // layer l: "smaller noises are assigned to higher nodes"); both runs active_tree_per_layer_noise too.
  TreeNoiseRuns tree_noise = TreeNoiseRuns::kEqual;
  // The mesh's α (eq 6-3): normalised, or as_printed; both runs active_mesh_as_printed too.
  MeshAlphaRuns mesh_alpha = MeshAlphaRuns::kNormalised;
  MeasurementSource measurement = MeasurementSource::kLk;
  double dropout = 0.0;  // probability that a feature is not measured in a frame
  bool gate = true;      // the measurement's forward–backward, residual and step checks
  double max_forward_backward_px = 1.0;
  // The patch residual: mean |Δ grey| over the LK window (0–255; 0: not checked). Parallax in
  // foliage changes a patch. Over tracking_occlusion's 40 combinations × 5 seeds, 20 rejects about
  // a third as many of LK's measurements as the forward–backward check does (no noise, no
  // occluders: 286 ± 130 against 919 ± 469 a run); 12 halves LK's lifetimes on the tracking test.
  double max_residual = 20.0;
  double max_step_px = 40.0;          // a frame's motion at most (the vehicle's frames move 5–20 px)
  int first_frame = 0;                // where tracking starts
  int max_frames = 0;                 // frames tracked from there; 0: to the Recording's end
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

struct FeatureTrack {
  int first_frame = 0;
  std::vector<Eigen::Vector2d> positions;  // from first_frame on, one per frame while alive
  std::vector<TrackState> states;
};

struct TrackerRun {
  std::string tracker;
  std::vector<FeatureTrack> tracks;    // lk_nodes, active_mesh*: one per node; active_tree*: layer 0 first
  int first_layer_nodes = 0;           // tracks [0, this) are the shared node set (0 for lk)
  bool dissertation_variant = false;   // a model as the dissertation printed it, beside the repaired one
  std::map<std::string, int> rejects;  // gated measurements, by cause: forward_backward, residual, step
  double ms_per_frame = 0.0;           // wall time of the tracker itself (no image decoding)
};

// Where each feature, first seen at (frame, pixel) of the Recording, is in `frame` (nullopt:
// hidden or outside the image): the measurement `measurement: truth` gives the trackers.
struct FeatureOrigin {
  int frame = 0;
  Eigen::Vector2d pixel;
};
using TruePositions =
    std::function<std::vector<std::optional<Eigen::Vector2d>>(int frame, const std::vector<FeatureOrigin>& features)>;

// `truth` is needed (and only read) with measurement: truth.
std::vector<TrackerRun> TrackSequence(const core::CameraRecording& recording, const TrackingOptions& options, std::uint64_t seed,
                                      const TruePositions& truth = {});

// The measurement every tracker gets: Lucas–Kanade from `from` in frame a to frame b (RGB8 or
// grey), gated by options.gate (forward–backward, residual, step: a reject counted in *rejects,
// which must not be null, for the first check it fails).
std::vector<std::optional<Eigen::Vector2d>> MeasureGated(const core::Image& a, const core::Image& b,
                                                         const std::vector<Eigen::Vector2d>& from, const TrackingOptions& options,
                                                         std::map<std::string, int>* rejects);

}  // namespace grove::algos
