// The mosaicing stage: each method's mosaic of the row, its path beside the true one.
#include "app/stages.h"

#include <cstdio>
#include <vector>

#include "core/pose.h"
#include "algos/mosaic/sequence_mosaic.h"
#include "core/file_io.h"

namespace grove::app {

std::map<std::string, eval::MosaicScore> Mosaic(const Scenario& scenario, const std::filesystem::path& run_dir,
                                                CameraSide& camera) {
  namespace files = core::files;
  std::vector<algos::TrackPoint> track;  // the GPS track, for crop_edge_gps
  for (const algos::TimedFix& f : GpsTrack(FrameAndClockOf(scenario, run_dir), run_dir)) track.push_back({f.t_s, f.enu});
  const std::vector<algos::MosaicRun> runs =
      algos::MosaicSequence(camera.recording, scenario.pipeline.mosaic, core::PathOf(run_dir, files::kMosaicTiles), track);
  std::map<std::string, eval::MosaicScore> scores;
  std::optional<eval::TruePanorama> panorama;  // a vehicle's camera run has one (sim/recorders.h)
  if (core::Has(run_dir, files::kTruePanoramaView)) panorama = eval::LoadTruePanorama(run_dir);
  std::vector<eval::PanoramaLandmark> landmarks;
  std::string paths = "method,frame,x_px,y_px,true_x_px,true_y_px\n", timing = "method,ms_per_frame\n";
  char line[160];
  for (const algos::MosaicRun& run : runs) {
    const eval::TrueImagePath truth = eval::TrueImagePathOf(camera.truth, run.frames);
    if (panorama && landmarks.empty()) {  // every method's frames start where the options say
      landmarks = eval::PanoramaLandmarks(camera.truth, *panorama, run.frames,
                                          [&](int f) { return core::LoadFrames(camera.recording, f, 1).at(0); });
    }
    eval::MosaicScore& s = scores[run.method] =
        eval::ScoreMosaicPath(run.centres, truth, camera.recording.intrinsics.fx, core::Radians(run.level_deg));
    s.status = run.status;
    s.lost_pairs = run.lost_pairs;
    s.tiles = run.tiles;
    s.seam_discord = run.seam_discord;
    s.level_deg = run.level_deg;
    if (run.status == "ok") {
      core::WriteFileAtomic(core::PathOf(run_dir, files::kMosaicImage, run.method), core::EncodePng(run.mosaic));
      if (panorama) {  // Fig 7-9: each mosaic on the truth
        core::Image registered;
        s.panorama = eval::ScoreAgainstPanorama(run.mosaic, landmarks, *panorama, &registered);
        if (s.panorama->status == "ok")
          core::WriteFileAtomic(core::PathOf(run_dir, files::kMosaicRegistered, run.method), core::EncodePng(registered));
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
  core::WriteRecordingFile(run_dir, files::kMosaicPath, paths);     // Fig 7-8
  core::WriteRecordingFile(run_dir, files::kMosaicTiming, timing);  // wall time: not in metrics.json
  return scores;
}

}  // namespace grove::app
