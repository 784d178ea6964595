#include "app/pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "app/gis_layers.h"
#include "algos/detection/enhancement.h"
#include "algos/detection/fruit_detection.h"
#include "algos/features/matching.h"
#include "algos/mosaic/sequence_mosaic.h"
#include "algos/recon/surface_grid.h"
#include "algos/tracking/sequence_tracking.h"
#include "algos/volumetry/gis.h"
#include "algos/volumetry/hedgerow.h"
#include "algos/volumetry/volumetry.h"
#include "core/file_io.h"
#include "core/nmea.h"
#include "core/ply.h"
#include "core/recording.h"
#include "eval/camera_truth.h"
#include "eval/detection_score.h"
#include "eval/match_score.h"
#include "eval/metrics_json.h"
#include "eval/mosaic_score.h"
#include "eval/recon_score.h"
#include "eval/tracking_score.h"
#include "eval/volumetry_score.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

// The camera side of a Recording, read once for every camera stage: what the robot logged, and
// the truth (depth and ids, loaded per frame on first use) that scores them.
struct CameraSide {
  explicit CameraSide(const fs::path& run_dir) : recording(core::LoadCameraRecording(run_dir)), truth(run_dir) {}
  core::CameraRecording recording;
  eval::CameraTruth truth;
};

struct TrackStage {
  std::map<std::string, eval::TrackingScore> scores, common;  // common: on the pairs every node tracker holds
};

struct ReconStage {
  std::map<std::string, eval::ReconScore> scores, control;  // control: on the truth matches
  std::map<std::string, eval::MatchScore> matches;          // each front end scored on its own
  std::map<std::string, int> events;
};

// Pixels on a grid, each matched by the true geometry instead of a front end.
algos::PairMatcher TruthMatcher(const core::CameraModel& camera, int step, eval::CameraTruth& truth) {
  std::vector<Eigen::Vector2d> grid;
  for (int v = step / 2; v < camera.height; v += step) {
    for (int u = step / 2; u < camera.width; u += step) grid.emplace_back(u, v);
  }
  return [&truth, grid](int k, const core::Image&, const core::Image&) { return eval::TrueMatches(truth, k, grid); };
}

ReconStage Reconstruct(const Scenario& scenario, const fs::path& run_dir, CameraSide& camera, Progress* progress) {
  const algos::ReconstructOptions& options = scenario.pipeline.reconstruct;
  const core::CameraRecording& recording = camera.recording;
  eval::CameraTruth& truth = camera.truth;
  const algos::PairMatcher truth_matcher = TruthMatcher(recording.intrinsics, options.truth_grid_px, truth);
  ReconStage stage;
  const algos::Reconstruction r =
      algos::ReconstructPairs(recording, options, scenario.seed, options.features == "truth" ? truth_matcher : algos::PairMatcher{},
                              [&](int done, int total) {
                                if (progress) progress->Update("reconstruction: frame pairs", done, total);
                              });
  stage.events = r.interest_point_events;
  stage.scores = eval::ScoreReconstruction(r.methods, truth);
  for (const auto& [name, pairs] : r.front_ends) {
    if (name == "truth") continue;  // exact by construction
    std::vector<eval::PairMatchesToScore> scored;
    for (const algos::FrontEndPair& p : pairs) scored.push_back({p.frame, p.corners, p.matches});
    eval::MatchScore& m = stage.matches[name] = eval::ScoreMatches(scored, truth, options.truth_grid_px);
    for (const algos::FrontEndPair& p : pairs) {
      for (const auto& [cause, n] : p.rejects) m.rejects[cause] += n;
    }
  }
  if (options.truth_control) {
    algos::ReconstructOptions control = options;
    control.features = "truth";
    control.manage_points = false;
    control.tracks = false;  // the truth matcher gives pairs, not chains: no track control (yet)
    const algos::Reconstruction c = algos::ReconstructPairs(recording, control, scenario.seed, truth_matcher, [&](int done, int total) {
      if (progress) progress->Update("reconstruction: truth-control pairs", done, total);
    });
    stage.control = eval::ScoreReconstruction(c.methods, truth);
  }
  fs::create_directories(run_dir / "recon");
  eval::WriteReconVertices(stage.scores, run_dir / "recon/vertices.csv");
  for (const auto& [method, result] : r.methods) {
    if (result.surface.nu == 0) continue;
    std::vector<Eigen::Vector3d> vertices;
    const auto triangles = algos::GridTriangles(result.surface, &vertices);
    core::WritePlyMesh(run_dir / "recon" / ("surface_" + method + ".ply"), vertices, triangles);
  }
  return stage;
}

