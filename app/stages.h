// The pipeline's stages, one file each (stage_*.cc), on a finished Recording: each reads what
// the robot logged, runs the algorithms and scores them against truth/; RunPipeline (pipeline.cc)
// runs those the scenario enables and writes metrics.json.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <vector>

#include "algos/volumetry/gps_path.h"
#include "app/progress.h"
#include "app/scenario.h"
#include "core/recording.h"
#include "eval/camera_truth.h"
#include "eval/detection_score.h"
#include "eval/match_score.h"
#include "eval/mosaic_score.h"
#include "eval/recon_score.h"
#include "eval/tracking_score.h"
#include "eval/volumetry_score.h"

namespace grove::app {

// The camera side of a Recording, read once for every camera stage: what the robot logged, and
// the truth (depth and ids, loaded per frame on first use) that scores them.
struct CameraSide {
  explicit CameraSide(const std::filesystem::path& run_dir) : recording(core::LoadCameraRecording(run_dir)), truth(run_dir) {}
  core::CameraRecording recording;
  eval::CameraTruth truth;
};

// Where the run's local frame sits on the Earth and when its clock starts: an imported log's
// (import.yaml), else the scenario's grove.origin and sensors.gps.utc_start_unix_s. Every stage
// takes its frame from here.
core::FrameAndClock FrameAndClockOf(const Scenario& scenario, const std::filesystem::path& run_dir);
// gps/fixes.nmea in that frame, on that clock (empty where the Recording has no GPS).
std::vector<algos::TimedFix> GpsTrack(const core::FrameAndClock& where, const std::filesystem::path& run_dir);

struct TrackStage {
  std::map<std::string, eval::TrackingScore> scores, common;  // common: on the pairs every node tracker holds
};

struct ReconStage {
  std::map<std::string, eval::ReconScore> scores, control;  // control: on the truth matches
  std::map<std::string, eval::MatchScore> matches;          // each front end scored on its own
  std::map<std::string, int> events;
};

// recon/vertices.csv and surface_<method>.ply; each method and front end scored, and the
// truth-correspondence control beside them when the options ask for it.
ReconStage Reconstruct(const Scenario& scenario, const std::filesystem::path& run_dir, CameraSide& camera, Progress* progress);

// The LADAR cloud, its canopies and their volumes (volumetry/, the GIS layers of a located run).
eval::VolumetryScore Volumetry(const Scenario& scenario, const std::filesystem::path& run_dir);

// The trackers' scores (tracking.<tracker>; the active tree's first layer, the node set it shares
// with lk_nodes and the mesh, apart from its upper layers) and, on the (feature, frame) pairs that
// every node tracker still holds, the same trackers again (tracking_common.<tracker>; the
// dissertation's variants, active_mesh_as_printed and active_tree_per_layer_noise, only on their
// own, so that a model as printed that loses its nodes does not empty the common set).
TrackStage Track(const Scenario& scenario, const std::filesystem::path& run_dir, CameraSide& camera);

// Every fruit detector on every frame, beside its chance level.
eval::DetectionReport Detect(const Scenario& scenario, const std::filesystem::path& run_dir, CameraSide& camera);

// The mosaics (mosaic/<method>.png, the crop edge's tiles under mosaic/crop_edge_tiles/), each
// method's path beside the true one (mosaic/path.csv) and their scores.
std::map<std::string, eval::MosaicScore> Mosaic(const Scenario& scenario, const std::filesystem::path& run_dir,
                                                CameraSide& camera);

}  // namespace grove::app
