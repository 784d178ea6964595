#include "algos/tracking/sequence_tracking.h"

#include <array>
#include <cmath>
#include <chrono>
#include <map>
#include <optional>
#include <type_traits>

#include "algos/features/matching.h"
#include "algos/recon/interest_points.h"
#include "core/error.h"
#include "core/png.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

using Clock = std::chrono::steady_clock;

// The experiment's view of a measurement: dropped, or with noise (σ = noise_scale · noise_px).
std::optional<Eigen::Vector2d> Perturb(const std::optional<Eigen::Vector2d>& m, const TrackingOptions& o, core::Rng& rng,
                                       double noise_scale = 1.0) {
  const double u = rng.Uniform();
  const Eigen::Vector2d n = core::NormalVector2(rng);
  if (!m || u < o.dropout) return std::nullopt;
  return o.noise_px > 0 ? std::optional<Eigen::Vector2d>(*m + noise_scale * o.noise_px * n) : m;
}

// What every tracker measures from frame k − 1 to frame k (indices into the loaded frames; the
// Recording's are `first` on): gated Lucas–Kanade from where the tracker has each feature, or
// the features' true positions.
class Measurement {
 public:
  Measurement(const std::vector<core::Image>& frames, const TrackingOptions& o, const TruePositions& truth)
      : frames_(frames), o_(o), truth_(truth) {}
  bool gated() const { return o_.measurement == MeasurementSource::kLk && o_.gate; }
  std::vector<std::optional<Eigen::Vector2d>> operator()(size_t k, const std::vector<Eigen::Vector2d>& from,
                                                         const std::vector<FeatureOrigin>& origins,
                                                         std::map<std::string, int>* rejects) const {
    if (o_.measurement == MeasurementSource::kTruth) return truth_(o_.first_frame + static_cast<int>(k), origins);
    return MeasureGated(frames_[k - 1], frames_[k], from, o_, rejects);
  }

 private:
  const std::vector<core::Image>& frames_;
  const TrackingOptions& o_;
  const TruePositions& truth_;
};

std::map<std::string, int> NoRejects(const Measurement& m) {
  if (!m.gated()) return {};
  return {{"forward_backward", 0}, {"residual", 0}, {"step", 0}};
}

// Lucas–Kanade alone on a fixed node set: a node goes where it is measured, and is lost where
// it is not (there is no model to hold it).
class MeasuredOnly {
 public:
  explicit MeasuredOnly(const std::vector<Eigen::Vector2d>& start)
      : positions_(start), states_(start.size(), TrackState::kTracked) {}
  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }
  const std::vector<TrackState>& states() const { return states_; }
  void Step(const std::vector<std::optional<Eigen::Vector2d>>& measured) {
    for (size_t i = 0; i < positions_.size(); ++i) {
      if (measured[i]) {
        positions_[i] = *measured[i];
      } else {
        states_[i] = TrackState::kLost;
      }
    }
  }

 private:
  std::vector<Eigen::Vector2d> positions_;
  std::vector<TrackState> states_;
};

bool Inside(const Eigen::Vector2d& p, const core::CameraModel& c) {
  return p.x() >= 0 && p.y() >= 0 && p.x() <= c.width - 1.0 && p.y() <= c.height - 1.0;
}

