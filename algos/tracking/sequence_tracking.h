// Trackers run over a camera Recording's frames (what the dissertation left as future work):
// pyramidal Lucas–Kanade with the ch. 6/8 feature management (lost and edge-bound features
// deleted, new ones added farthest from the rest to keep the count); and, on one fixed node set
// (frame 0's corners), Lucas–Kanade alone (lk_nodes), the active mesh and the multilayered active
// tree (whose first layer is that set), all fed by the same gated Lucas–Kanade measurement: a
// measurement that does not track back to within max_forward_backward_px, or that moves farther
// than max_step_px, is rejected (counted per tracker and cause). Measurement noise and per-frame
// dropout are experiment knobs applied to the trackers' inputs.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algos/tracking/active_mesh.h"
#include "algos/tracking/active_tree.h"
#include "core/config.h"
#include "core/recording.h"

namespace grove::algos {

struct TrackingOptions {
  bool enabled = false;
  std::string trackers = "all";  // all, lk, lk_nodes, active_mesh or active_tree
  int tree_layers = 3;           // active_tree: pyramid layers
  int features = 300;          // Harris corners kept (and, for lk, topped up to)
  bool mask_sky = true;        // no corners on or beside the sky (their surface is unknown)
  double noise_px = 0.0;       // Gaussian noise on every measurement (σ, px)
  double dropout = 0.0;        // probability that a feature is not measured in a frame
  bool gate = true;            // the measurement's forward–backward and step checks
  double max_forward_backward_px = 1.0;
  double max_step_px = 40.0;   // a frame's motion at most (the vehicle's frames move 5–20 px)
  int first_frame = 0;         // where tracking starts
  int max_frames = 0;          // frames tracked from there; 0: to the Recording's end
  void Visit(core::FieldVisitor& v);
};

struct FeatureTrack {
  int first_frame = 0;
  std::vector<Eigen::Vector2d> positions;  // from first_frame on, one per frame while alive
  std::vector<TrackState> states;
};

struct TrackerRun {
  std::string tracker;
  std::vector<FeatureTrack> tracks;  // lk_nodes, active_mesh: one per node; active_tree: layer 0 first
  int first_layer_nodes = 0;         // tracks [0, this) are the shared node set (0 for lk)
  std::map<std::string, int> rejects;  // gated measurements, by cause: forward_backward, step
  double ms_per_frame = 0.0;  // wall time of the tracker itself (no image decoding)
};

std::vector<TrackerRun> TrackSequence(const core::CameraRecording& recording, const TrackingOptions& options,
                                      std::uint64_t seed);

// The measurement every tracker gets: Lucas–Kanade from `from` in frame a to frame b (RGB8 or
// grey), gated by options.gate (forward–backward, step); rejects counted by cause.
std::vector<std::optional<Eigen::Vector2d>> MeasureGated(const core::Image& a, const core::Image& b,
                                                         const std::vector<Eigen::Vector2d>& from, const TrackingOptions& options,
                                                         std::map<std::string, int>* rejects);

}  // namespace grove::algos
