// Each sensor recorded along a known true trajectory into the run folder, as DESIGN.md lays it
// out. Shared by the platforms' simulation loop and the straight `grove scan` pass.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/panorama.h"
#include "core/recording.h"
#include "scenes/grove.h"
#include "sensors/camera.h"
#include "sensors/gps.h"
#include "sensors/ladar.h"
#include "sim/simulate.h"

namespace grove::sim {

// ladar/scans.csv, truth/ladar_clean.csv, truth/ladar_poses.tum: every whole scan in duration_s,
// or those of `scans` alone (a shard's).
LadarCounts RecordLadar(const sensors::LadarOptions& ladar, const scenes::Grove& grove, std::uint64_t seed,
                        const core::PoseAtTime& world_from_ladar, double duration_s, const std::filesystem::path& run_dir,
                        const std::optional<ScanRange>& scans = std::nullopt);

// gps/fixes.nmea for the antenna path over [0, duration_s]; returns the number of fixes.
int RecordGps(const sensors::GpsOptions& gps, const scenes::Grove& grove, std::uint64_t seed,
              const sensors::PositionAtTime& antenna_enu, double duration_s, const std::filesystem::path& run_dir);

// Frames at `times` posed by the true world_from_camera `pose_at` (also sampled over the exposure
// for motion blur), reported through `reported` (nullptr: exactly). camera/ and truth/ files, the
// whole-tree views (RecordTreeViews) among them; with
// `panorama`, also the true orthographic panorama of the canopy face along the path
// (truth/panorama.png, panorama_ids.png and panorama.yaml; see PanoramaAlongPath).
int RecordCamera(const sensors::CameraOptions& camera, const scenes::Grove& grove, std::uint64_t seed,
                 const std::vector<double>& times, const core::PoseAtTime& pose_at, const ReportedPoseModel* reported,
                 const std::filesystem::path& run_dir, const core::ProgressFn& progress = {}, bool panorama = false);

// Whole-tree views, as a field photographer takes them (CitDet's front and back of each tree),
// through the run's own camera (`renderer`, its lens): of up to kTreeViewTrees trees spread along
// the grove, a view from the south and one from the north, level at half the tree's height,
// looking at its trunk from the nearest distance at which the tree's box (its crown's reach about
// the trunk on every side, its height) lies wholly in the frame, but no farther out than the
// alley's middle when the grove has more than one row. Their ids into truth/tree_views/ and their
// poses into truth/tree_views.csv; returns the views' count.
inline constexpr int kTreeViewTrees = 3;
int RecordTreeViews(sensors::CameraRenderer& renderer, const scenes::Grove& grove, const std::filesystem::path& run_dir);

// The orthographic view of the canopy face that a camera travelling through `world_from_camera`
// (in order) sees: x along the travel (the positions' principal direction), z the mean optical axis made
// orthogonal to it, origin the first position; at fx / `depth_m` pixels per metre, covering every
// frame's footprint at that depth. nullopt unless the pass is straight (every position within
// max(0.25 m, 5 % of the travel) of that line, the optical axes within about 25° of their mean)
// and at least 5 cm long, and the panorama at most 4096 px high.
std::optional<core::PanoramaView> PanoramaAlongPath(const std::vector<core::Rigid3d>& world_from_camera,
                                                    const core::CameraModel& model, double depth_m);

// k / rate_hz for every k with k / rate_hz ≤ duration_s.
std::vector<double> ScheduleTimes(double rate_hz, double duration_s);

// The Recording's pose `file` (a truth/ path) of `pose_at` every `step_s` over [0, duration_s],
// under the comment `what`.
void WritePoseTrack(const std::filesystem::path& run_dir, const core::RecordingFile& file, std::string_view what,
                    const core::PoseAtTime& pose_at, double duration_s, double step_s);

}  // namespace grove::sim
