// The Recording: every file of a run folder — its path, what it holds (columns, units) and in
// which frame — with the one reader and the one writer of each. The sensor side is what a real
// robot would have logged, for the algorithms; truth/ is what only a simulator knows, for the
// scores; the stages' outputs follow. Every path in the project comes from RecordingFiles().
// Readers throw InputError naming the file, line and key of what is missing or malformed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/camera_model.h"
#include "core/file_io.h"
#include "core/geodesy.h"
#include "core/nmea.h"
#include "core/panorama.h"
#include "core/png.h"
#include "core/tum.h"

namespace grove::core {

// ---- The files -----------------------------------------------------------------------------------

enum class FileSide {
  kRun,     // about the run: the scenario, an import's account of its log
  kSensor,  // what the robot logged: the only input of the algorithms
  kTruth,   // what only the simulator knows: the scores' input, never the algorithms'
  kStage,   // a pipeline stage's output
};

struct RecordingFile {
  std::string_view path;  // under the run folder; NNNNNN: a frame's number, <name>: a method's
  FileSide side;
  std::string_view contents;  // columns or keys, with their units
  std::string_view frame;     // the coordinate frame and the clock of its values
};

namespace files {
// The run.
inline constexpr RecordingFile kScenario{"scenario.yaml", FileSide::kRun,
                                         "the resolved scenario: every default, the seed, the program version", ""};
inline constexpr RecordingFile kImport{"import.yaml", FileSide::kRun,
                                       "what `grove import` read and assumed: source, counts, origin, utc_start_unix_s",
                                       "origin: WGS-84 of the local frame's (0, 0, 0); utc_start_unix_s: UTC of t = 0"};
inline constexpr RecordingFile kShard{"shard.yaml", FileSide::kRun,
                                      "index, count, first_scan, end_scan: this run is shard index of count (grove run "
                                      "--shard), its LADAR the scans [first_scan, end_scan) of the whole drive",
                                      "scan numbers as the unsharded run's"};
// The sensors.
inline constexpr RecordingFile kCameraFrame{"camera/NNNNNN.png", FileSide::kSensor,
                                            "RGB8 frames as the camera delivers them (distorted, noisy)",
                                            "frame k at poses.tum's row k"};
inline constexpr RecordingFile kIntrinsics{"camera/intrinsics.yaml", FileSide::kSensor,
                                           "width, height (px), fx, fy, cx, cy, skew (px), distortion [k1 k2 p1 p2 k3]",
                                           "pixel (0, 0) the centre of the top-left pixel"};
inline constexpr RecordingFile kCameraPoses{"camera/poses.tum", FileSide::kSensor,
                                            "t tx ty tz qx qy qz qw (s, m): one per frame, as the robot reports it",
                                            "world_from_camera (x right, y down, z along the view); the run's clock"};
inline constexpr RecordingFile kPoseUncertainty{"camera/pose_uncertainty.yaml", FileSide::kSensor,
                                                "position_sigma_m, rotation_sigma_deg: the per-frame error the robot states",
                                                "per axis"};
inline constexpr RecordingFile kLadarScans{
    "ladar/scans.csv", FileSide::kSensor, "t_s, scan, beam, angle_rad, range_m[, elevation_rad] (no return: max range)",
    "the LADAR's frame: line_2d: (0, cos a, sin a), the angle a from +y towards +z about its x axis (the travel); spinning_3d: "
    "(cos e cos a, cos e sin a, sin e), the azimuth a from +x towards +y about z, the elevation e from its xy plane"};
inline constexpr RecordingFile kGpsFixes{"gps/fixes.nmea", FileSide::kSensor, "NMEA 0183 GGA + RMC per fix",
                                         "WGS-84, UTC; the antenna"};
inline constexpr RecordingFile kOdometry{
    "odometry/positions.csv", FileSide::kSensor,
    "t_s, x_m, y_m, z_m: a log's positions where it has no GPS (0: a coordinate it does not give)",
    "the local frame; the run's clock"};
inline constexpr RecordingFile kArmShots{
    "arm/shots.csv", FileSide::kSensor,
    "shot, reached (0/1), ik_position_error_m, capture_t_s, tx, ty, tz (the camera's planned position, m)",
    "world ENU; the run's clock"};
inline constexpr RecordingFile kArmJoints{"arm/joints.csv", FileSide::kSensor,
                                          "t_s, q1 … q7 (rad): the joints at each reached shot", "the run's clock"};
inline constexpr RecordingFile kArmMjcf{"arm/arm.xml", FileSide::kSensor,
                                        "the arm's MJCF: trailer parked, camera mounted, servos holding the \"home\" key",
                                        "world ENU"};
// The truth.
inline constexpr RecordingFile kTrueGrove{"truth/grove.glb", FileSide::kTruth,
                                          "every leaf, fruit, trunk and the ground as glTF 2.0 meshes, by id",
                                          "Y-up (glTF) under a root node world_z_up that turns it back to ENU"};
inline constexpr RecordingFile kTrueCanopies{
    "truth/canopies.csv", FileSide::kTruth,
    "id, tree, x_m, y_m, z_base_m, height_m, volume_m3 (envelope), hull_volume_m3, footprint_area_m2, "
    "footprint_radius_m, row, index, replant (0/1), leaf_area_m2 (one-sided, every leaf)",
    "world ENU, the trunk's base"};
inline constexpr RecordingFile kTrueFruits{"truth/fruits.csv", FileSide::kTruth, "id, tree, x_m, y_m, z_m, radius_m, ripe (0/1)",
                                           "world ENU, the fruit's centre"};
inline constexpr RecordingFile kTrueIds{"truth/ids.yaml", FileSide::kTruth,
                                        "the id scheme (class, tree, instance bits) and the origin",
                                        "origin: WGS-84 of the local frame's (0, 0, 0)"};
inline constexpr RecordingFile kTrueCameraPoses{"truth/camera_poses.tum", FileSide::kTruth,
                                                "t tx ty tz qx qy qz qw: the true pose of each frame",
                                                "world_from_camera; the run's clock"};
inline constexpr RecordingFile kTrueDepth{"truth/depth/NNNNNN.png", FileSide::kTruth,
                                          "16-bit depth along the optical axis, mm (0: no surface)",
                                          "camera/NNNNNN.png's pixels, as delivered (distorted): what each one shows"};
inline constexpr RecordingFile kTrueIdImage{"truth/ids/NNNNNN.png", FileSide::kTruth,
                                            "RGBA8: the 32-bit id little-endian (R the low byte), 0 = sky",
                                            "camera/NNNNNN.png's pixels, as delivered (distorted): what each one shows"};
inline constexpr RecordingFile kTrueOccluderPoses{
    "truth/occluder_poses.csv", FileSide::kTruth,
    "frame, occluder, t_s, tx, ty, tz, qx, qy, qz, qw: each swaying occluder per frame",
    "world_from_rest (the occluder's pose against its rest pose)"};
inline constexpr RecordingFile kTrueLadarClean{
    "truth/ladar_clean.csv", FileSide::kTruth,
    "t_s, scan, beam, range_m, id, ox_m, oy_m, oz_m, dx, dy, dz: each beam before noise", "world ENU: origin and unit direction"};
inline constexpr RecordingFile kTrueLadarPoses{"truth/ladar_poses.tum", FileSide::kTruth,
                                               "t tx ty tz qx qy qz qw at each scan's start", "world_from_ladar"};
inline constexpr RecordingFile kTrueArmCameraPath{"truth/arm_camera_path.tum", FileSide::kTruth,
                                                  "t tx ty tz qx qy qz qw at 20 Hz", "world_from_camera on the arm"};
inline constexpr RecordingFile kTrueVehiclePath{"truth/vehicle_path.tum", FileSide::kTruth, "t tx ty tz qx qy qz qw at 20 Hz",
                                                "world_from_vehicle (rear axle), or the scan pass's carrier"};
inline constexpr RecordingFile kTruePanorama{
    "truth/panorama.png", FileSide::kTruth,
    "RGB8: the true panorama of the canopy face along the path (pushbroom or orthographic: panorama.yaml)",
    "panorama.yaml's view"};
inline constexpr RecordingFile kTruePanoramaIds{"truth/panorama_ids.png", FileSide::kTruth, "RGBA8 ids of panorama.png",
                                                "panorama.yaml's view"};
inline constexpr RecordingFile kTruePanoramaView{"truth/panorama.yaml", FileSide::kTruth,
                                                 "the panorama's world_from_view, depth_m, px_per_m, x0_m, y0_m, width, height",
                                                 "world ENU (core/panorama.h)"};
inline constexpr RecordingFile kTrueTreeViews{
    "truth/tree_views.csv", FileSide::kTruth,
    "view, tree, side, tx, ty, tz, qx, qy, qz, qw: the whole-tree views of a camera run, through its camera "
    "(camera/intrinsics.yaml), the tree filling the frame from the alley south and north of it",
    "world_from_camera (x right, y down, z along the view)"};
inline constexpr RecordingFile kTrueTreeViewIds{"truth/tree_views/NNNNNN.png", FileSide::kTruth,
                                                "RGBA8: each view's ids as truth/ids (NNNNNN = view)",
                                                "camera/NNNNNN.png's pixels, as delivered (distorted)"};
// The stages.
inline constexpr RecordingFile kMetrics{"metrics.json", FileSide::kStage,
                                        "every stage's scores (docs/concepts.md, \"What a run folder holds\")", ""};
inline constexpr RecordingFile kReconVertices{"recon/vertices.csv", FileSide::kStage,
                                              "method, frame, id, x_m, y_m, z_m, true_x_m, true_y_m, true_z_m, error_m, views",
                                              "world ENU"};
inline constexpr RecordingFile kReconTiming{
    "recon/timing.csv", FileSide::kStage,
    "method, front_end, matching_s, solve_s, total_s (wall time, summed over the frame pairs): its front end's matching, "
    "its own solve, and what running that method alone costs (bundle_adjusted's with Plücker's solve)",
    ""};
inline constexpr RecordingFile kReconSurface{"recon/surface_<name>.ply", FileSide::kStage,
                                             "a method's surface grid as a triangle mesh", "world ENU"};
inline constexpr RecordingFile kTrackingTiming{"tracking/timing.csv", FileSide::kStage, "tracker, ms_per_frame (wall time)", ""};
inline constexpr RecordingFile kTrackingLifetimes{"tracking/lifetimes.csv", FileSide::kStage,
                                                  "tracker, lifetime_frames: one row per feature", ""};
inline constexpr RecordingFile kTrackingErrorByAge{
    "tracking/error_by_age.csv", FileSide::kStage,
    "tracker, frames_since_start, mean_endpoint_error_px, samples (Figs 6-4, 6-14)", ""};
inline constexpr RecordingFile kDetections{
    "detection/detections.csv", FileSide::kStage,
    "detector, frame, u_px, v_px: every fruit detection of the built-in detectors (leaf_points, shape, colour), as "
    "metrics.json's detection section scores them (docs/concepts.md, \"Scoring fruit detections\")",
    "camera/NNNNNN.png's pixels: the top-left pixel's centre at (0, 0)"};
inline constexpr RecordingFile kMosaicImage{"mosaic/<name>.png", FileSide::kStage, "a method's mosaic of the row",
                                            "the mosaic's pixels"};
inline constexpr RecordingFile kMosaicRegistered{"mosaic/registered/<name>.png", FileSide::kStage,
                                                 "a mosaic registered onto the true panorama (Fig 7-9)", "panorama.yaml's view"};
inline constexpr RecordingFile kMosaicTiles{"mosaic/crop_edge_tiles", FileSide::kStage, "crop_edge_gps's tiles, one PNG each",
                                            "the mosaic's pixels"};
inline constexpr RecordingFile kMosaicPath{"mosaic/path.csv", FileSide::kStage,
                                           "method, frame, x_px, y_px, true_x_px, true_y_px (Fig 7-8)", "the mosaic's pixels"};
inline constexpr RecordingFile kMosaicTiming{"mosaic/timing.csv", FileSide::kStage, "method, ms_per_frame (wall time)", ""};
inline constexpr RecordingFile kLadarPoints{"ladar/points.ply", FileSide::kStage,
                                            "binary PLY: the measured cloud, float x y z, …, int canopy (−1 ground or clutter)",
                                            "the local frame"};
inline constexpr RecordingFile kVolumetryCanopies{
    "volumetry/canopies.csv", FileSide::kStage,
    "canopy, row, tree, trees_held, delaunay_m3, convex_hull_m3, alpha_shape_m3, height_m, true_hull_m3, "
    "true_envelope_m3, true_height_m, width_m, azimuth_coverage, height_coverage, seen",
    "the local frame"};
inline constexpr RecordingFile kVolumetryGeoJson{"volumetry/canopies.geojson", FileSide::kStage,
                                                 "the canopies as GeoJSON points with their measures", "WGS-84"};
inline constexpr RecordingFile kVolumetryVolumeGrid{"volumetry/canopy_volume.tif", FileSide::kStage,
                                                    "GeoTIFF: canopy volume per cell, m³", "UTM of the origin"};
inline constexpr RecordingFile kVolumetryVariability{"volumetry/volume_variability.tif", FileSide::kStage,
                                                     "GeoTIFF: the canopies' volumes, inverse-distance weighted (Fig 9-17)",
                                                     "UTM of the origin"};
inline constexpr RecordingFile kVolumetryHedgerow{
    "volumetry/hedgerow.csv", FileSide::kStage,
    "row, along_m, height_m, width_m, cross_section_m2, points: the hedgerow's slices", "the local frame"};
}  // namespace files

// Every file above, in that order (`grove files` and docs/reference/recording.md list them).
std::span<const RecordingFile> RecordingFiles();
std::string_view SideName(FileSide side);  // "run", "sensor", "truth", "stage"

// The file's path under `run_dir`; `part` fills NNNNNN (a frame number, zero-padded to six) or
// <name>. RuntimeError when the file has no such placeholder, or `part` is missing for one.
std::filesystem::path PathOf(const std::filesystem::path& run_dir, const RecordingFile& file);
std::filesystem::path PathOf(const std::filesystem::path& run_dir, const RecordingFile& file, int frame);
std::filesystem::path PathOf(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view name);
// Whether the run has the file (a file per frame: its first frame's).
bool Has(const std::filesystem::path& run_dir, const RecordingFile& file);
// The paths of those of `files` the run lacks, in order (a command names them before any work).
std::vector<std::string> MissingFiles(const std::filesystem::path& run_dir, std::span<const RecordingFile* const> files);

// Writes `bytes` as the file (atomically: core/file_io.h), for the files whose format their
// writer owns (the scenario, the glb, the arm's CSVs and MJCF, the stages' outputs).
void WriteRecordingFile(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view bytes);

// ---- camera/ ---------------------------------------------------------------------------------------

// What the robot states about the error of each reported pose: σ per axis of the per-frame noise
// (a constant bias, unknown to the robot, is not stated). Zero where the log states nothing.
struct PoseUncertainty {
  double position_m = 0.0;
  double rotation_deg = 0.0;
};

struct CameraRecording {
  CameraModel intrinsics;                     // camera/intrinsics.yaml
  std::vector<std::filesystem::path> frames;  // camera/NNNNNN.png in order
  std::vector<StampedPose> reported_poses;    // camera/poses.tum, one per frame
  PoseUncertainty pose_uncertainty;           // camera/pose_uncertainty.yaml, when the log has one
};
CameraRecording LoadCameraRecording(const std::filesystem::path& run_dir);

// Frames [first, first + count) decoded (count 0: to the end; fewer where the Recording ends).
std::vector<Image> LoadFrames(const CameraRecording& recording, int first, int count);

// camera/intrinsics.yaml.
std::string IntrinsicsYaml(const CameraModel& model);
CameraModel ParseIntrinsics(const std::string& text, const std::string& file);
void WriteIntrinsics(const std::filesystem::path& run_dir, const CameraModel& model);
CameraModel ReadIntrinsics(const std::filesystem::path& run_dir);

// camera/pose_uncertainty.yaml: InputError naming file, line and key for a missing, non-finite or
// negative value. ReadPoseUncertainty: nullopt where the log has none.
std::string PoseUncertaintyYaml(const PoseUncertainty& sigma);
PoseUncertainty ParsePoseUncertainty(const std::string& text, const std::string& file);
void WritePoseUncertainty(const std::filesystem::path& run_dir, const PoseUncertainty& sigma);
std::optional<PoseUncertainty> ReadPoseUncertainty(const std::filesystem::path& run_dir);

// A frame image of camera/, truth/depth/ or truth/ids/ (PNG).
void WriteFrameImage(const std::filesystem::path& run_dir, const RecordingFile& file, int frame, const Image& image);
Image ReadFrameImage(const std::filesystem::path& run_dir, const RecordingFile& file, int frame);

// A pose file (camera/poses.tum, truth/*.tum) under the comment "# <what>: t tx ty tz qx qy qz qw".
std::string TumText(std::string_view what, std::span<const StampedPose> poses);
void WritePoses(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view what,
                std::span<const StampedPose> poses);
std::vector<StampedPose> ReadPoses(const std::filesystem::path& run_dir, const RecordingFile& file);

// ---- ladar/, gps/, odometry/, import.yaml ----------------------------------------------------------

// One row of ladar/scans.csv.
struct LadarBeam {
  double t_s = 0.0;
  int scan = 0, beam = 0;
  double angle_rad = 0.0, elevation_rad = 0.0, range_m = 0.0;
};

// A Recording file's text built a row at a time: held until Write(), or, after Stream(), written
// to the file as it grows (a MiB at a time), so a long recording needs no more memory than a short
// one. Write() then completes the file and renames it into place (core::AtomicFile).
class RowText {
 public:
  RowText(const RecordingFile& file, std::string header);
  void Append(std::string_view row) {
    text_ += row;
    if (stream_ && text_.size() >= kSpillBytes) Spill();
  }
  const std::string& text() const { return text_; }  // what is not yet written
  void Stream(const std::filesystem::path& run_dir);
  void Write(const std::filesystem::path& run_dir);

