// `grove score RUN --kind K RESULT`: a result made elsewhere scored against the run's truth by the
// code that scores the built-in methods (eval/), into a score.json that `grove report` shows.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/progress.h"
#include "app/scenario.h"
#include "app/stages.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/geodesy.h"
#include "core/recording.h"
#include "eval/camera_truth.h"
#include "eval/cloud_files.h"
#include "eval/cloud_score.h"
#include "eval/coco_results.h"
#include "eval/detection_score.h"
#include "eval/metrics_json.h"
#include "eval/recon_score.h"
#include "eval/track_results.h"
#include "eval/trajectory_score.h"
#include "eval/volume_results.h"
#include "eval/volumetry_score.h"
#include "exporters/masks.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;
namespace files = core::files;

constexpr const char* kScoreHelp = R"(usage: grove score RUN --kind detections RESULT [--min-score S] [--out DIR]
       grove score RUN --kind points CLOUD [--max-depth M] [--out DIR]
       grove score RUN --kind volumes CSV|GEOJSON [--against hull|envelope] [--out DIR]
       grove score RUN --kind tracks CSV [--out DIR]
       grove score RUN --kind trajectory TUM [--reference camera|ladar|vehicle] [--out DIR]

Scores a result made elsewhere against the run's truth, with the code that scores the built-in
methods, into DIR/score.json (default RUN/scores/KIND-<result's name>; never overwritten), which
`grove report RUN` shows beside the built-in rows:
  detections  COCO results JSON ([{image_id, category_id, bbox: [x, y, w, h] or point: [x, y],
              score}], image_id = frame + 1 and the categories of `grove export --format coco`):
              its fruit detections (categories 1 and 2) scored one to one as the built-in
              detectors are — precision, recall, F1 by ripeness and lighting, beside chance (as
              many detections a frame, uniform over it) — and, for boxes, COCO's AP, AP50 and
              AP75 against the tight boxes of the fruit each frame shows (fruit under 30 % visible
              ignored, as the one-to-one score ignores them)
  points      a cloud (PLY, COLMAP points3D.bin or .txt, CSV with x, y, z; world ENU, metres)
              against the surface the cameras truly saw (truth/depth, every pixel of every frame,
              one sample a 1 mm cell), as Tanks and Temples scores one: accuracy (each point's
              distance to the nearest true surface: median, p95, share over 1 in), completeness
              (the share of the canopy's surface seen by two cameras or more with a point within
              5 mm, 1 in) and the F-score of the two; every built-in reconstruction method of the
              run (recon/vertices.csv) scored the same way beside it
  volumes     tree volumes (CSV: x_m, y_m in the grove's ENU frame, or tree; columns ending _m3;
              height_m, the top above the trunk's foot, if estimated; or GeoJSON (.geojson, .json)
              points or polygons, WGS 84, the same names as properties):
              each estimate on the tree whose trunk is nearest, within its crown's radius (or the
              tree it names), one to one, against the tree's true volume — its leaves' convex hull
              (the default) or its crown's envelope (--against envelope) — as the built-in
              volumetry is scored: signed median error (%), |error| median and p95, share within
              ±10 %, n; beside the mean-tree baseline (every one-to-one tree given the grove's mean
              true volume) and, on the trees both scored, the run's built-in volumes
              (volumetry/canopies.csv, to its 4 decimals)
  tracks      feature tracks (CSV: track, frame, u, v; OpenCV's pixels, the top-left pixel's centre
              at (0, 0); a track's frames consecutive) against the true flow, as the built-in
              trackers are scored: each track's first position fixes the world point it follows,
              then endpoint error (median, p95), drift, error growth, occluded frames held; beside
              the stationary baseline (every track held where it starts)
  trajectory  a TUM file (t tx ty tz qx qy qz qw, world_from_sensor) against the run's true one,
              as evo scores it: poses matched by time (within 0.01 s), aligned SE(3) and Sim(3)
              (Umeyama, positions), then ATE (m, °) and RPE between consecutive poses (m, °):
              RMSE, mean, median, p95, max, std
Options:
  --min-score S  detections: the one-to-one figures count those scoring at least S (default
                 0.5; COCO's AP ranks them all)
  --max-depth M  points: the surface scored lies within M metres of the camera that saw it, and
                 so do the points (default: twice the frames' median canopy depth)
  --against T    volumes: the true volume an estimate is held to: hull (the default) or envelope
  --reference R  trajectory: the true trajectory of the camera (truth/camera_poses.tum, the
                 default), the LADAR (truth/ladar_poses.tum) or the vehicle (truth/vehicle_path.tum)
  --out DIR      the new folder
)";

// A measure for a summary line, `scale` times it in `format`, or n/a where it was not measured.
std::string Shown(const std::optional<double>& v, const char* format, double scale = 1.0) {
  if (!v) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, *v * scale);
  return buf;
}

std::string Millimetres(const std::optional<double>& v) {
  return Shown(v, "%.1f mm", 1000.0);
}
std::string Fraction(const std::optional<double>& v) {
  return Shown(v, "%.3f");
}

// The run's resolved scenario (scenario.yaml), or none for a folder without one.
std::optional<Scenario> RunScenario(const fs::path& run) {
  const fs::path file = core::PathOf(run, files::kScenario);
  if (!fs::exists(file)) return std::nullopt;
  return ParseScenario(core::ReadFile(file, core::kMaxYamlBytes), file.string());
}

int ScoreDetections(const fs::path& run, const fs::path& result, double min_score, core::RunFolder& folder) {
  const core::CameraRecording recording = core::LoadCameraRecording(run);
  const int frames = static_cast<int>(recording.frames.size());
  const std::vector<eval::OutsideDetection> detections = eval::ParseCocoResults(core::ReadFile(result), result.string(), frames);
  eval::CameraTruth truth(run);
  if (truth.frames() != frames) {
    throw core::InputError(
        core::Problem{core::PathOf(run, files::kTrueCameraPoses).string(), 0, 0, "",
                      std::to_string(truth.frames()) + " poses for " + std::to_string(frames) + " camera frames: one per frame"});
  }
  // Lighting and the chance draws as the run's own detection stage has them.
  std::uint64_t seed = 0;
  std::optional<Eigen::Vector3d> to_sun;
  if (const std::optional<Scenario> scenario = RunScenario(run)) {
    seed = scenario->seed;
    if (scenario->platform.type != sim::PlatformType::kRecording) to_sun = scenario->grove.light.ToSun();
  }
  eval::DetectionResultScore score;
  score.result = result.string();
  score.min_score = min_score;
  score.detections = static_cast<int>(detections.size());
  std::vector<eval::FrameFruit> by_frame(static_cast<size_t>(frames));
  std::vector<eval::ScoredBox> boxes;
  bool all_boxes = true;
  for (int k = 0; k < frames; ++k) {
    by_frame[static_cast<size_t>(k)].frame = k;
    if (to_sun) {
      by_frame[static_cast<size_t>(k)].lighting =
          eval::LightingOf(truth.WorldFromCamera(k).rotation * Eigen::Vector3d::UnitZ(), *to_sun);
    }
  }
  for (const eval::OutsideDetection& d : detections) {
    if (d.category_id != static_cast<int>(exporters::Category::kRipeFruit) &&
        d.category_id != static_cast<int>(exporters::Category::kUnripeFruit)) {
      ++score.not_fruit;
      continue;
    }
    // COCO's pixels put the top-left pixel's centre at (0.5, 0.5); the truth's at (0, 0).
    if (d.score >= min_score)
      by_frame[static_cast<size_t>(d.image_id - 1)].detections.push_back(d.point - Eigen::Vector2d(0.5, 0.5));
    if (d.box) {
      boxes.push_back({d.image_id, *d.box, d.score});
    } else {
      all_boxes = false;
    }
  }
  score.fruit = eval::ScoreFruitDetections(by_frame, truth);
  score.chance = eval::ScoreFruitDetections(
      eval::ChanceDetections(by_frame, truth.camera().width, truth.camera().height, seed, "outside"), truth);
  if (all_boxes && !boxes.empty()) {
    std::vector<eval::TruthBox> truths;
    std::map<std::uint32_t, bool> ripe;
    for (const auto& [id, fruit] : truth.Fruits()) ripe[id] = fruit.ripe;
    for (int k = 0; k < frames; ++k) {
      const std::map<std::uint32_t, bool> counts = eval::FruitInView(k, truth);
      for (const exporters::Instance& o : exporters::FrameInstances(*truth.IdImage(k), *truth.DepthImage(k), ripe, false, k)) {
        if (o.category != exporters::Category::kRipeFruit && o.category != exporters::Category::kUnripeFruit) continue;
        const auto c = counts.find(o.id);
        truths.push_back({k + 1,
                          {static_cast<double>(o.x_min), static_cast<double>(o.y_min), static_cast<double>(o.x_max - o.x_min + 1),
                           static_cast<double>(o.y_max - o.y_min + 1)},
                          c == counts.end() || !c->second});
      }
    }
    score.coco = eval::CocoAveragePrecision(truths, boxes);
  }
  eval::WriteDetectionResultScore(score, folder.dir() / "score.json");
  folder.Commit();
  const eval::FruitDetectionScore& all = score.fruit.at("all");
  std::string line = "grove score: detections: F1 " + Fraction(all.f1) + " (chance " + Fraction(score.chance.at("all").f1) +
                     "), precision " + Fraction(all.precision) + ", recall " + Fraction(all.recall);
  if (score.coco) line += ", AP " + Fraction(score.coco->ap) + ", AP50 " + Fraction(score.coco->ap50);
  line += "; " + std::to_string(frames) + " frames, " + std::to_string(all.ripe.visible + all.unripe.visible) +
          " fruit in view, " + std::to_string(all.detections) + " detections scored";
  std::fprintf(stderr, "%s\n", line.c_str());
  std::cout << folder.final_path().string() << std::endl;
  return 0;
}

// The result's row name in the report: the score folder's (unique under scores/), less the
// kind's prefix, with no dot (a row's name in the report holds none).
std::string RowName(const core::RunFolder& folder, const std::string& kind) {
  std::string name = folder.final_path().filename().string();
  if (name.rfind(kind + "-", 0) == 0) name = name.substr(kind.size() + 1);
  for (char& c : name) c = c == '.' ? '_' : c;
  return name;
}

int ScorePoints(const fs::path& run, const fs::path& result, double max_depth_m, core::RunFolder& folder) {
  const std::vector<Eigen::Vector3d> cloud = eval::ReadCloud(result);
  std::map<std::string, std::vector<Eigen::Vector3d>> built_in;
  if (core::Has(run, files::kReconVertices)) built_in = eval::ReadReconClouds(core::PathOf(run, files::kReconVertices));
  eval::CameraTruth truth(run);
  Progress progress("grove score: points");
  const eval::TrueSurface surface = eval::SampleTrueSurface(
      truth, 0.001, max_depth_m, [&](const std::string& step, int done, int total) { progress.Update(step, done, total); });
  progress.Done();
  eval::CloudResultScore score;
  score.result = result.string();
  score.spacing_m = surface.spacing_m;
  score.max_depth_m = surface.max_depth_m;
  const std::string yours = RowName(folder, "points") + " (yours)";
  const eval::CloudScorer scorer(surface);
  score.clouds[yours] = scorer.Score(cloud);
  score.surface_samples = score.clouds[yours].surface;
  for (const auto& [method, points] : built_in) score.clouds[method] = scorer.Score(points);
  eval::WriteCloudResultScore(score, folder.dir() / "score.json");
  folder.Commit();
  const eval::CloudScore& c = score.clouds[yours];
  std::string line = "grove score: points: accuracy median " + Millimetres(c.accuracy_median_m) + ", p95 " +
                     Millimetres(c.accuracy_p95_m) + ", over 1 in " + Fraction(c.over_1in_share) + "; completeness " +
                     Fraction(c.recall_5mm) + " at 5 mm, " + Fraction(c.recall_1in) + " at 1 in; F " + Fraction(c.f_5mm) +
                     " at 5 mm, " + Fraction(c.f_1in) + " at 1 in; " + std::to_string(c.points) + " points (" +
                     std::to_string(c.outside) + " beyond " + Fraction(surface.max_depth_m) + " m), " +
                     std::to_string(c.surface) + " surface samples";
  if (!built_in.empty()) line += "; beside " + std::to_string(built_in.size()) + " built-in methods (score.json)";
  std::fprintf(stderr, "%s\n", line.c_str());
  std::cout << folder.final_path().string() << std::endl;
  return 0;
}

int ScoreTrajectoryFile(const fs::path& run, const fs::path& result, const core::RecordingFile& reference,
                        core::RunFolder& folder) {
  eval::TrajectoryResultScore score;
  score.result = result.string();
  score.reference = std::string(reference.path);
  const std::vector<core::StampedPose> estimate = core::ParseTum(core::ReadFile(result, core::kMaxLogBytes), result.string());
  score.score = eval::ScoreTrajectory(estimate, core::ReadPoses(run, reference), score.max_dt_s);
  eval::WriteTrajectoryResultScore(score, folder.dir() / "score.json");
  folder.Commit();
  const auto m = [](const std::optional<double>& v) { return Millimetres(v); };
  const auto deg = [](const std::optional<double>& v) { return Shown(v, "%.3f°"); };
  const eval::TrajectoryScore& t = score.score;
  std::fprintf(stderr,
               "grove score: trajectory: ATE SE(3) median %s, p95 %s, RMSE %s, rotation RMSE %s; Sim(3) RMSE %s (scale %s); "
               "RPE median %s, p95 %s, rotation RMSE %s; %d of %d poses\n",
               m(t.se3.ate_m.median).c_str(), m(t.se3.ate_m.p95).c_str(), m(t.se3.ate_m.rmse).c_str(),
               deg(t.se3.ate_deg.rmse).c_str(), m(t.sim3.ate_m.rmse).c_str(),
               t.sim3.scale ? std::to_string(*t.sim3.scale).c_str() : "n/a", m(t.se3.rpe_m.median).c_str(),
               m(t.se3.rpe_m.p95).c_str(), deg(t.se3.rpe_deg.rmse).c_str(), t.associated, t.estimated);
  std::cout << folder.final_path().string() << std::endl;
  return 0;
}

// A signed error (+4.2 %) or a magnitude (4.2 %), or n/a over no tree.
std::string Percent(const eval::VolumeErrors& e, double v, bool is_signed) {
  return Shown(e.n > 0 ? std::optional<double>(v) : std::nullopt, is_signed ? "%+.1f %%" : "%.1f %%");
}

int ScoreVolumes(const fs::path& run, const fs::path& result, eval::TrueVolume against, core::RunFolder& folder) {
  const core::LocalFrame frame(FrameAndClockOf(RunScenario(run).value_or(Scenario{}), run).origin);
  const eval::TreeEstimates estimates =
      eval::ParseTreeVolumes(core::ReadFile(result, core::kMaxLogBytes), result.string(), frame);
  std::optional<std::vector<eval::CanopyRow>> built_in;
  if (core::Has(run, files::kVolumetryCanopies)) {
    const fs::path table = core::PathOf(run, files::kVolumetryCanopies);
    built_in = eval::ParseCanopyTable(core::ReadFile(table), table.string());
  }
  eval::VolumeResultScore score;
  score.result = result.string();
  score.score = eval::ScoreTreeVolumes(estimates.trees, core::ReadTrueCanopies(run), against, built_in ? &*built_in : nullptr);
  const eval::TreeVolumeScore& s = score.score;
  if (s.one_to_one == 0 && s.unplaced == s.estimates) {
    throw core::InputError(core::Problem{
        result.string(), 0, 0, "",
        "no estimate falls on a tree of the run (within its crown's radius of its trunk, or by its number): positions are "
        "the grove's ENU frame in metres about its origin (truth/canopies.csv's x_m, y_m), GeoJSON's WGS 84"});
  }
  // The rows' names: the folder's, the column's where there are several, the true volume where not the hull.
  std::string name = RowName(folder, "volumes");
  if (against == eval::TrueVolume::kEnvelope) name += " vs envelope";
  for (const std::string& column : estimates.columns) {
    std::string row = name + (estimates.columns.size() > 1 ? " " + column.substr(0, column.size() - 3) : "") + " (yours)";
    for (char& c : row) c = c == '.' ? '_' : c;  // a row's name in the report holds no dot
    score.rows[column] = row;
  }
  for (const char* method : eval::kVolumeMethods) score.rows[method] = std::string(method) + " (beside " + name + ")";
  score.mean_tree_row = "mean_tree_" + name + " (yours)";
  eval::WriteVolumeResultScore(score, folder.dir() / "score.json");
  folder.Commit();
  std::string line = "grove score: volumes: ";
  for (const std::string& column : estimates.columns) {
    const auto it = s.all.errors.find(column);
    const eval::VolumeErrors e = it == s.all.errors.end() ? eval::VolumeErrors{} : it->second;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s median error %s, |p95| %s, within ±10 %% %s (n %d); ", column.c_str(),
                  Percent(e, e.median_pct, true).c_str(), Percent(e, e.p95_abs_pct, false).c_str(),
                  e.n ? Fraction(e.within_10pct_share).c_str() : "n/a", e.n);
    line += buf;
  }
  line += "mean tree median error " + Percent(s.all.mean_tree, s.all.mean_tree.median_pct, true) + ", |p95| " +
          Percent(s.all.mean_tree, s.all.mean_tree.p95_abs_pct, false) + "; against the true " +
          (against == eval::TrueVolume::kEnvelope ? "envelope" : "hull");
  if (s.height) {
    line += "; height |error| median " + Shown(s.height->median_abs_m, "%.3f m");
  }
  line += "; " + std::to_string(s.one_to_one) + " of " + std::to_string(s.estimates) + " estimates one to one (" +
          std::to_string(s.unplaced) + " on no tree, " + std::to_string(s.shared_trees) + " trees shared), " +
          std::to_string(s.trees) + " trees";
  if (s.beside_built_in) line += ", " + std::to_string(s.beside_built_in->trees) + " beside the built-in volumetry";
  std::fprintf(stderr, "%s\n", line.c_str());
  std::cout << folder.final_path().string() << std::endl;
  return 0;
}