// The planting map a grower would have: the scenario's nominal grid, without the jitter.
std::vector<Eigen::Vector2d> PlantingMap(const scenes::GroveOptions& g) {
  std::vector<Eigen::Vector2d> trees;
  for (int row = 0; row < g.rows; ++row) {
    for (int i = 0; i < g.trees_per_row; ++i) trees.emplace_back(i * g.tree_spacing_m, row * g.row_spacing_m);
  }
  return trees;
}

// Where a run's local frame sits on the Earth and when its clock starts: an imported log's
// (import.yaml; a log without an origin is unlocated), else the scenario's.
struct FrameAndClock {
  core::Geodetic origin;
  double utc_start_unix_s = 0.0;
  bool located = true;
};

FrameAndClock FrameAndClockOf(const Scenario& scenario, const fs::path& run_dir) {
  const scenes::OriginOptions& o = scenario.grove.origin;
  FrameAndClock out{core::Geodetic{o.lat_deg, o.lon_deg, o.alt_m}, scenario.sensors.gps.utc_start_unix_s, true};
  const fs::path file = run_dir / "import.yaml";
  if (!fs::exists(file)) return out;
  try {
    const YAML::Node n = YAML::Load(core::ReadFile(file));
    out.located = static_cast<bool>(n["origin"]);
    if (n["origin"]) out.origin = {n["origin"]["lat_deg"].as<double>(), n["origin"]["lon_deg"].as<double>(), n["origin"]["alt_m"].as<double>()};
    if (n["utc_start_unix_s"]) out.utc_start_unix_s = n["utc_start_unix_s"].as<double>();
  } catch (const YAML::Exception& e) {
    throw core::InputError(core::Problem{file.string(), e.mark.line + 1, e.mark.column + 1, "", "malformed: " + e.msg});
  }
  return out;
}

// odometry/positions.csv (t_s, x_m, y_m, z_m in the local frame): a log's positions instead of GPS.
std::vector<algos::TimedFix> OdometryFixes(const fs::path& file) {
  std::vector<algos::TimedFix> fixes;
  const std::string text = core::ReadFile(file);
  core::LineCursor lines(text);
  std::string_view line;
  while (lines.Next(&line)) {
    if (lines.number() == 1 || line.empty()) continue;  // the header
    algos::TimedFix f;
    if (std::sscanf(std::string(line).c_str(), "%lf,%lf,%lf,%lf", &f.t_s, &f.enu.x(), &f.enu.y(), &f.enu.z()) != 4 ||
        !std::isfinite(f.t_s) || !f.enu.allFinite()) {
      throw core::InputError(core::Problem{file.string(), lines.number(), 1, "", "expected four finite numbers t_s,x_m,y_m,z_m"});
    }
    fixes.push_back(f);
  }
  return fixes;
}

