// metrics.json's writer and readers (nlohmann/json through eval/json_text.h).

#include <algorithm>

#include "core/error.h"
#include "core/file_io.h"
#include "eval/metrics_json.h"
#include "eval/json_text.h"
#include "eval/camera_truth.h"
#include "eval/detection_score.h"
#include "eval/match_score.h"
#include "eval/mosaic_score.h"
#include "eval/recon_score.h"
#include "eval/tracking_score.h"
#include "eval/volumetry_score.h"

namespace grove::eval {
namespace {

void Flatten(const nlohmann::ordered_json& node, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>* out) {
  if (node.is_object() || node.is_array()) {
    size_t index = 0;
    for (auto it = node.begin(); it != node.end(); ++it, ++index) {
      const std::string key = node.is_object() ? it.key() : std::to_string(index);
      Flatten(*it, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else {
    out->emplace_back(prefix, node.is_string() ? node.get<std::string>() : node.dump());
  }
}

// A map by name (a method, a cause, an event) as a JSON object in the map's order.
template <class T>
nlohmann::ordered_json ByName(const std::map<std::string, T>& values) {
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  for (const auto& [name, x] : values) o[name] = x;
  return o;
}

// "ok", or why the volumetry measured nothing: known only once the cloud is made, so a status, not
// an error after the work.
std::string VolumetryStatus(const VolumetryScore& v) {
  return v.canopies > 0 ? "ok"
                        : "no canopy found in the LADAR's cloud (its range, dropout, path or mount keep it from the trees)";
}

// A measure, or null where nothing was measured.
nlohmann::ordered_json Value(const std::optional<double>& x) {
  return x ? nlohmann::ordered_json(*x) : nlohmann::ordered_json();
}

// A tracker's score (metrics.json's tracking sections, score.json's).
nlohmann::ordered_json TrackingJson(const TrackingScore& t) {
  nlohmann::ordered_json m;
  m["endpoint_error_px"] = Value(t.endpoint_error_px);
  m["median_error_px"] = Value(t.median_error_px);
  m["p95_error_px"] = Value(t.p95_error_px);
  m["drift_px"] = Value(t.drift_px);
  m["error_growth_px_per_frame"] = Value(t.error_growth_px_per_frame);
  m["mean_lifetime_frames"] = t.mean_lifetime_frames;
  m["features"] = t.features;
  m["no_truth"] = t.no_truth;
  m["occluded_frames"] = t.occluded_frames;
  m["held_through_occlusion"] = t.held_through_occlusion;
  if (t.occluded_frames > 0) m["held_fraction"] = static_cast<double>(t.held_through_occlusion) / t.occluded_frames;
  m["hidden_by_occluder"] = t.hidden_by_occluder;
  m["held_through_occluder"] = t.held_through_occluder;
  m["on_occluder"] = t.on_occluder;
  if (!t.rejects.empty()) m["rejects"] = ByName(t.rejects);
  return m;
}

// One volume definition's errors over a set of trees; their figures are null without a tree.
nlohmann::ordered_json VolumeErrorsJson(const VolumeErrors& e) {
  const auto v = [&](double x) { return e.n > 0 ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); };
  return {{"n", e.n},
          {"median_pct", v(e.median_pct)},
          {"median_abs_pct", v(e.median_abs_pct)},
          {"p95_abs_pct", v(e.p95_abs_pct)},
          {"max_abs_pct", v(e.max_abs_pct)},
          {"within_10pct_share", v(e.within_10pct_share)}};
}

// A detector's fruit score (metrics.json's detection section, score.json's).
nlohmann::ordered_json FruitJson(const FruitDetectionScore& f) {
  nlohmann::ordered_json m;
  m["precision"] = Value(f.precision);
  m["recall"] = Value(f.recall);
  m["f1"] = Value(f.f1);
  for (const auto& [name, c] : {std::pair{"ripe", &f.ripe}, std::pair{"unripe", &f.unripe}}) {
    m[name] = {{"visible", c->visible},
               {"matched", c->matched},
               {"precision", Value(c->precision)},
               {"recall", Value(c->recall)},
               {"f1", Value(c->f1)}};
  }
  m["frames"] = f.frames;
  m["detections"] = f.detections;
  m["matched"] = f.matched;
  m["false_positives"] = f.false_positives;
  m["ignored"] = f.ignored;
  return m;
};

nlohmann::ordered_json ParseObject(const std::string& text, const std::string& file) {
  nlohmann::ordered_json root = ParseJson(text, file, "metrics.json as 'grove run' writes it has 4");
  if (!root.is_object()) {
    throw core::InputError(core::Problem{file, 0, 0, "", "not a JSON object (metrics.json as 'grove run' writes it)"});
  }
  return root;
}

nlohmann::ordered_json ParseMetrics(const std::string& text, const std::string& file) {
  nlohmann::ordered_json root = ParseObject(text, file);
  for (auto it = root.begin(); it != root.end(); ++it) {  // each stage's section: an object of measures
    if (!it->is_object()) {
      throw core::InputError(
          core::Problem{file, 0, 0, it.key(), std::string("expected an object (a stage's section), got ") + it->type_name()});
    }
  }
  return root;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> FlattenMetrics(const std::string& text, const std::string& file) {
  std::vector<std::pair<std::string, std::string>> out;
  Flatten(ParseMetrics(text, file), "", &out);
  return out;
}

std::vector<std::pair<std::string, std::string>> FlattenJson(const std::string& text, const std::string& file) {
  std::vector<std::pair<std::string, std::string>> out;
  Flatten(ParseObject(text, file), "", &out);
  return out;
}

std::vector<std::string> MetricsTopKeys(const std::string& text, const std::string& file) {
  std::vector<std::string> keys;
  const nlohmann::ordered_json root = ParseMetrics(text, file);
  for (auto it = root.begin(); it != root.end(); ++it) keys.push_back(it.key());
  return keys;
}

void WriteMetrics(const MetricsSections& sections, const std::filesystem::path& file) {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();
  if (sections.camera) {
    const CameraConditions& c = *sections.camera;
    root["camera"] = {{"frames", c.frames},
                      {"median_canopy_range_m", Value(c.median_canopy_range_m)},
                      {"median_baseline_m", Value(c.median_baseline_m)},
                      {"parallax_deg", Value(c.parallax_deg)},
                      {"depth_per_px_m", Value(c.depth_per_px_m)}};
  }
  const auto recon = [](const std::map<std::string, ReconScore>& scores) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    const auto inches = [](const std::optional<double>& m) { return m ? Value(*m / 0.0254) : Value(std::nullopt); };
    for (const auto& [name, s] : scores) {
      nlohmann::ordered_json m;
      m["matches"] = s.matches;
      m["points"] = s.points;
      m["median_error_m"] = Value(s.median_error_m);
      m["p90_error_m"] = Value(s.p90_error_m);
      m["p95_error_m"] = Value(s.p95_error_m);
      m["outlier_share"] = Value(s.outlier_share);      // error over 1 in
      m["median_error_in"] = inches(s.median_error_m);  // for comparison with the dissertation
      m["p95_error_in"] = inches(s.p95_error_m);
      m["rms_error_m"] = Value(s.rms_error_m);
      m["trimmed_rms_error_m"] = Value(s.trimmed_rms_error_m);
      m["aligned_median_error_m"] = Value(s.aligned_median_error_m);
      m["aligned_p95_error_m"] = Value(s.aligned_p95_error_m);
      m["aligned_pairs"] = s.aligned_pairs;
      m["reprojection_first_median_px"] = Value(s.reprojection_first_median_px);
      m["reprojection_first_p95_px"] = Value(s.reprojection_first_p95_px);
      m["reprojection_second_median_px"] = Value(s.reprojection_second_median_px);
      m["reprojection_second_p95_px"] = Value(s.reprojection_second_p95_px);
      m["behind_true_camera"] = s.behind_true_camera;
      m["surface_median_error_m"] = Value(s.surface_median_error_m);
      m["surface_p95_error_m"] = Value(s.surface_p95_error_m);
      m["surface_cells"] = s.surface_cells;
      m["fruit_points"] = s.fruit_points;
      m["fruit_median_error_m"] = Value(s.fruit_median_error_m);
      m["fruits_reconstructed"] = s.fruits_reconstructed;
      m["fruit_sphere_median_error_m"] = Value(s.fruit_sphere_median_error_m);
      m["reconstructed_fraction"] = Value(s.reconstructed_fraction);
      m["median_views"] = Value(s.median_views);
      m["max_views"] = s.max_views;
      m["attempted"] = s.attempted;
      m["no_truth"] = s.no_truth;
      m["failures"] = ByName(s.failures);
      out[name] = m;
    }
    return out;
  };
  if (sections.recon) root["recon"] = recon(*sections.recon);
  if (sections.recon_control) root["recon_control"] = recon(*sections.recon_control);
  if (sections.recon_matches) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& [name, s] : *sections.recon_matches) {
      nlohmann::ordered_json m;
      m["pairs"] = s.pairs;
      m["corners"] = s.corners;
      m["matches"] = s.matches;
      m["median_error_px"] = Value(s.median_error_px);
      m["p95_error_px"] = Value(s.p95_error_px);
      m["within_1px"] = Value(s.within_1px);
      m["within_2px"] = Value(s.within_2px);
      m["within_5px"] = Value(s.within_5px);
      m["hidden"] = s.hidden;
      m["no_truth"] = s.no_truth;
      m["corners_visible"] = Value(s.corners_visible);
      m["recall_2px"] = Value(s.recall_2px);
      m["recall_cells"] = s.recall_cells;
      m["rejects"] = ByName(s.rejects);
      out[name] = m;
    }
    root["recon_matches"] = out;
  }
  if (sections.interest_points && !sections.interest_points->empty()) {
    root["interest_points"] = ByName(*sections.interest_points);
  }
  // Each method's total volume over the measured canopies.
  const auto totals = [](const VolumetryScore& v) {
    std::map<std::string, double> total;
    for (const CanopyRow& r : v.rows) {
      for (const auto& [method, x] : r.volume_m3) total[method] += x;
    }
    return total;
  };
  // What was measured, real log or simulated: the canopies' height and width as {min, median,
  // max} and each method's total volume.
  const auto measured = [&](const VolumetryScore& v, nlohmann::ordered_json& m) {
    std::vector<double> heights, widths;
    for (const CanopyRow& r : v.rows) heights.push_back(r.height_m), widths.push_back(r.width_m);
    const auto spread = [](std::vector<double> x) {
      std::sort(x.begin(), x.end());
      return nlohmann::ordered_json{{"min", x.front()}, {"median", x[x.size() / 2]}, {"max", x.back()}};
    };
    if (!heights.empty()) {
      m["height_m"] = spread(heights);
      m["width_m"] = spread(widths);
    }
    m["total_volume_m3"] = ByName(totals(v));
  };
  if (sections.volumetry && !sections.volumetry->has_truth) {  // a real log: nothing scored
    nlohmann::ordered_json m;
    m["located"] = sections.volumetry->located;  // false: no GIS layer (the log has no origin)
    m["canopies"] = sections.volumetry->canopies;
    m["status"] = VolumetryStatus(*sections.volumetry);
    measured(*sections.volumetry, m);
    root["volumetry"] = m;
  }
  if (sections.volumetry) {  // the cloud's own geometry, real log or simulated
    const CloudChecks& c = sections.volumetry->cloud;
    nlohmann::ordered_json m;
    m["ground_points"] = c.ground_points;
    m["ground_rms_m"] = Value(c.ground_rms_m);  // null: no ground return
    m["ground_tilt_deg"] = Value(c.ground_tilt_deg);
    if (c.path_above_ground_m) m["path_above_ground_m"] = *c.path_above_ground_m;
    if (c.trunks) m["trunks"] = *c.trunks;
    if (c.trunk_tilt_deg) m["trunk_tilt_deg"] = *c.trunk_tilt_deg;
    m["compared_points"] = c.compared_points;
    if (c.halves_agreement_m) m["halves_agreement_m"] = *c.halves_agreement_m;
    m["passes"] = c.passes;
    if (c.passes >= 2) m["pass_compared_points"] = c.pass_compared_points;
    if (c.pass_agreement_m) m["pass_agreement_m"] = *c.pass_agreement_m;
    root["real"] = m;
  }
  if (sections.volumetry) {  // the canopy as hedgerows, per row, as measured
    const VolumetryScore& v = *sections.volumetry;
    nlohmann::ordered_json m;
    m["structure"] = v.hedgerow ? "hedgerow" : "trees";
    m["row_spacing_m"] = Value(v.row_spacing_m);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const HedgerowRowSummary& r : v.hedgerows) {
      rows.push_back({{"length_m", r.length_m},
                      {"continuity", r.continuity},
                      {"height_m", r.height_m},
                      {"width_m", r.width_m},
                      {"cross_section_m2", r.cross_section_m2},
                      {"volume_m3", r.volume_m3},
                      {"volume_m3_per_m",
                       r.length_m > 0 ? nlohmann::ordered_json(r.volume_m3 / r.length_m) : nlohmann::ordered_json(nullptr)},
                      {"trv_m3_per_ha", Value(r.trv_m3_per_ha)}});
    }
    m["rows"] = rows;
    root["hedgerow"] = m;
  }
  if (sections.volumetry && sections.volumetry->has_truth) {
    const VolumetryScore& v = *sections.volumetry;
    nlohmann::ordered_json m;
    m["volume_error_pct"] = ByName(v.volume_error_pct);
    m["volume_error_pct_vs_hull"] = ByName(v.volume_error_pct_vs_hull);
    m["volume_error_pct_vs_envelope"] = ByName(v.volume_error_pct_vs_envelope);
    const auto errors = [](const std::map<std::string, VolumeErrors>& by_method) {
      nlohmann::ordered_json out = nlohmann::ordered_json::object();
      for (const auto& [method, e] : by_method) out[method] = VolumeErrorsJson(e);
      return out;
    };
    m["volume_errors"] = errors(v.volume_errors);  // signed median, |error| quantiles, share within ±10 %
    m["volume_errors_partly_seen"] = errors(v.volume_errors_partly_seen);
    if (v.scored > 0) {  // errors only where a canopy was scored
      m["height_error_m"] = v.height_error_m;
      m["height_error_max_m"] = v.height_error_max_m;
    }
    // The block's total against the truth's, the same definition: what a grower's block estimate
    // is worth, whatever the matching of trees.
    nlohmann::ordered_json total_error = nlohmann::ordered_json::object();
    for (const auto& [method, x] : totals(v)) {
      const double truth = SameDefinition(method, v.true_total_hull_m3, v.true_total_envelope_m3);
      total_error[method] = truth > 0 ? nlohmann::ordered_json(100.0 * (x - truth) / truth) : nlohmann::ordered_json();
    }
    m["total_volume_error_pct"] = total_error;
    m["true_total_volume_m3"] = {{"hull", v.true_total_hull_m3}, {"envelope", v.true_total_envelope_m3}};
    m["trees"] = v.trees;
    m["canopies"] = v.canopies;
    m["status"] = VolumetryStatus(v);
    m["trees_found"] = v.trees_found;
    m["trees_merged"] = v.trees_merged;
    m["trees_split"] = v.trees_split;
    m["canopies_scored"] = v.scored;            // one to one and fully seen
    m["canopies_partly_seen"] = v.partly_seen;  // one to one, scored apart
    m["path_ate_m"] = {{"raw", v.path_ate_raw_m}, {"spline", v.path_ate_spline_m}};
    m["path_fixes_scored"] = v.path_fixes_scored;
    measured(v, m);
    root["volumetry"] = m;
  }
  const auto tracking = [](const std::map<std::string, TrackingScore>& scores) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& [tracker, t] : scores) out[tracker] = TrackingJson(t);
    return out;
  };
  if (sections.tracking) root["tracking"] = tracking(*sections.tracking);
  if (sections.tracking_common) root["tracking_common"] = tracking(*sections.tracking_common);
  if (sections.detection) {
    const DetectionReport& d = *sections.detection;
    nlohmann::ordered_json m = nlohmann::ordered_json::object();
    for (const auto& [name, by_lighting] : d.fruit) {
      nlohmann::ordered_json cells = nlohmann::ordered_json::object();
      for (const auto& [lighting, f] : by_lighting) cells[lighting] = FruitJson(f);
      m[name] = cells;
    }
    m["leaf_patches_per_frame"] = d.leaf_patches_per_frame;
    m["frames"] = d.frames;
    m["segment_size_px"] = d.segment_size_px;
    nlohmann::ordered_json enhancement = nlohmann::ordered_json::object();
    for (const auto& [name, e] : d.enhancement) {
      enhancement[name] = {{"corners_per_frame", e.corners_per_frame}, {"coverage", e.coverage}};
    }
    if (!d.enhancement.empty()) m["enhancement"] = enhancement;
    root["detection"] = m;
  }
  if (sections.mosaic) {
    nlohmann::ordered_json mosaic = nlohmann::ordered_json::object();
    for (const auto& [method, s] : *sections.mosaic) {
      nlohmann::ordered_json m;
      m["status"] = s.status;
      m["frames"] = s.frames;
      m["lost_pairs"] = s.lost_pairs;
      if (s.has_path) {
        m["path_error_px"] = s.path_error_px;
        m["final_path_error_px"] = s.final_path_error_px;
        m["path_error_m"] = s.path_error_m;
        m["drift_px_per_10m"] = s.drift_px_per_10m;
        m["vertical_deviation_px_per_10m"] = s.vertical_deviation_px_per_10m;
      }
      if (s.seam_discord >= 0.0) m["seam_discord"] = s.seam_discord;
      if (method == "crop_edge_gps") m["level_deg"] = s.level_deg;
      if (s.panorama) {
        const PanoramaScore& p = *s.panorama;
        m["registration"] = p.status;
        if (p.status == "ok") {
          m["ssim"] = p.ssim;
          m["psnr_db"] = p.psnr_db;
          m["registration_landmarks"] = p.landmarks;
          m["registration_residual_px"] = p.residual_px;
          m["registration_scale"] = p.scale;
          m["registration_aspect"] = p.aspect;
          m["registration_rotation_deg"] = p.rotation_deg;
          m["registration_shear_deg"] = p.shear_deg;
          m["canopy_compared"] = p.canopy_compared;
        }
      }
      if (method == "crop_edge") m["tiles"] = s.tiles;
      mosaic[method] = m;
    }
    root["mosaic"] = mosaic;
  }
  if (sections.realism_camera) {  // last: the columns of a sweep's summary before it stay where they were
    const CameraRealism& r = *sections.realism_camera;
    root["realism"]["camera"] = {{"frames", r.frames},
                                 {"crown_views", r.crown_views},
                                 {"sky_in_crown_median", Value(r.sky_in_crown_median)},
                                 {"sky_in_crown_p95", Value(r.sky_in_crown_p95)},
                                 {"fruit_visible_per_frame_median", Value(r.fruit_visible_per_frame_median)},
                                 {"fruit_visible_per_frame_max", Value(r.fruit_visible_per_frame_max)}};
  }
  if (sections.realism_grove) {
    const GroveRealism& r = *sections.realism_grove;
    root["realism"]["grove"] = {{"trees", r.trees},
                                {"fruit_per_tree_median", Value(r.fruit_per_tree_median)},
                                {"fruit_diameter_mm_median", Value(r.fruit_diameter_mm_median)},
                                {"leaf_area_m2_median", Value(r.leaf_area_m2_median)},
                                {"lai_median", Value(r.lai_median)}};
  }
  if (sections.realism_ladar) {
    const LadarRealism& r = *sections.realism_ladar;
    root["realism"]["ladar"] = {{"beams", r.beams},
                                {"trees", r.trees},
                                {"trees_crossed", r.trees_crossed},
                                {"gap_fraction_median", Value(r.gap_fraction_median)},
                                {"gap_fraction_p95", Value(r.gap_fraction_p95)},
                                {"trees_scanned", r.trees_scanned},
                                {"lai_median", Value(r.lai_median)},
                                {"lai_true_median", Value(r.lai_true_median)},
                                {"lai_error_median_pct", Value(r.lai_error_median_pct)},
                                {"lai_error_p95_abs_pct", Value(r.lai_error_p95_abs_pct)},
                                {"voxels_seen_median", Value(r.voxels_seen_median)}};
  }
  if (sections.realism_tree_views) {
    const TreeViewRealism& r = *sections.realism_tree_views;
    root["realism"]["tree_views"] = {{"views", r.views},
                                     {"trees", r.trees},
                                     {"fruit_seen_median", Value(r.fruit_seen_median)},
                                     {"fruit_seen_max", Value(r.fruit_seen_max)},
                                     {"share_seen_one_view_median", Value(r.share_seen_one_view_median)},
                                     {"share_seen_both_views_median", Value(r.share_seen_both_views_median)}};
  }
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

