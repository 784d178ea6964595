// The report's 3-D view of each run: the grove (truth/grove.glb), the LADAR returns coloured by
// the tree they hit, the reconstructed points beside their true positions and the sensors'
// paths, in three.js, each layer with a checkbox. Works offline from file://: the viewer
// (app/viewer/viewer.js bundled with three.js, built beside the grove binary) is copied to
// DIR/viewer/grove-viewer.js and each run's data is a script, DIR/viewer/run-N.data.js.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grove::app {

// For each of `folders` (from FindResultFolders) the HTML of its 3-D view: empty for a sweep
// folder; for a run, the view and the layers it has and lacks (a missing file is a missing
// layer, never an error), or why there is no view (no layer at all; the viewer not built: then
// nothing is written). Writes out_dir/viewer/. Throws RuntimeError only when a file cannot be
// written.
std::vector<std::string> WriteRunViewers(const std::vector<std::filesystem::path>& folders, const std::filesystem::path& out_dir);

}  // namespace grove::app