// The GIS layers (a located run only: an unlocated log would land at the scenario's default
// origin): canopies.geojson, canopy_volume.tif (m³ per cell) and volume_variability.tif (Fig 9-17).
void WriteGisLayers(const algos::VolumetryResult& r, const eval::VolumetryScore& score, const core::LocalFrame& frame,
                    double cell_m, const fs::path& dir) {
  std::vector<CanopyFeature> features;
  std::vector<std::vector<Eigen::Vector3d>> hulls;
  std::vector<Eigen::Vector2d> at;
  std::vector<double> volumes;
  for (size_t c = 0; c < r.canopies.size(); ++c) {
    const algos::CanopyMeasure& m = r.canopies[c].measure;
    CanopyFeature f;
    f.canopy = static_cast<int>(c);
    f.x_m = m.centroid.x(), f.y_m = m.centroid.y();
    f.convex_hull_m3 = m.convex_hull_m3, f.delaunay_m3 = m.delaunay_m3, f.alpha_shape_m3 = m.alpha_shape_m3;
    f.height_m = m.height_m, f.width_m = m.width_m, f.points = m.points;
    for (const eval::CanopyRow& row : score.rows) {  // the true tree it holds one to one, and what was seen of it
      if (row.canopy != f.canopy || row.tree < 0) continue;
      f.row = row.row, f.tree = row.tree;
      f.azimuth_coverage = row.azimuth_coverage, f.height_coverage = row.height_coverage;
    }
    features.push_back(f);
    hulls.emplace_back();
    for (int i : r.canopies[c].members) hulls.back().push_back(r.cloud[static_cast<size_t>(i)].world);
    at.push_back(m.centroid.head<2>());
    volumes.push_back(m.convex_hull_m3);
  }
  core::WriteFileAtomic(dir / "canopies.geojson", CanopiesGeoJson(features, frame));
  WriteGeoTiff(dir / "canopy_volume.tif", algos::CanopyVolumeGrid(hulls, frame, cell_m), "m3",
               "canopy volume in the cell: each canopy's convex hull above the cell's centre times the cell's area");
  WriteGeoTiff(dir / "volume_variability.tif", algos::IdwGrid(at, volumes, frame, cell_m), "m3",
               "the canopies' convex-hull volumes, inverse-distance weighted (power 2, within 6 m)");
}

