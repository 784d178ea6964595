// metrics.json, read back: every leaf as a dotted key (recon.plucker.rms_error_m) and its value
// as JSON text, in file order — what summary.csv and the figures are made of.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eval/cloud_score.h"
#include "eval/coco_ap.h"
#include "eval/detection_score.h"
#include "eval/realism.h"
#include "eval/tracking_score.h"
#include "eval/trajectory_score.h"
#include "eval/volumetry_score.h"

namespace grove::eval {

struct CameraConditions;
struct DetectionReport;
struct MatchScore;
struct MosaicScore;
struct ReconScore;

// What a run measured, by stage; absent stages are left out of metrics.json.
struct MetricsSections {
  const CameraConditions* camera = nullptr;  // what drove the camera stages: range, baseline
  const std::map<std::string, ReconScore>* recon = nullptr;
  const std::map<std::string, ReconScore>* recon_control = nullptr;  // the same on the truth matches
  const std::map<std::string, MatchScore>* recon_matches = nullptr;  // by front end
  const std::map<std::string, int>* interest_points = nullptr;
  const VolumetryScore* volumetry = nullptr;
  const std::map<std::string, TrackingScore>* tracking = nullptr;         // by tracker
  const std::map<std::string, TrackingScore>* tracking_common = nullptr;  // on the pairs every node tracker holds
  const DetectionReport* detection = nullptr;
  const std::map<std::string, MosaicScore>* mosaic = nullptr;  // by method
  const CameraRealism* realism_camera = nullptr;               // how real the grove looks to the camera
  const LadarRealism* realism_ladar = nullptr;                 // and to the LADAR
  const GroveRealism* realism_grove = nullptr;                 // what its truth holds
  const TreeViewRealism* realism_tree_views = nullptr;         // what whole-tree views show of it
};

// Writes metrics.json: {"recon": {method: {…}}, "recon_control": {method: {…}}, "recon_matches":
// {front end: {…}}, "interest_points": {…}, "volumetry": {…}, "tracking": {tracker: {…}}, …},
// every key carrying its unit; a measure without samples is null. Only what is deterministic goes in
// (timings do not: same scenario and seed give the same bytes).
void WriteMetrics(const MetricsSections& sections, const std::filesystem::path& file);

// score.json of `grove score --kind detections`: a detector made elsewhere, scored as the
// built-in detectors are (its detection section is metrics.json's), and COCO's AP of its boxes.
struct DetectionResultScore {
  std::string result;                                        // the results file, as given
  double min_score = 0.5;                                    // the one-to-one figures count the detections scoring at least this
  int detections = 0;                                        // in the file
  int not_fruit = 0;                                         // of another category than ripe or unripe fruit: not scored
  std::map<std::string, FruitDetectionScore> fruit, chance;  // by lighting
  std::optional<AveragePrecision> coco;                      // of the fruit boxes; none for points
};
void WriteDetectionResultScore(const DetectionResultScore& score, const std::filesystem::path& file);

// score.json of `grove score --kind points`: clouds against the true surface (eval/cloud_score.h),
// the result's beside every built-in reconstruction method's of the run, by name.
struct CloudResultScore {
  std::string result;  // the cloud file, as given
  double spacing_m = 0.0, max_depth_m = 0.0;
  int surface_samples = 0;  // the counted true surface (completeness's n)
  std::map<std::string, CloudScore> clouds;
};
void WriteCloudResultScore(const CloudResultScore& score, const std::filesystem::path& file);

// score.json of `grove score --kind trajectory`: a TUM trajectory against the run's true one
// (eval/trajectory_score.h).
struct TrajectoryResultScore {
  std::string result, reference;  // the files, as given and as the run names it
  double max_dt_s = 0.01;
  TrajectoryScore score;
};
void WriteTrajectoryResultScore(const TrajectoryResultScore& score, const std::filesystem::path& file);

// score.json of `grove score --kind volumes`: tree volumes against the true trees
// (eval/volumetry_score.h), by the report's row names.
struct VolumeResultScore {
  std::string result;  // the file, as given
  TreeVolumeScore score;
  std::map<std::string, std::string> rows;  // an estimate column's row name
  std::string mean_tree_row;                // the baseline's
};
void WriteVolumeResultScore(const VolumeResultScore& score, const std::filesystem::path& file);

// score.json of `grove score --kind tracks`: tracks against the true flow (eval/tracking_score.h),
// beside the stationary baseline (every track held where it starts).
struct TrackResultScore {
  std::string result;  // the file, as given
  int tracks = 0, positions = 0;
  std::string row, stationary_row;  // the report's row names
  TrackingScore score, stationary;
};
void WriteTrackResultScore(const TrackResultScore& score, const std::filesystem::path& file);

// How deep metrics.json may nest (it has 4 levels; the readers recurse).
inline constexpr int kMaxMetricsDepth = 32;

// Throws InputError naming `file` (and the line and column, or the section) when `text` is not a
// JSON object of sections, each an object, nested at most kMaxMetricsDepth deep.
std::vector<std::pair<std::string, std::string>> FlattenMetrics(const std::string& text, const std::string& file);

// The same of any JSON object (figures/captions.json): its sections need not be objects.
std::vector<std::pair<std::string, std::string>> FlattenJson(const std::string& text, const std::string& file);

// The top-level keys of a metrics.json text (its sections: "camera", "recon", …), in order.
// Throws InputError naming `file` when `text` is not a JSON object.
std::vector<std::string> MetricsTopKeys(const std::string& text, const std::string& file);

}  // namespace grove::eval