 private:
  static constexpr size_t kSpillBytes = 1 << 20;
  void Spill();

  const RecordingFile* file_;
  std::string text_;
  std::unique_ptr<AtomicFile> stream_;
  bool streamed_ = false;  // the streamed file is complete
};

// ladar/scans.csv a row at a time: angles to 1e-9 rad, times to 1 µs, ranges to `range_decimals`
// places (the sensor's resolution); the elevation column only for a 3-D pattern.
class LadarScansWriter {
 public:
  explicit LadarScansWriter(bool with_elevation, int range_decimals = 6);
  void Add(const LadarBeam& beam);
  const std::string& text() const { return text_.text(); }
  void Stream(const std::filesystem::path& run_dir) { text_.Stream(run_dir); }  // RowText's
  void Write(const std::filesystem::path& run_dir) { text_.Write(run_dir); }

 private:
  bool with_elevation_;
  int range_decimals_;
  RowText text_;
};
// `spinning`, where given, is set to whether the file has the elevation column (spinning_3d).
std::vector<LadarBeam> ParseLadarScans(const std::string& text, const std::string& file, bool* spinning = nullptr);
std::vector<LadarBeam> ReadLadarScans(const std::filesystem::path& run_dir, bool* spinning = nullptr);
// The beam's unit direction in the LADAR's frame, as kLadarScans states it for each pattern.
Eigen::Vector3d BeamDirection(const LadarBeam& beam, bool spinning);

// One row of truth/ladar_clean.csv: the beam before noise, in the world.
struct CleanBeam {
  double t_s = 0.0;
  int scan = 0, beam = 0;
  double range_m = 0.0;  // the true range (the max range where nothing was hit)
  std::uint32_t id = 0;  // what it hit (core/ids.h); 0: nothing
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::UnitX();
};
class CleanBeamsWriter {
 public:
  CleanBeamsWriter();
  void Add(const CleanBeam& beam);
  const std::string& text() const { return text_.text(); }
  void Stream(const std::filesystem::path& run_dir) { text_.Stream(run_dir); }  // RowText's
  void Write(const std::filesystem::path& run_dir) { text_.Write(run_dir); }