eval::VolumetryScore Volumetry(const Scenario& scenario, const fs::path& run_dir) {
  const algos::VolumetryOptions& options = scenario.pipeline.volumetry;
  const FrameAndClock where = FrameAndClockOf(scenario, run_dir);
  const core::LocalFrame frame(where.origin);
  algos::VolumetryInputs in;
  in.beams = core::LoadLadarScans(run_dir / "ladar/scans.csv");
  const fs::path nmea = run_dir / "gps/fixes.nmea";
  in.fixes = fs::exists(nmea) ? algos::FixesInFrame(core::ParseNmea(core::ReadFile(nmea), nmea.string()), frame, where.utc_start_unix_s)
                              : OdometryFixes(run_dir / "odometry/positions.csv");
  if (scenario.platform.type == "vehicle" || scenario.platform.type == "recording") {  // the mounting, as given
    const sim::MountOptions& m = scenario.platform.vehicle.ladar_mount;
    const double deg = std::numbers::pi / 180.0;
    in.vehicle_from_ladar =
        core::Rigid3d::FromRollPitchYaw(m.roll_deg * deg, m.pitch_deg * deg, m.yaw_deg * deg, Eigen::Vector3d::Zero())
            .rotation.toRotationMatrix();
    in.ladar_height_m = scenario.platform.vehicle.axle_height_m + m.z_m;
  } else {
    in.ladar_height_m = scenario.scan.start_z_m;  // the scan pass carries the LADAR at this height
  }
  in.max_range_m = scenario.sensors.ladar.max_range_m;
  in.spinning = scenario.sensors.ladar.pattern == "spinning_3d";
  in.planting_map = PlantingMap(scenario.grove);
  const algos::VolumetryResult r = algos::RunVolumetry(in, options);

  // The cloud, labelled by canopy (−1: ground or clutter).
  std::vector<double> canopy_of(r.cloud.size(), -1.0);
  for (size_t c = 0; c < r.canopies.size(); ++c) {
    for (int i : r.canopies[c].members) canopy_of[static_cast<size_t>(i)] = static_cast<double>(c);
  }
  std::vector<Eigen::Vector3d> xyz;
  std::vector<core::PlyProperty> props = {{"scan", core::PlyType::kUint32, {}},
                                          {"beam", core::PlyType::kUint32, {}},
                                          {"t_s", core::PlyType::kFloat64, {}},
                                          {"canopy", core::PlyType::kInt32, {}}};
  for (size_t i = 0; i < r.cloud.size(); ++i) {
    const algos::CloudPoint& p = r.cloud[i];
    xyz.push_back(p.world);
    props[0].values.push_back(p.scan), props[1].values.push_back(p.beam), props[2].values.push_back(p.t_s);
    props[3].values.push_back(canopy_of[i]);
  }
  core::WritePlyPoints(run_dir / "ladar/points.ply", xyz, props);

  std::vector<eval::MeasuredCanopy> measured;
  for (const algos::Canopy& c : r.canopies) {
    eval::MeasuredCanopy m;
    for (int i : c.members) m.points_xy.push_back(r.cloud[static_cast<size_t>(i)].world.head<2>());
    m.volume_m3 = {{"delaunay", c.measure.delaunay_m3},
                   {"convex_hull", c.measure.convex_hull_m3},
                   {"alpha_shape", c.measure.alpha_shape_m3}};
    m.height_m = c.measure.height_m;
    m.width_m = c.measure.width_m;
    for (int i : c.members) m.heights_m.push_back(r.ground.Height(r.cloud[static_cast<size_t>(i)].world));
    measured.push_back(std::move(m));
  }
  fs::create_directories(run_dir / "volumetry");

  std::vector<eval::TimedPosition> fixes;
  for (const algos::TimedFix& f : in.fixes) fixes.push_back({f.t_s, f.enu});
  eval::VolumetryScore score = eval::ScoreVolumetry(measured, fixes, [&](double t) { return r.path.Position(t); }, run_dir);
  std::vector<double> times;
  for (const algos::CloudPoint& p : r.cloud) times.push_back(p.t_s);
  eval::CloudCheckOptions checks;
  checks.trunks = in.spinning;
  std::vector<double> path_t;
  std::vector<Eigen::Vector3d> path_xyz;  // the smoothed path at the fixes: passes from its heading
  for (const algos::TimedFix& f : in.fixes) path_t.push_back(f.t_s), path_xyz.push_back(r.path.Position(f.t_s));
  score.cloud = eval::CheckCloud(xyz, times, r.ground.normal, r.ground.d, checks, eval::SplitPasses(path_t, path_xyz));
  score.cloud.path_above_ground_m = eval::MedianHeightAbove(path_xyz, r.ground.normal, r.ground.d);
  score.located = where.located;
  core::WriteFileAtomic(run_dir / "volumetry/canopies.csv", eval::CanopyTableCsv(score));
  // The same canopy as hedgerows: per metre of row and per row.
  algos::HedgerowOptions hedge;
  if (scenario.platform.type != "recording") {
    hedge.row_spacing_m = scenario.grove.row_spacing_m;
  } else if (scenario.recording.row_spacing_m > 0) {
    hedge.row_spacing_m = scenario.recording.row_spacing_m;
  }
  std::vector<Eigen::Vector3d> canopy_returns;  // every canopy's, not the clutter's
  for (const algos::Canopy& c : r.canopies) {
    for (int i : c.members) canopy_returns.push_back(r.cloud[static_cast<size_t>(i)].world);
  }
  const algos::Hedgerows rows = algos::MeasureHedgerows(canopy_returns, r.ground, hedge);
  for (const algos::HedgerowRow& row : rows.rows) {
    score.hedgerows.push_back({row.length_m, row.continuity, row.height_m, row.width_m, row.cross_section_m2, row.volume_m3,
                               row.trv_m3_per_ha});
  }
  score.row_spacing_m = rows.row_spacing_m;
  score.structure = options.structure == "auto" ? (algos::IsWall(rows) ? "hedgerow" : "trees") : options.structure;
  std::string slices = "row,along_m,height_m,width_m,cross_section_m2,points\n";
  for (const algos::HedgerowSlice& h : rows.slices) {
    char line[160];
    std::snprintf(line, sizeof(line), "%d,%.3f,%.4f,%.4f,%.4f,%d\n", h.row, h.along_m, h.height_m, h.width_m, h.cross_section_m2, h.points);
    slices += line;
  }
  core::WriteFileAtomic(run_dir / "volumetry/hedgerow.csv", slices);
  if (where.located) WriteGisLayers(r, score, frame, options.raster_cell_m, run_dir / "volumetry");
  return score;
}

