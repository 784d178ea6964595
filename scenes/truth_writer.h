// The grove's ground truth as the run folder holds it (DESIGN.md's truth/ files).
#pragma once

#include <filesystem>
#include <string>

#include "scenes/grove.h"

namespace grove::scenes {

std::string CanopiesCsv(const Grove& grove);  // id, tree, x_m, y_m, z_base_m, height_m, volume_m3, hull_volume_m3
std::string FruitsCsv(const Grove& grove);    // id, tree, x_m, y_m, z_m, radius_m, ripe
std::string IdsYaml(const Grove& grove);      // the id scheme and the grove origin

// Writes truth/grove.glb, truth/canopies.csv, truth/fruits.csv and truth/ids.yaml under `run_dir`.
void WriteGroveTruth(const Grove& grove, const std::filesystem::path& run_dir);

}  // namespace grove::scenes