void WriteDetectionResultScore(const DetectionResultScore& s, const std::filesystem::path& file) {
  const auto by_lighting = [](const std::map<std::string, FruitDetectionScore>& cells) {
    nlohmann::ordered_json m = nlohmann::ordered_json::object();
    for (const auto& [lighting, f] : cells) m[lighting] = FruitJson(f);
    return m;
  };
  nlohmann::ordered_json root;
  root["kind"] = "detections";
  root["result"] = s.result;
  root["min_score"] = s.min_score;
  root["detections"] = s.detections;
  root["not_fruit"] = s.not_fruit;
  root["detection"] = {{"outside", by_lighting(s.fruit)}, {"chance_outside", by_lighting(s.chance)}};
  if (s.coco) {
    root["coco"] = {{"ap", Value(s.coco->ap)},
                    {"ap50", Value(s.coco->ap50)},
                    {"ap75", Value(s.coco->ap75)},
                    {"truths", s.coco->truths},
                    {"detections", s.coco->detections}};
  } else {
    root["coco"] = nullptr;  // points: COCO's AP is of boxes
  }
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

void WriteCloudResultScore(const CloudResultScore& s, const std::filesystem::path& file) {
  nlohmann::ordered_json root;
  root["kind"] = "points";
  root["result"] = s.result;
  root["spacing_m"] = s.spacing_m;
  root["max_depth_m"] = s.max_depth_m;
  root["surface_samples"] = s.surface_samples;
  nlohmann::ordered_json clouds = nlohmann::ordered_json::object();
  for (const auto& [name, c] : s.clouds) {
    clouds[name] = {{"points", c.points},
                    {"outside", c.outside},
                    {"accuracy_median_m", Value(c.accuracy_median_m)},
                    {"accuracy_p95_m", Value(c.accuracy_p95_m)},
                    {"over_1in_share", Value(c.over_1in_share)},
                    {"precision_5mm", Value(c.precision_5mm)},
                    {"completeness_5mm", Value(c.recall_5mm)},
                    {"f_5mm", Value(c.f_5mm)},
                    {"precision_1in", Value(c.precision_1in)},
                    {"completeness_1in", Value(c.recall_1in)},
                    {"f_1in", Value(c.f_1in)}};
  }
  root["points"] = clouds;
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

void WriteTrajectoryResultScore(const TrajectoryResultScore& s, const std::filesystem::path& file) {
  const auto stats = [](const ErrorStats& e) {
    return nlohmann::ordered_json{{"n", e.n},
                                  {"rmse", Value(e.rmse)},
                                  {"mean", Value(e.mean)},
                                  {"median", Value(e.median)},
                                  {"p95", Value(e.p95)},
                                  {"max", Value(e.max)},
                                  {"std", Value(e.stddev)}};
  };
  const auto aligned = [&](const AlignedTrajectoryScore& a) {
    return nlohmann::ordered_json{{"scale", Value(a.scale)},
                                  {"ate_m", stats(a.ate_m)},
                                  {"ate_deg", stats(a.ate_deg)},
                                  {"rpe_m", stats(a.rpe_m)},
                                  {"rpe_deg", stats(a.rpe_deg)}};
  };
  nlohmann::ordered_json root;
  root["kind"] = "trajectory";
  root["result"] = s.result;
  root["reference"] = s.reference;
  root["max_dt_s"] = s.max_dt_s;
  root["estimated"] = s.score.estimated;
  root["associated"] = s.score.associated;
  root["trajectory"] = {{"se3", aligned(s.score.se3)}, {"sim3", aligned(s.score.sim3)}};
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

void WriteVolumeResultScore(const VolumeResultScore& s, const std::filesystem::path& file) {
  const auto set = [&](const VolumeSet& v) {
    nlohmann::ordered_json errors = nlohmann::ordered_json::object();
    for (const auto& [column, e] : v.errors) {
      const auto row = s.rows.find(column);
      errors[row == s.rows.end() ? column : row->second] = VolumeErrorsJson(e);
    }
    errors[s.mean_tree_row] = VolumeErrorsJson(v.mean_tree);
    return nlohmann::ordered_json{{"trees", v.trees}, {"volumes", errors}};
  };
  const TreeVolumeScore& t = s.score;
  nlohmann::ordered_json root;
  root["kind"] = "volumes";
  root["result"] = s.result;
  root["against"] = t.against == TrueVolume::kEnvelope ? "envelope" : "hull";
  root["trees"] = t.trees;
  root["estimates"] = t.estimates;
  root["one_to_one"] = t.one_to_one;
  root["unplaced"] = t.unplaced;
  root["shared_trees"] = t.shared_trees;
  root["missed_trees"] = t.missed_trees;
  root["all"] = set(t.all);
  if (t.height) {
    root["height"] = {{"n", t.height->n},
                      {"median_m", t.height->median_m},
                      {"median_abs_m", t.height->median_abs_m},
                      {"p95_abs_m", t.height->p95_abs_m}};
  } else {
    root["height"] = nullptr;  // not estimated
  }
  root["beside_built_in"] = t.beside_built_in ? set(*t.beside_built_in) : nlohmann::ordered_json();
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

void WriteTrackResultScore(const TrackResultScore& s, const std::filesystem::path& file) {
  nlohmann::ordered_json root;
  root["kind"] = "tracks";
  root["result"] = s.result;
  root["tracks"] = s.tracks;
  root["positions"] = s.positions;
  root["tracking"] = {{s.row, TrackingJson(s.score)}, {s.stationary_row, TrackingJson(s.stationary)}};
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

}  // namespace grove::eval