TrackerRun TrackLk(const std::vector<core::Image>& frames, const core::CameraModel& camera, const TrackingOptions& o,
                   const Measurement& measure, std::uint64_t seed) {
  TrackerRun run{"lk", {}, 0, false, NoRejects(measure), 0.0};
  MatchingOptions matching;
  matching.max_features = o.features;
  matching.mask_sky = o.mask_sky;
  InterestPointOptions io;
  io.width = camera.width, io.height = camera.height, io.target_points = o.features;
  InterestPointManager manager(io);
  std::map<int, size_t> track_of;  // manager id → track
  double seconds = 0.0;
  const auto add = [&](int frame, const std::vector<int>& ids) {
    for (int id : ids) {
      track_of[id] = run.tracks.size();
      run.tracks.push_back({frame, {manager.interest_points().at(id).pixel}, {TrackState::kTracked}});
    }
  };
  auto t0 = Clock::now();
  add(0, manager.Select(0, DetectCorners(frames[0], matching)));
  seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  for (size_t k = 1; k < frames.size(); ++k) {
    core::Rng rng = core::Rng::Stream(seed, "algos.tracking.lk", k);
    t0 = Clock::now();
    std::vector<int> ids;
    std::vector<Eigen::Vector2d> from;
    std::vector<FeatureOrigin> origins;
    for (const auto& [id, p] : manager.interest_points()) {
      const FeatureTrack& t = run.tracks[track_of.at(id)];
      ids.push_back(id), from.push_back(p.pixel), origins.push_back({o.first_frame + t.first_frame, t.positions.front()});
    }
    const auto to = measure(k, from, origins, &run.rejects);
    std::map<int, Eigen::Vector2d> tracked;
    for (size_t i = 0; i < ids.size(); ++i) {
      const auto m = Perturb(to[i], o, rng);
      if (m) tracked[ids[i]] = *m;
    }
    manager.Track(static_cast<int>(k), tracked);
    for (const auto& [id, p] : manager.interest_points()) {
      FeatureTrack& t = run.tracks[track_of.at(id)];
      t.positions.push_back(p.pixel), t.states.push_back(TrackState::kTracked);
    }
    add(static_cast<int>(k), manager.Select(static_cast<int>(k), DetectCorners(frames[k], matching)));
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  run.ms_per_frame = frames.size() > 1 ? 1000.0 * seconds / static_cast<double>(frames.size() - 1) : 0.0;
  return run;
}

// How a node tracker's model is set up: the mesh's α, the tree's noise per layer.
struct NodeVariant {
  std::string name;
  bool dissertation = false;  // a dissertation variant beside the repaired model
  MeshAlpha alpha = MeshAlpha::kNormalised;
  bool per_layer_noise = false;
};

// A fixed node set moved by `Model` (ActiveMesh or ActiveTree) from the measurements.
template <class Model>
TrackerRun TrackNodes(const NodeVariant& variant, const std::vector<core::Image>& frames, const core::CameraModel& camera,
                      const TrackingOptions& o, const Measurement& measure, std::uint64_t seed) {
  const std::string& name = variant.name;
  TrackerRun run{name, {}, 0, variant.dissertation, NoRejects(measure), 0.0};
  MatchingOptions matching;
  matching.max_features = o.features;
  matching.mask_sky = o.mask_sky;
  auto t0 = Clock::now();
  std::vector<Eigen::Vector2d> start;
  std::optional<Model> model;
  if constexpr (std::is_same_v<Model, ActiveTree>) {
    const auto layers = PyramidCorners(frames[0], matching, o.tree_layers);
    for (const auto& l : layers) start.insert(start.end(), l.begin(), l.end());
    model.emplace(layers);
    run.first_layer_nodes = layers.empty() ? 0 : static_cast<int>(layers[0].size());
  } else {
    start = DetectCorners(frames[0], matching);
    if constexpr (std::is_same_v<Model, ActiveMesh>) {
      model.emplace(start, ActiveMeshOptions{.alpha = variant.alpha});
    } else {
      model.emplace(start);
    }
    run.first_layer_nodes = static_cast<int>(start.size());
  }
  std::vector<double> noise_scale(start.size(), 1.0);  // σ / 2^l on the tree's layer l (per_layer_noise)
  if constexpr (std::is_same_v<Model, ActiveTree>) {
    for (size_t i = 0; i < start.size() && variant.per_layer_noise; ++i) noise_scale[i] = std::ldexp(1.0, -model->layers()[i]);
  }
  std::vector<FeatureOrigin> origins;
  for (const Eigen::Vector2d& p : start) origins.push_back({o.first_frame, p});
  double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  for (const Eigen::Vector2d& p : start) run.tracks.push_back({0, {p}, {TrackState::kTracked}});
  std::vector<char> alive(start.size(), 1);
  for (size_t k = 1; k < frames.size(); ++k) {
    core::Rng rng = core::Rng::Stream(seed, "algos.tracking." + name, k);
    t0 = Clock::now();
    // Lucas–Kanade measures every node from where the model put it (or the truth where it is).
    const auto to = measure(k, model->positions(), origins, &run.rejects);
    std::vector<std::optional<Eigen::Vector2d>> measured(start.size());
    for (size_t i = 0; i < start.size(); ++i) measured[i] = alive[i] ? Perturb(to[i], o, rng, noise_scale[i]) : std::nullopt;
    model->Step(measured);
    for (size_t i = 0; i < start.size(); ++i) {
      if (!alive[i]) continue;
      const Eigen::Vector2d& p = model->positions()[i];
      if (model->states()[i] == TrackState::kLost || !Inside(p, camera)) {
        alive[i] = 0;
        continue;
      }
      run.tracks[i].positions.push_back(p), run.tracks[i].states.push_back(model->states()[i]);
    }
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  run.ms_per_frame = frames.size() > 1 ? 1000.0 * seconds / static_cast<double>(frames.size() - 1) : 0.0;
  return run;
}

}  // namespace

std::vector<std::optional<Eigen::Vector2d>> MeasureGated(const core::Image& a, const core::Image& b,
                                                         const std::vector<Eigen::Vector2d>& from, const TrackingOptions& o,
                                                         std::map<std::string, int>* rejects) {
  const MatchingOptions lk;  // TrackPoints reads only its Lucas–Kanade window
  std::vector<double> residual;
  std::vector<std::optional<Eigen::Vector2d>> to = TrackPoints(a, b, from, lk, &residual);
  if (!o.gate) return to;
  std::vector<Eigen::Vector2d> forward;
  std::vector<size_t> index;
  for (size_t i = 0; i < to.size(); ++i) {
    if (to[i]) forward.push_back(*to[i]), index.push_back(i);
  }
  const auto back = TrackPoints(b, a, forward, lk);
  for (size_t j = 0; j < index.size(); ++j) {
    const size_t i = index[j];
    if (!back[j] || (*back[j] - from[i]).norm() > o.max_forward_backward_px) {
      ++(*rejects)["forward_backward"], to[i].reset();
    } else if (o.max_residual > 0 && !(residual[i] <= o.max_residual)) {
      ++(*rejects)["residual"], to[i].reset();
    } else if ((*to[i] - from[i]).norm() > o.max_step_px) {
      ++(*rejects)["step"], to[i].reset();
    }
  }
  return to;
}

void TrackingOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Choice("trackers", trackers);
  v.Integer("features", features, 3, 100000);
  v.Boolean("mask_sky", mask_sky);
  v.Integer("tree_layers", tree_layers, 1, 6);
  v.Real("noise_px", noise_px, 0.0, 100.0);
  v.Choice("tree_noise", tree_noise);
  v.Choice("mesh_alpha", mesh_alpha);
  v.Choice("measurement", measurement);
  v.Real("dropout", dropout, 0.0, 1.0);
  v.Boolean("gate", gate);
  v.Real("max_forward_backward_px", max_forward_backward_px, 0.01, 100.0);
  v.Real("max_residual", max_residual, 0.0, 255.0);
  v.Real("max_step_px", max_step_px, 0.1, 10000.0);
  v.Integer("first_frame", first_frame, 0, 1000000);
  v.Integer("max_frames", max_frames, 0, 1000000);
}

