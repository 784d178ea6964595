#include "eval/tracking_score.h"

#include <algorithm>
#include <cmath>

#include "core/ids.h"
#include "core/statistics.h"
#include "eval/camera_truth.h"

namespace grove::eval {

std::optional<TrueFeature> TrueFeatureAt(CameraTruth& truth, int frame, const Eigen::Vector2d& pixel) {
  const auto surface = truth.FrontSurfaceNear(frame, pixel);
  if (!surface) return std::nullopt;
  // The feature's own sub-pixel position, at the depth of the surface it lies on (the front-most
  // within a pixel), not that neighbour pixel's centre.
  const core::Rigid3d& pose = truth.WorldFromCamera(frame);
  const auto ray = truth.camera().BackProject(pixel);
  const double depth = (pose.Inverse() * surface->world).z();
  if (!ray || ray->z() <= 0.0 || !(depth > 0.0)) return std::nullopt;
  return TrueFeature{frame, pose * (*ray * (depth / ray->z())), surface->id};
}

std::optional<TrueProjection> TrueFeatureIn(CameraTruth& truth, const TrueFeature& f, int frame) {
  if (frame < 0 || frame >= truth.frames()) return std::nullopt;
  return ProjectTrue(truth, truth.Carry(f.world, f.id, f.first_frame, frame), frame);
}

TrackingScore ScoreTracks(const std::vector<TrackToScore>& tracks, CameraTruth& truth) {
  TrackingScore s;
  std::vector<double> errors, ages, age_sum;
  std::vector<int> age_count;
  double drift = 0.0, lifetime = 0.0;
  int drifts = 0;
  for (const TrackToScore& t : tracks) {
    if (t.positions.empty()) continue;
    const auto feature = TrueFeatureAt(truth, t.first_frame, t.positions.front());
    if (!feature) {
      ++s.no_truth;
      continue;
    }
    ++s.features;
    s.on_occluder += core::ClassOfId(feature->id) == core::IdClass::kOccluder;
    s.lifetimes.push_back(static_cast<int>(t.positions.size()));
    lifetime += static_cast<double>(t.positions.size());
    double last = -1.0;
    for (size_t k = 1; k < t.positions.size(); ++k) {
      const int frame = t.first_frame + static_cast<int>(k);
      if (frame >= truth.frames()) break;
      const auto p = TrueFeatureIn(truth, *feature, frame);
      if (!p) continue;
      const double e = (t.positions[k] - p->pixel).norm();
      if (p->visible) {
        errors.push_back(std::isfinite(e) ? e : 1e9), ages.push_back(static_cast<double>(k));
        last = errors.back();
        if (age_sum.size() <= k) age_sum.resize(k + 1, 0.0), age_count.resize(k + 1, 0);
        age_sum[k] += last, ++age_count[k];
      } else {
        ++s.occluded_frames;
        s.held_through_occlusion += e <= 3.0;
        if (core::ClassOfId(truth.IdAt(frame, p->pixel)) == core::IdClass::kOccluder) {
          ++s.hidden_by_occluder;
          s.held_through_occluder += e <= 3.0;
        }
      }
    }
    if (last >= 0) drift += last, ++drifts;
  }
  if (!errors.empty()) {
    double sum = 0.0;
    for (double e : errors) sum += e;
    s.endpoint_error_px = sum / static_cast<double>(errors.size());
  }
  s.median_error_px = core::TryQuantile(errors, 0.5);
  s.p95_error_px = core::TryQuantile(errors, 0.95);
  if (drifts) s.drift_px = drift / drifts;
  s.error_growth_px_per_frame = core::TrySlope(ages, errors);
  for (size_t k = 0; k < age_sum.size(); ++k) {
    s.error_by_age.push_back(age_count[k] ? std::optional<double>(age_sum[k] / age_count[k]) : std::nullopt);
    s.samples_by_age.push_back(age_count[k]);
  }
  s.mean_lifetime_frames = s.features ? lifetime / s.features : 0.0;
  return s;
}

}  // namespace grove::eval
