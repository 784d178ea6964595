// Trackers run over a camera Recording's frames (what the dissertation left as future work):
// pyramidal Lucas–Kanade with the ch. 6/8 feature management (lost and edge-bound features
// deleted, new ones added farthest from the rest to keep the count), and the active mesh and the
// multilayered active tree fed by Lucas–Kanade's measurements. Measurement noise and per-frame dropout are experiment knobs
// applied to the trackers' inputs.
#pragma once

#include <Eigen/Core>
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
  std::string trackers = "all";  // all, lk, active_mesh or active_tree
  int tree_layers = 3;           // active_tree: pyramid layers
  int features = 300;          // Harris corners kept (and, for lk, topped up to)
  bool mask_sky = true;        // no corners on or beside the sky (their surface is unknown)
  double noise_px = 0.0;       // Gaussian noise on every measurement (σ, px)
  double dropout = 0.0;        // probability that a feature is not measured in a frame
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
  std::vector<FeatureTrack> tracks;
  double ms_per_frame = 0.0;  // wall time of the tracker itself (no image decoding)
};

std::vector<TrackerRun> TrackSequence(const core::CameraRecording& recording, const TrackingOptions& options,
                                      std::uint64_t seed);

}  // namespace grove::algos
