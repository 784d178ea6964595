#include "app/pipeline.h"

#include <cstdio>
#include <optional>
#include <utility>

#include "app/stages.h"
#include "eval/metrics_json.h"
#include "eval/realism.h"

namespace grove::app {

namespace fs = std::filesystem;

core::FrameAndClock FrameAndClockOf(const Scenario& scenario, const fs::path& run_dir) {
  const scenes::OriginOptions& o = scenario.grove.origin;
  return core::ReadFrameAndClock(
      run_dir, core::FrameAndClock{core::Geodetic{o.lat_deg, o.lon_deg, o.alt_m}, scenario.sensors.gps.utc_start_unix_s, true});
}

std::vector<algos::TimedFix> GpsTrack(const core::FrameAndClock& where, const fs::path& run_dir) {
  if (!core::Has(run_dir, core::files::kGpsFixes)) return {};
  return algos::FixesInFrame(core::ReadGpsFixes(run_dir), core::LocalFrame(where.origin), where.utc_start_unix_s);
}

namespace {

// The stages that run: enabled, with their input in the Recording.
struct StagePlan {
  bool recon = false, tracking = false, detection = false, mosaic = false, volumetry = false;
  bool camera() const { return recon || tracking || detection || mosaic; }
};

StagePlan PlanStages(const PipelineOptions& p, const fs::path& run_dir) {
  namespace files = core::files;
  const bool camera = core::Has(run_dir, files::kCameraPoses);
  StagePlan s;
  s.recon = p.reconstruct.enabled && camera;
  s.tracking = p.tracking.enabled && camera;
  s.detection = p.detection.enabled && camera;
  s.mosaic = p.mosaic.enabled && camera;
  s.volumetry = p.volumetry.enabled && core::Has(run_dir, files::kLadarScans) &&
                (core::Has(run_dir, files::kGpsFixes) || core::Has(run_dir, files::kOdometry));
  return s;
}

}  // namespace

std::vector<std::string> StageSections(const PipelineOptions& pipeline, const fs::path& run_dir) {
  const StagePlan s = PlanStages(pipeline, run_dir);
  std::vector<std::string> sections;
  for (const auto& [runs, name] :
       {std::pair{s.recon, "recon"}, std::pair{s.volumetry, "volumetry"}, std::pair{s.tracking, "tracking"},
        std::pair{s.detection, "detection"}, std::pair{s.mosaic, "mosaic"}}) {
    if (runs) sections.push_back(name);
  }
  return sections;
}

std::string RunPipeline(const Scenario& scenario, const fs::path& run_dir, Progress* progress) {
  const auto step = [&](const char* what) {
    if (progress) progress->Step(what);
  };
  std::string summary;
  char text[256];
  eval::MetricsSections sections;
  namespace files = core::files;
  const StagePlan plan = PlanStages(scenario.pipeline, run_dir);
  std::optional<CameraSide> camera;
  if (plan.camera()) {
    step("reading the camera's recording and its truth");
    camera.emplace(run_dir);
  }
  std::optional<eval::CameraConditions> conditions;
  std::optional<eval::CameraRealism> realism;
  if (camera) {
    conditions = eval::MeasureCameraConditions(camera->truth);
    sections.camera = &*conditions;
    realism = eval::MeasureCameraRealism(camera->truth);
    sections.realism_camera = &*realism;
  }
  // Read once, for the grove's realism, the tree views' and the LADAR's.
  std::vector<core::TrueCanopy> canopies;
  if (core::Has(run_dir, files::kTrueCanopies)) canopies = core::ReadTrueCanopies(run_dir);
  const bool has_fruits = core::Has(run_dir, files::kTrueFruits);
  const std::vector<core::TrueFruit> fruits = has_fruits ? core::ReadTrueFruits(run_dir) : std::vector<core::TrueFruit>();
  std::optional<eval::GroveRealism> grove_realism;
  if (core::Has(run_dir, files::kTrueCanopies) && has_fruits) {
    grove_realism = eval::MeasureGroveRealism(canopies, fruits);
    sections.realism_grove = &*grove_realism;
  }
  std::optional<eval::TreeViewRealism> tree_view_realism;
  if (core::Has(run_dir, files::kTrueTreeViews) && has_fruits) {
    step("realism: what whole-tree views show");
    tree_view_realism = eval::MeasureTreeViewRealism(run_dir, fruits);
    sections.realism_tree_views = &*tree_view_realism;
  }
  std::optional<eval::LadarRealism> ladar_realism;
  if (core::Has(run_dir, files::kTrueLadarClean) && core::Has(run_dir, files::kTrueCanopies)) {
    step("realism: the LADAR's gap fraction and LAI through each crown");
    ladar_realism = eval::MeasureLadarRealism(run_dir, std::move(canopies));
    sections.realism_ladar = &*ladar_realism;
  }
  std::optional<ReconStage> recon;
  if (plan.recon) {
    step("reconstruction: matching and triangulating the frame pairs");
    recon = Reconstruct(scenario, run_dir, *camera, progress);
    sections.recon = &recon->scores;
    if (!recon->control.empty()) sections.recon_control = &recon->control;
    if (!recon->matches.empty()) sections.recon_matches = &recon->matches;
    sections.interest_points = &recon->events;
    // Each method's headline as metrics.json has it: median and p95 error, the share over 1 in, n.
    const auto headline = [&](const char* label, const eval::ReconScore& m) {
      const auto mm = [](const std::optional<double>& e) {
        char v[32];
        if (e) std::snprintf(v, sizeof(v), "%.2f", *e * 1000.0);
        return e ? std::string(v) : std::string("n/a");
      };
      char share[32] = "n/a";
      if (m.outlier_share) std::snprintf(share, sizeof(share), "%.1f %%", 100.0 * *m.outlier_share);
      summary += std::string("; recon ") + label + " (" + m.matches + ") median " + mm(m.median_error_m) + " mm, p95 " +
                 mm(m.p95_error_m) + " mm, " + share + " over 1 in, n " + std::to_string(m.points);
    };
    headline("plucker", recon->scores.at("plucker"));
    headline("8-point RANSAC", recon->scores.at("eight_point_ransac"));
  }
  std::optional<eval::VolumetryScore> volumetry;
  if (plan.volumetry) {
    step("volumetry: the LADAR cloud, its canopies and their volumes");
    volumetry = Volumetry(scenario, run_dir);
    sections.volumetry = &*volumetry;
  }
  if (volumetry && volumetry->hedgerow) {  // a wall: per metre of row first
    for (size_t k = 0; k < volumetry->hedgerows.size(); ++k) {
      const eval::HedgerowRowSummary& h = volumetry->hedgerows[k];
      char trv[48] = "no row spacing";
      if (h.trv_m3_per_ha) std::snprintf(trv, sizeof(trv), "TRV %.0f m³/ha", *h.trv_m3_per_ha);
      std::snprintf(text, sizeof(text), "; hedgerow %zu: %.2f m long, height %.2f m, width %.2f m, cross-section %.2f m², %s", k,
                    h.length_m, h.height_m, h.width_m, h.cross_section_m2, trv);
      summary += text;
    }
  }
  if (volumetry && !volumetry->has_truth) {
    std::snprintf(text, sizeof(text), "; volumetry %d canopies (a real log: nothing to score%s)", volumetry->canopies,
                  volumetry->located ? "" : "; unlocated: no GIS layer");
    summary += text;
  } else if (volumetry) {
    std::snprintf(text, sizeof(text), "; volumetry %d canopies for %d trees (%d found, %d merged, %d split)", volumetry->canopies,
                  volumetry->trees, volumetry->trees_found, volumetry->trees_merged, volumetry->trees_split);
    summary += text;
    // The hull's signed median error and its |error|'s p95 over the fully seen, then the partly seen apart.
    const auto hull = [&](const std::map<std::string, eval::VolumeErrors>& errors, const char* which) {
      const auto e = errors.find("convex_hull");
      if (e == errors.end() || e->second.n == 0) return std::string("; no canopy ") + which;
      char part[160];
      std::snprintf(part, sizeof(part), "; %s: hull volume error median %+.1f %% (|p95| %.1f %%, n %d)", which,
                    e->second.median_pct, e->second.p95_abs_pct, e->second.n);
      return std::string(part);
    };
    summary += hull(volumetry->volume_errors, "fully seen");
    if (volumetry->scored > 0) {
      std::snprintf(text, sizeof(text), ", height error mean %.3f m (max %.3f)", volumetry->height_error_m,
                    volumetry->height_error_max_m);
      summary += text;
    }
    if (volumetry->partly_seen > 0) summary += hull(volumetry->volume_errors_partly_seen, "partly seen");
  }
  std::optional<TrackStage> tracking;
  if (plan.tracking) {
    step("tracking: every tracker over the frames");
    tracking = Track(scenario, run_dir, *camera);
    sections.tracking = &tracking->scores;
    if (!tracking->common.empty()) sections.tracking_common = &tracking->common;
    for (const auto& [tracker, t] : tracking->scores) {
      if (t.median_error_px && t.p95_error_px) {  // the median and p95, not the mean an outlier moves
        std::snprintf(text, sizeof(text), "; %s median %.2f px (p95 %.1f) over %d features", tracker.c_str(), *t.median_error_px,
                      *t.p95_error_px, t.features);
      } else {
        std::snprintf(text, sizeof(text), "; %s no visible frame over %d features", tracker.c_str(), t.features);
      }
      summary += text;
    }
  }
  std::optional<eval::DetectionReport> detection;
  if (plan.detection) {
    step("fruit detection: every detector on every frame");
    detection = Detect(scenario, run_dir, *camera);
    sections.detection = &*detection;
    const auto f1 = [&](const char* detector) {  // n/a, as the report says, where nothing was in view
      const std::optional<double>& f = detection->fruit.at(detector).at("all").f1;
      char v[32] = "n/a";
      if (f) std::snprintf(v, sizeof(v), "%.2f", *f);
      return std::string(v);
    };
    const eval::FruitDetectionScore& all = detection->fruit.at("shape").at("all");
    std::snprintf(text, sizeof(text), "; fruit F1 %s by shape (chance %s), %s by colour (chance %s), n %d visible",
                  f1("shape").c_str(), f1("chance_shape").c_str(), f1("colour").c_str(), f1("chance_colour").c_str(),
                  all.ripe.visible + all.unripe.visible);
    summary += text;
  }
  std::optional<std::map<std::string, eval::MosaicScore>> mosaic;
  if (plan.mosaic) {
    step("mosaic: the row's frames into one panorama");
    mosaic = Mosaic(scenario, run_dir, *camera);
    sections.mosaic = &*mosaic;
    for (const auto& [method, m] : *mosaic) {
      if (m.has_path) {
        std::snprintf(text, sizeof(text), "; mosaic %s path error %.1f px", method.c_str(), m.path_error_px);
      } else {
        std::snprintf(text, sizeof(text), "; mosaic %s %s", method.c_str(), m.status.c_str());
      }
      summary += text;
    }
  }
  if (sections.recon || sections.volumetry || sections.tracking || sections.detection ||
      sections.mosaic) {  // not the camera's conditions alone
    eval::WriteMetrics(sections, core::PathOf(run_dir, files::kMetrics));
  }
  return summary;
}

}  // namespace grove::app