int ScoreTrackFile(const fs::path& run, const fs::path& result, core::RunFolder& folder) {
  eval::CameraTruth truth(run);
  const std::vector<eval::TrackToScore> tracks =
      eval::ParseTracks(core::ReadFile(result, core::kMaxLogBytes), result.string(), truth.frames());
  eval::TrackResultScore score;
  score.result = result.string();
  score.tracks = static_cast<int>(tracks.size());
  std::vector<eval::TrackToScore> stationary;
  for (const eval::TrackToScore& t : tracks) {
    score.positions += static_cast<int>(t.positions.size());
    stationary.push_back({t.first_frame, std::vector<Eigen::Vector2d>(t.positions.size(), t.positions.front())});
  }
  const std::string name = RowName(folder, "tracks");
  score.row = name + " (yours)";
  score.stationary_row = "stationary_" + name + " (yours)";
  score.score = eval::ScoreTracks(tracks, truth);
  score.stationary = eval::ScoreTracks(stationary, truth);
  eval::WriteTrackResultScore(score, folder.dir() / "score.json");
  folder.Commit();
  const auto px = [](const std::optional<double>& v) { return Shown(v, "%.2f px"); };
  const eval::TrackingScore& t = score.score;
  std::fprintf(stderr,
               "grove score: tracks: endpoint error median %s, p95 %s (stationary %s, %s), drift %s; %d tracks scored (%d on "
               "no surface), %d positions, mean lifetime %.1f frames, %d of %d occluded frames held\n",
               px(t.median_error_px).c_str(), px(t.p95_error_px).c_str(), px(score.stationary.median_error_px).c_str(),
               px(score.stationary.p95_error_px).c_str(), px(t.drift_px).c_str(), t.features, t.no_truth, score.positions,
               t.mean_lifetime_frames, t.held_through_occlusion, t.occluded_frames);
  std::cout << folder.final_path().string() << std::endl;
  return 0;
}

}  // namespace

int ScoreCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("score", args,
                     {{"--kind", "a kind"},
                      {"--min-score", "a score"},
                      {"--max-depth", "metres"},
                      {"--reference", "camera, ladar or vehicle"},
                      {"--against", "hull or envelope"},
                      {"--out", "a folder"}});
  if (a.help()) {
    std::cout << kScoreHelp;
    return 0;
  }
  if (a.positional().size() != 2)
    throw UsageError("score takes a run folder and a result file (grove score RUN --kind K RESULT)");
  const std::optional<std::string> kind = a.Value("--kind");
  constexpr const char* kKinds = "detections, points, volumes, tracks or trajectory";
  if (!kind) throw UsageError(std::string("score needs --kind: ") + kKinds);
  if (*kind != "detections" && *kind != "points" && *kind != "trajectory" && *kind != "volumes" && *kind != "tracks") {
    throw UsageError("--kind '" + *kind + "' is not one grove scores: " + kKinds);
  }
  const bool points = *kind == "points", trajectory = *kind == "trajectory", volumes = *kind == "volumes";
  if (*kind != "detections" && a.Has("--min-score")) throw UsageError("--min-score is for --kind detections");
  if (!points && a.Has("--max-depth")) throw UsageError("--max-depth is for --kind points");
  if (!trajectory && a.Has("--reference")) throw UsageError("--reference is for --kind trajectory");
  if (!volumes && a.Has("--against")) throw UsageError("--against is for --kind volumes");
  eval::TrueVolume against = eval::TrueVolume::kHull;
  if (const std::optional<std::string> t = a.Value("--against")) {
    if (*t == "envelope") {
      against = eval::TrueVolume::kEnvelope;
    } else if (*t != "hull") {
      throw UsageError("--against needs hull or envelope, got '" + *t + "'");
    }
  }
  const core::RecordingFile* reference = &files::kTrueCameraPoses;
  if (const std::optional<std::string> r = a.Value("--reference")) {
    if (*r == "ladar") {
      reference = &files::kTrueLadarPoses;
    } else if (*r == "vehicle") {
      reference = &files::kTrueVehiclePath;
    } else if (*r != "camera") {
      throw UsageError("--reference needs camera, ladar or vehicle, got '" + *r + "'");
    }
  }
  const double max_depth_m = a.Positive("--max-depth", "metres", 1000.0).value_or(0.0);
  double min_score = 0.5;
  if (const std::optional<std::string> s = a.Value("--min-score")) {
    char* end = nullptr;
    min_score = std::strtod(s->c_str(), &end);
    if (s->empty() || *end != '\0' || !std::isfinite(min_score)) throw UsageError("--min-score needs a number, got '" + *s + "'");
  }
  const fs::path run = core::NormalizedOutputPath(a.positional()[0]);
  const fs::path result = a.positional()[1];
  static constexpr const core::RecordingFile* kForDetections[] = {
      &files::kCameraFrame, &files::kIntrinsics, &files::kCameraPoses,    &files::kTrueIdImage,
      &files::kTrueDepth,   &files::kTrueFruits, &files::kTrueCameraPoses};
  // Points and tracks: the camera's frames and the truth of what each pixel sees.
  static constexpr const core::RecordingFile* kForPixels[] = {&files::kCameraFrame, &files::kIntrinsics, &files::kTrueIdImage,
                                                              &files::kTrueDepth, &files::kTrueCameraPoses};
  static constexpr const core::RecordingFile* kForVolumes[] = {&files::kTrueCanopies};
  const core::RecordingFile* const for_trajectory[] = {reference};
  RefuseLacking(run,
                trajectory              ? core::MissingFiles(run, for_trajectory)
                : volumes               ? core::MissingFiles(run, kForVolumes)
                : *kind == "detections" ? core::MissingFiles(run, kForDetections)
                                        : core::MissingFiles(run, kForPixels),
                "scoring " + *kind);
  const std::string problem = core::InputFileProblem(result, core::kMaxLogBytes);
  if (!problem.empty()) throw core::InputError(core::Problem{result.string(), 0, 0, "", problem});
  const std::optional<fs::path> out = a.OutPath("--out");
  core::RunFolder folder(out ? *out : run / "scores" / (*kind + "-" + result.stem().string()));
  if (trajectory) return ScoreTrajectoryFile(run, result, *reference, folder);
  if (volumes) return ScoreVolumes(run, result, against, folder);
  if (*kind == "tracks") return ScoreTrackFile(run, result, folder);
  return points ? ScorePoints(run, result, max_depth_m, folder) : ScoreDetections(run, result, min_score, folder);
}

}  // namespace grove::app
