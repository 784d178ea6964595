// The scenario's pipeline: stages on a finished Recording. The algorithms read the robot's log
// only; scoring alone reads truth/ (and the truth-correspondence control, wired in here).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/progress.h"
#include "app/scenario.h"

namespace grove::app {

// Runs every enabled stage on the Recording in `run_dir`, writes metrics.json and recon/, and
// returns a summary for the command's one-line report (empty when nothing ran); each stage is
// announced on `progress` when one is given.
std::string RunPipeline(const Scenario& scenario, const std::filesystem::path& run_dir, Progress* progress = nullptr);

// The metrics.json sections the stages RunPipeline runs write: one per enabled stage whose input
// the Recording in `run_dir` has (recon, tracking, detection, mosaic: a camera; volumetry: LADAR
// scans with GPS fixes or odometry). Empty: RunPipeline writes no metrics.json.
std::vector<std::string> StageSections(const PipelineOptions& pipeline, const std::filesystem::path& run_dir);

}  // namespace grove::app
