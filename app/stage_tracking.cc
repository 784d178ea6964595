// The tracking stage: every tracker over the frames, scored alone and on the pairs they share.
#include "app/stages.h"

#include <cstdio>
#include <optional>
#include <vector>

#include "algos/tracking/sequence_tracking.h"
#include "core/file_io.h"

namespace grove::app {
namespace {}  // namespace

TrackStage Track(const Scenario& scenario, const std::filesystem::path& run_dir, CameraSide& camera) {
  const core::CameraRecording& recording = camera.recording;
  eval::CameraTruth& truth = camera.truth;
  // measurement: truth — each feature where it truly is, where it is visible (the scorer's reference).
  std::map<std::pair<int, std::pair<double, double>>, std::optional<eval::TrueFeature>> features;
  const algos::TruePositions true_positions = [&](int frame, const std::vector<algos::FeatureOrigin>& origins) {
    std::vector<std::optional<Eigen::Vector2d>> at(origins.size());
    for (size_t i = 0; i < origins.size(); ++i) {
      const algos::FeatureOrigin& o = origins[i];
      auto [it, added] = features.try_emplace({o.frame, {o.pixel.x(), o.pixel.y()}});
      if (added) it->second = eval::TrueFeatureAt(truth, o.frame, o.pixel);
      if (!it->second) continue;
      const auto p = eval::TrueFeatureIn(truth, *it->second, frame);
      if (p && p->visible) at[i] = p->pixel;
    }
    return at;
  };
  const std::vector<algos::TrackerRun> runs =
      algos::TrackSequence(recording, scenario.pipeline.tracking, scenario.seed, true_positions);
  TrackStage stage;
  std::string timing = "tracker,ms_per_frame\n", lifetimes = "tracker,lifetime_frames\n";
  std::string by_age = "tracker,frames_since_start,mean_endpoint_error_px,samples\n";  // ages with samples only
  const auto score = [&](const std::string& name, std::vector<eval::TrackToScore> tracks,
                         const std::map<std::string, int>& rejects) {
    eval::TrackingScore& s = stage.scores[name] = eval::ScoreTracks(tracks, truth);
    s.rejects = rejects;
    for (int l : s.lifetimes) lifetimes += name + "," + std::to_string(l) + "\n";
    char line[128];
    for (size_t k = 1; k < s.error_by_age.size(); ++k) {
      if (!s.error_by_age[k]) continue;
      std::snprintf(line, sizeof(line), "%s,%zu,%.4f,%d\n", name.c_str(), k, *s.error_by_age[k], s.samples_by_age[k]);
      by_age += line;
    }
  };
  std::vector<const algos::TrackerRun*> node_runs;  // those on the shared node set
  for (const algos::TrackerRun& run : runs) {
    char line[96];
    std::snprintf(line, sizeof(line), "%s,%.3f\n", run.tracker.c_str(), run.ms_per_frame);
    timing += line;
    std::vector<eval::TrackToScore> first, upper;
    for (size_t i = 0; i < run.tracks.size(); ++i) {
      const algos::FeatureTrack& t = run.tracks[i];
      // Beyond the shared node set: the tree's upper layers (lk has no shared set, so no upper layers).
      const bool above = run.first_layer_nodes > 0 && static_cast<int>(i) >= run.first_layer_nodes;
      (above ? upper : first).push_back({t.first_frame, t.positions});
    }
    score(run.tracker, std::move(first), run.rejects);
    if (!upper.empty()) score(run.tracker + "_upper_layers", std::move(upper), {});
    if (run.first_layer_nodes > 0 && !run.dissertation_variant) node_runs.push_back(&run);
  }
  // The common pairs: node i in frame k where every node tracker has it (they start from the same
  // corners, in the same order: checked).
  if (node_runs.size() >= 2) {
    size_t nodes = static_cast<size_t>(node_runs.front()->first_layer_nodes);
    for (const algos::TrackerRun* r : node_runs) nodes = std::min(nodes, static_cast<size_t>(r->first_layer_nodes));
    bool same = true;
    for (size_t i = 0; i < nodes && same; ++i) {
      for (const algos::TrackerRun* r : node_runs)
        same = same && r->tracks[i].positions.front() == node_runs.front()->tracks[i].positions.front();
    }
    if (same) {
      for (const algos::TrackerRun* r : node_runs) {
        std::vector<eval::TrackToScore> tracks;
        for (size_t i = 0; i < nodes; ++i) {
          size_t length = r->tracks[i].positions.size();
          for (const algos::TrackerRun* other : node_runs) length = std::min(length, other->tracks[i].positions.size());
          const auto& p = r->tracks[i].positions;
          tracks.push_back({r->tracks[i].first_frame,
                            std::vector<Eigen::Vector2d>(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(length))});
        }
        stage.common[r->tracker] = eval::ScoreTracks(tracks, truth);
      }
    }
  }
  namespace files = core::files;
  core::WriteRecordingFile(run_dir, files::kTrackingTiming, timing);  // wall time: not in metrics.json
  core::WriteRecordingFile(run_dir, files::kTrackingLifetimes, lifetimes);
  core::WriteRecordingFile(run_dir, files::kTrackingErrorByAge, by_age);  // Figs 6-4, 6-14: error vs frame
  return stage;
}

}  // namespace grove::app