void TrackingOptions::Validate() const {
  core::ValidateOptions(*this, "pipeline.tracking");
}

std::vector<TrackerRun> TrackSequence(const core::CameraRecording& rec, const TrackingOptions& o, std::uint64_t seed,
                                      const TruePositions& truth) {
  o.Validate();
  if (o.measurement == MeasurementSource::kTruth && !truth) {
    throw core::InputError(core::Problem{"", 0, 0, "pipeline.tracking.measurement",
                                         "measurement: truth needs the Recording's truth/ (depth, ids and poses)"});
  }
  const std::vector<core::Image> frames = core::LoadFrames(rec, o.first_frame, o.max_frames);
  std::vector<TrackerRun> runs;
  if (frames.empty()) return runs;
  const Measurement measure(frames, o, truth);
  const auto wanted = [&](TrackerSet tracker) { return o.trackers == TrackerSet::kAll || o.trackers == tracker; };
  if (wanted(TrackerSet::kLk)) runs.push_back(TrackLk(frames, rec.intrinsics, o, measure, seed));
  if (wanted(TrackerSet::kLkNodes)) {
    runs.push_back(TrackNodes<MeasuredOnly>({"lk_nodes"}, frames, rec.intrinsics, o, measure, seed));
  }
  if (wanted(TrackerSet::kActiveMesh)) {
    const bool both = o.mesh_alpha == MeshAlphaRuns::kBoth;
    if (o.mesh_alpha != MeshAlphaRuns::kAsPrinted) {
      runs.push_back(TrackNodes<ActiveMesh>({"active_mesh"}, frames, rec.intrinsics, o, measure, seed));
    }
    if (o.mesh_alpha != MeshAlphaRuns::kNormalised) {
      const NodeVariant printed{both ? "active_mesh_as_printed" : "active_mesh", both, MeshAlpha::kAsPrinted};
      runs.push_back(TrackNodes<ActiveMesh>(printed, frames, rec.intrinsics, o, measure, seed));
    }
  }
  if (wanted(TrackerSet::kActiveTree)) {
    const bool both = o.tree_noise == TreeNoiseRuns::kBoth;
    if (o.tree_noise != TreeNoiseRuns::kPerLayer) {
      runs.push_back(TrackNodes<ActiveTree>({"active_tree"}, frames, rec.intrinsics, o, measure, seed));
    }
    if (o.tree_noise != TreeNoiseRuns::kEqual) {
      const NodeVariant printed{both ? "active_tree_per_layer_noise" : "active_tree", both, MeshAlpha::kNormalised, true};
      runs.push_back(TrackNodes<ActiveTree>(printed, frames, rec.intrinsics, o, measure, seed));
    }
  }
  for (TrackerRun& run : runs) {
    for (FeatureTrack& t : run.tracks) t.first_frame += o.first_frame;  // the Recording's frame numbers
  }
  return runs;
}

}  // namespace grove::algos
