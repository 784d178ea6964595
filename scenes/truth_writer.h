// The grove's ground truth in the Recording's truth/ tables (core/recording.h).
#pragma once

#include <filesystem>
#include <vector>

#include "core/recording.h"
#include "scenes/grove.h"

namespace grove::scenes {

std::vector<core::TrueCanopy> CanopyTable(const Grove& grove);  // a row per tree, truth/canopies.csv

// Writes truth/grove.glb, truth/canopies.csv, truth/fruits.csv and truth/ids.yaml under `run_dir`.
void WriteGroveTruth(const Grove& grove, const std::filesystem::path& run_dir);

}  // namespace grove::scenes