// The trackers' scores (tracking.<tracker>; the active tree's first layer, the node set it shares
// with lk_nodes and the mesh, apart from its upper layers) and, on the (feature, frame) pairs that
// every node tracker still holds, the same trackers again (tracking_common.<tracker>; the
// dissertation's variants, active_mesh_as_printed and active_tree_per_layer_noise, only on their
// own, so that a model as printed that loses its nodes does not empty the common set).
TrackStage Track(const Scenario& scenario, const fs::path& run_dir, CameraSide& camera) {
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
  const std::vector<algos::TrackerRun> runs = algos::TrackSequence(recording, scenario.pipeline.tracking, scenario.seed, true_positions);
  TrackStage stage;
  std::string timing = "tracker,ms_per_frame\n", lifetimes = "tracker,lifetime_frames\n";
  std::string by_age = "tracker,frames_since_start,mean_endpoint_error_px,samples\n";  // ages with samples only
  const auto score = [&](const std::string& name, std::vector<eval::TrackToScore> tracks, const std::map<std::string, int>& rejects) {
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
      for (const algos::TrackerRun* r : node_runs) same = same && r->tracks[i].positions.front() == node_runs.front()->tracks[i].positions.front();
    }
    if (same) {
      for (const algos::TrackerRun* r : node_runs) {
        std::vector<eval::TrackToScore> tracks;
        for (size_t i = 0; i < nodes; ++i) {
          size_t length = r->tracks[i].positions.size();
          for (const algos::TrackerRun* other : node_runs) length = std::min(length, other->tracks[i].positions.size());
          const auto& p = r->tracks[i].positions;
          tracks.push_back({r->tracks[i].first_frame, std::vector<Eigen::Vector2d>(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(length))});
        }
        stage.common[r->tracker] = eval::ScoreTracks(tracks, truth);
      }
    }
  }
  fs::create_directories(run_dir / "tracking");
  core::WriteFileAtomic(run_dir / "tracking/timing.csv", timing);  // wall time: not in metrics.json
  core::WriteFileAtomic(run_dir / "tracking/lifetimes.csv", lifetimes);
  core::WriteFileAtomic(run_dir / "tracking/error_by_age.csv", by_age);  // Figs 6-4, 6-14: error vs frame
  return stage;
}

eval::DetectionReport Detect(const Scenario& scenario, CameraSide& camera) {
  const algos::DetectionOptions& o = scenario.pipeline.detection;
  const core::CameraRecording& recording = camera.recording;
  eval::CameraTruth& truth = camera.truth;
  eval::DetectionReport report;
  algos::LeafDetectionOptions leaves;
  algos::FruitDetectionOptions fruit;
  // Table 5-1's fruit detection is every leaf-detection point (colour-blind, no shape test): a
  // fruit counts as detected when a point falls on it; shape and colour are the testbed's filters.
  std::vector<eval::FrameFruit> by_leaf_points, by_shape, by_colour;
  double patches = 0.0;
  // Each frame front-lit or backlit by where the true camera looked (a log's own sun is unknown).
  const bool simulated = scenario.platform.type != "recording";
  const Eigen::Vector3d to_sun = scenario.grove.light.ToSun();
  for (size_t k = 0; k < recording.frames.size(); k += static_cast<size_t>(o.every_nth_frame)) {
    const core::Image frame = core::ReadPng(recording.frames[k]);
    const std::string lighting =
        simulated ? eval::LightingOf(truth.WorldFromCamera(static_cast<int>(k)).rotation * Eigen::Vector3d::UnitZ(), to_sun) : "";
    if (report.frames == 0) leaves.segment_size_px = o.segment_size_px > 0 ? o.segment_size_px : algos::AutoSegmentSize(frame);
    const std::vector<algos::Patch> found = algos::DetectLeaves(frame, leaves);
    patches += static_cast<double>(found.size());
    std::vector<Eigen::Vector2d> points;
    for (const algos::Patch& patch : found) points.push_back(patch.centre);
    by_leaf_points.push_back({static_cast<int>(k), lighting, std::move(points)});
    by_shape.push_back({static_cast<int>(k), lighting, algos::FruitByShape(found, fruit)});
    by_colour.push_back({static_cast<int>(k), lighting, algos::FruitByColour(frame, fruit)});
    for (std::string_view method : algos::kEnhancements) {  // Harris corners after each enhancement
      const auto corners = algos::DetectCorners(algos::Enhance(frame, method), algos::MatchingOptions{});
      auto& e = report.enhancement[std::string(method)];
      e.corners_per_frame += static_cast<double>(corners.size());
      e.coverage += algos::GridCoverage(corners, frame.width, frame.height);
    }
    ++report.frames;
  }
  report.segment_size_px = leaves.segment_size_px;
  for (auto& [method, e] : report.enhancement) {
    e.corners_per_frame /= std::max(1, report.frames);
    e.coverage /= std::max(1, report.frames);
  }
  report.leaf_patches_per_frame = report.frames ? patches / report.frames : 0.0;
  const int width = recording.intrinsics.width, height = recording.intrinsics.height;
  for (const auto& [detector, frames] : {std::pair<std::string, const std::vector<eval::FrameFruit>*>{"leaf_points", &by_leaf_points},
                                         {"shape", &by_shape}, {"colour", &by_colour}}) {
    report.fruit[detector] = eval::ScoreFruitDetections(*frames, truth);
    report.fruit["chance_" + detector] =
        eval::ScoreFruitDetections(eval::ChanceDetections(*frames, width, height, scenario.seed, detector), truth);
  }
  return report;
}

