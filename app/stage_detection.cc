// The fruit-detection stage: every detector on every frame, beside its chance level.
#include "app/stages.h"

#include <cstdio>
#include <vector>

#include "algos/detection/enhancement.h"
#include "algos/detection/fruit_detection.h"
#include "core/file_io.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

}  // namespace

eval::DetectionReport Detect(const Scenario& scenario, const std::filesystem::path& run_dir, CameraSide& camera) {
  const algos::DetectionOptions& o = scenario.pipeline.detection;
  o.Validate();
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
  const bool simulated = scenario.platform.type != sim::PlatformType::kRecording;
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
  std::string detections = "detector,frame,u_px,v_px\n";  // what was scored, for a scorer of one's own
  for (const auto& [detector, frames] :
       {std::pair<std::string, const std::vector<eval::FrameFruit>*>{"leaf_points", &by_leaf_points},
        {"shape", &by_shape},
        {"colour", &by_colour}}) {
    for (const eval::FrameFruit& f : *frames) {
      for (const Eigen::Vector2d& p : f.detections) {
        char line[96];
        std::snprintf(line, sizeof line, "%s,%d,%.6f,%.6f\n", detector.c_str(), f.frame, p.x(), p.y());
        detections += line;
      }
    }
    report.fruit[detector] = eval::ScoreFruitDetections(*frames, truth);
    report.fruit["chance_" + detector] =
        eval::ScoreFruitDetections(eval::ChanceDetections(*frames, width, height, scenario.seed, detector), truth);
  }
  core::WriteRecordingFile(run_dir, core::files::kDetections, detections);
  return report;
}

}  // namespace grove::app
