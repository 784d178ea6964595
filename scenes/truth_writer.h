// The grove's ground truth as the run folder holds it (DESIGN.md's truth/ files).
#pragma once

#include <filesystem>
#include <string>

#include "scenes/grove.h"

namespace grove::scenes {

// DESIGN.md's columns id, tree, x_m, y_m, z_base_m, height_m, volume_m3, hull_volume_m3, then
// footprint_area_m2, footprint_radius_m, row, index, replant (0/1).
std::string CanopiesCsv(const Grove& grove);
std::string FruitsCsv(const Grove& grove);  // id, tree, x_m, y_m, z_m, radius_m, ripe
std::string IdsYaml(const Grove& grove);    // the id scheme and the grove origin

// Writes truth/grove.glb, truth/canopies.csv, truth/fruits.csv and truth/ids.yaml under `run_dir`.
void WriteGroveTruth(const Grove& grove, const std::filesystem::path& run_dir);

}  // namespace grove::scenes