// The mosaics (mosaic/<method>.png, the crop edge's tiles under mosaic/crop_edge_tiles/), each
// method's path beside the true one (mosaic/path.csv) and their scores.
std::map<std::string, eval::MosaicScore> Mosaic(const Scenario& scenario, const fs::path& run_dir, CameraSide& camera) {
  const fs::path dir = run_dir / "mosaic";
  fs::create_directories(dir);
  std::vector<algos::TrackPoint> track;  // the GPS track, for crop_edge_gps
  const fs::path nmea = run_dir / "gps/fixes.nmea";
  if (fs::exists(nmea)) {
    const scenes::OriginOptions& origin = scenario.grove.origin;
    const core::LocalFrame frame(core::Geodetic{origin.lat_deg, origin.lon_deg, origin.alt_m});
    for (const algos::TimedFix& f : algos::FixesInFrame(core::ParseNmea(core::ReadFile(nmea), nmea.string()), frame,
                                                        scenario.sensors.gps.utc_start_unix_s)) {
      track.push_back({f.t_s, f.enu});
    }
  }
  const std::vector<algos::MosaicRun> runs =
      algos::MosaicSequence(camera.recording, scenario.pipeline.mosaic, dir / "crop_edge_tiles", track);
  std::map<std::string, eval::MosaicScore> scores;
  std::optional<eval::TruePanorama> panorama;  // a vehicle's camera run has one (sim/recorders.h)
  if (fs::exists(run_dir / "truth/panorama.yaml")) panorama = eval::LoadTruePanorama(run_dir);
  std::vector<eval::PanoramaLandmark> landmarks;
  std::string paths = "method,frame,x_px,y_px,true_x_px,true_y_px\n", timing = "method,ms_per_frame\n";
  char line[160];
  for (const algos::MosaicRun& run : runs) {
    const eval::TrueImagePath truth = eval::TrueImagePathOf(camera.truth, run.frames);
    if (panorama && landmarks.empty()) {  // every method's frames start where the options say
      landmarks = eval::PanoramaLandmarks(camera.truth, *panorama, run.frames,
                                          [&](int f) { return core::LoadFrames(camera.recording, f, 1).at(0); });
    }
    eval::MosaicScore& s = scores[run.method] = eval::ScoreMosaicPath(run.centres, truth, camera.recording.intrinsics.fx,
                                                                     run.level_deg * std::numbers::pi / 180.0);
    s.status = run.status;
    s.lost_pairs = run.lost_pairs;
    s.tiles = run.tiles;
    s.seam_discord = run.seam_discord;
    s.level_deg = run.level_deg;
    if (run.status == "ok") {
      core::WriteFileAtomic(dir / (run.method + ".png"), core::EncodePng(run.mosaic));
      if (panorama) {  // Fig 7-9: each mosaic on the truth
        core::Image registered;
        s.panorama = eval::ScoreAgainstPanorama(run.mosaic, landmarks, *panorama, &registered);
        if (s.panorama->status == "ok") core::WriteFileAtomic(dir / "registered" / (run.method + ".png"), core::EncodePng(registered));
      }
    }
    for (size_t k = 0; k < run.centres.size() && k < truth.centres.size(); ++k) {
      const Eigen::Vector2d est = run.centres[k] + truth.centres[0] - run.centres[0];
      std::snprintf(line, sizeof(line), "%s,%d,%.3f,%.3f,%.3f,%.3f\n", run.method.c_str(), run.frames[k], est.x(), est.y(),
                    truth.centres[k].x(), truth.centres[k].y());
      paths += line;
    }
    std::snprintf(line, sizeof(line), "%s,%.3f\n", run.method.c_str(), run.ms_per_frame);
    timing += line;
  }
  core::WriteFileAtomic(dir / "path.csv", paths);  // Fig 7-8
  core::WriteFileAtomic(dir / "timing.csv", timing);  // wall time: not in metrics.json
  return scores;
}

}  // namespace