 private:
  RowText text_;
};
std::vector<CleanBeam> ReadCleanBeams(const std::filesystem::path& run_dir);
// The same rows one at a time, none of them kept (a farm's drive has tens of millions).
void ForEachCleanBeam(const std::filesystem::path& run_dir, const std::function<void(const CleanBeam&)>& beam);

// gps/fixes.nmea: a GGA and an RMC sentence per fix (core/nmea.h).
void WriteGpsFixes(const std::filesystem::path& run_dir, std::span<const GnssFix> fixes);
std::vector<GnssFix> ReadGpsFixes(const std::filesystem::path& run_dir);

// odometry/positions.csv: every number to 1 µm / 1 µs; a coordinate the log does not give is
// written 0 (read back as 0).
struct OdometryPosition {
  double t_s = 0.0;
  double x_m = 0.0;
  std::optional<double> y_m, z_m;  // none: the log gives only the distance along x (a row)
};
void WriteOdometry(const std::filesystem::path& run_dir, std::span<const OdometryPosition> positions);
std::vector<OdometryPosition> ReadOdometry(const std::filesystem::path& run_dir);

// import.yaml: "# What `grove import <command>` read and assumed.", then "source: {key: 'path', …}",
// then the importer's own `account` (YAML lines; origin and utc_start_unix_s among them where the
// log has them).
void WriteImportRecord(const std::filesystem::path& run_dir, std::string_view command,
                       std::span<const std::pair<std::string, std::string>> sources, std::string_view account);

// Where a run's local frame sits on the Earth and when its clock starts. The one answer every
// stage uses: an imported log's (import.yaml; a log without an origin is unlocated), else the
// simulation's `simulated`.
struct FrameAndClock {
  Geodetic origin;
  double utc_start_unix_s = 0.0;
  bool located = true;
};
FrameAndClock ReadFrameAndClock(const std::filesystem::path& run_dir, const FrameAndClock& simulated);

// The files whose rows a drive's shards split between them, and `grove merge` joins.
inline constexpr const RecordingFile* kShardJoinedFiles[] = {&files::kLadarScans, &files::kTrueLadarClean,
                                                             &files::kTrueLadarPoses};

// One joined file of a shard as its run wrote it: its size and FNV-1a digest.
struct ShardFile {
  std::string path;  // relative to the run folder
  std::uintmax_t bytes = 0;
  std::uint64_t fnv1a64 = 0;
};
// The size and digest of `file` now (read a MiB at a time).
ShardFile MeasureShardFile(const std::filesystem::path& run_dir, const RecordingFile& file);

// shard.yaml: which shard of a drive a run folder is (grove run --shard), its scans, and each of
// its joined files that exists, measured (so that a merge refuses one changed or cut short).
struct ShardInfo {
  int index = 0, count = 1;
  int first_scan = 0, end_scan = 0;  // [first, end) of the whole drive's scans
  std::vector<ShardFile> files;      // kShardJoinedFiles that the run wrote; filled by WriteShard
};
void WriteShard(const std::filesystem::path& run_dir, const ShardInfo& shard);
// nullopt when the run is no shard; InputError naming the file and key when it is malformed.
std::optional<ShardInfo> ReadShard(const std::filesystem::path& run_dir);

// ---- truth/ ----------------------------------------------------------------------------------------

// One row of truth/canopies.csv (lengths to 1 µm).
struct TrueCanopy {
  std::uint32_t id = 0;  // the canopy's id (core/ids.h)
  int tree = 0;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  // the trunk's foot
  double height_m = 0.0, volume_m3 = 0.0, hull_volume_m3 = 0.0;
  double footprint_area_m2 = 0.0, footprint_radius_m = 0.0;
  int row = -1, index = -1;  // in the planting grid
  bool replant = false;
  std::optional<double> leaf_area_m2;  // one-sided, every leaf of the tree; none in files written before it
};
std::string CanopiesCsv(std::span<const TrueCanopy> canopies);
void WriteTrueCanopies(const std::filesystem::path& run_dir, std::span<const TrueCanopy> canopies);
std::vector<TrueCanopy> ReadTrueCanopies(const std::filesystem::path& run_dir);

// One row of truth/fruits.csv.
struct TrueFruit {
  std::uint32_t id = 0;
  int tree = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  bool ripe = false;
};
std::string FruitsCsv(std::span<const TrueFruit> fruits);
void WriteTrueFruits(const std::filesystem::path& run_dir, std::span<const TrueFruit> fruits);
std::vector<TrueFruit> ReadTrueFruits(const std::filesystem::path& run_dir);

// truth/ids.yaml: the id scheme of core/ids.h and the grove's origin; ReadGroveOrigin reads it back.
std::string IdsYaml(const Geodetic& origin);
void WriteIdsYaml(const std::filesystem::path& run_dir, const Geodetic& origin);
Geodetic ReadGroveOrigin(const std::filesystem::path& run_dir);

// One row of truth/occluder_poses.csv.
struct OccluderPose {
  int frame = 0, occluder = 0;
  double t_s = 0.0;
  Rigid3d world_from_rest;
};
class OccluderPosesWriter {
 public:
  OccluderPosesWriter();
  void Add(const OccluderPose& pose);
  void Write(const std::filesystem::path& run_dir) const;

 private:
  std::string text_;
};
std::vector<OccluderPose> ReadOccluderPoses(const std::filesystem::path& run_dir);

// truth/panorama.png, panorama_ids.png (RGBA ids) and panorama.yaml, which say where it lies.
struct TruePanoramaImages {
  PanoramaView view;
  Image rgb;  // RGB8
  Image ids;  // RGBA8, the id little-endian
};
void WriteTruePanorama(const std::filesystem::path& run_dir, const TruePanoramaImages& panorama);
// InputError when an image's size or format is not what panorama.yaml says.
TruePanoramaImages ReadTruePanorama(const std::filesystem::path& run_dir);

// One whole-tree view (truth/tree_views.csv) and its ids image (truth/tree_views/NNNNNN.png).
struct TreeView {
  int view = 0, tree = 0;
  std::string side;  // "south" or "north": where the camera stands
  Rigid3d world_from_camera;
};
void WriteTreeViews(const std::filesystem::path& run_dir, std::span<const TreeView> views, std::span<const Image> ids);
std::vector<TreeView> ReadTreeViews(const std::filesystem::path& run_dir);  // none when the run has no tree views
// InputError when the image is not RGBA8 of the camera's size.
Image ReadTreeViewIds(const std::filesystem::path& run_dir, const TreeView& view, int width, int height);

}  // namespace grove::core