std::string RunPipeline(const Scenario& scenario, const fs::path& run_dir, Progress* progress) {
  const auto step = [&](const char* what) {
    if (progress) progress->Step(what);
  };
  std::string summary;
  char text[256];
  eval::MetricsSections sections;
  const bool has_camera = fs::exists(run_dir / "camera/poses.tum");
  const PipelineOptions& p = scenario.pipeline;
  std::optional<CameraSide> camera;
  if (has_camera && (p.reconstruct.enabled || p.tracking.enabled || p.detection.enabled || p.mosaic.enabled)) {
    step("reading the camera's recording and its truth");
    camera.emplace(run_dir);
  }
  std::optional<eval::CameraConditions> conditions;
  if (camera) {
    conditions = eval::MeasureCameraConditions(camera->truth);
    sections.camera = &*conditions;
  }
  std::optional<ReconStage> recon;
  if (p.reconstruct.enabled && camera) {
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
  if (scenario.pipeline.volumetry.enabled && fs::exists(run_dir / "ladar/scans.csv") &&
      (fs::exists(run_dir / "gps/fixes.nmea") || fs::exists(run_dir / "odometry/positions.csv"))) {
    step("volumetry: the LADAR cloud, its canopies and their volumes");
    volumetry = Volumetry(scenario, run_dir);
    sections.volumetry = &*volumetry;
  }
  if (volumetry && volumetry->structure == "hedgerow") {  // a wall: per metre of row first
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
      std::snprintf(part, sizeof(part), "; %s: hull volume error median %+.1f %% (|p95| %.1f %%, n %d)", which, e->second.median_pct,
                    e->second.p95_abs_pct, e->second.n);
      return std::string(part);
    };
    summary += hull(volumetry->volume_errors, "fully seen");
    if (volumetry->scored > 0) {
      std::snprintf(text, sizeof(text), ", height error mean %.3f m (max %.3f)", volumetry->height_error_m, volumetry->height_error_max_m);
      summary += text;
    }
    if (volumetry->partly_seen > 0) summary += hull(volumetry->volume_errors_partly_seen, "partly seen");
  }
  std::optional<TrackStage> tracking;
  if (p.tracking.enabled && camera) {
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
  if (p.detection.enabled && camera) {
    step("fruit detection: every detector on every frame");
    detection = Detect(scenario, *camera);
    sections.detection = &*detection;
    const auto f1 = [&](const char* detector) {
      const std::optional<double>& f = detection->fruit.at(detector).at("all").f1;
      return f ? *f : std::nan("");
    };
    const eval::FruitDetectionScore& all = detection->fruit.at("shape").at("all");
    std::snprintf(text, sizeof(text), "; fruit F1 %.2f by shape (chance %.2f), %.2f by colour (chance %.2f), n %d visible", f1("shape"),
                  f1("chance_shape"), f1("colour"), f1("chance_colour"), all.ripe.visible + all.unripe.visible);
    summary += text;
  }
  std::optional<std::map<std::string, eval::MosaicScore>> mosaic;
  if (p.mosaic.enabled && camera) {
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
  if (sections.recon || sections.volumetry || sections.tracking || sections.detection || sections.mosaic) {  // not the camera's conditions alone
    eval::WriteMetrics(sections, run_dir / "metrics.json");
  }
  return summary;
}

}  // namespace grove::app
