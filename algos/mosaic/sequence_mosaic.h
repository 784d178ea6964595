// Mosaics of a camera Recording's frames, each method on the same frames: the dissertation's
// crop-edge method (algos/mosaic/crop_edge.h) written as tiles, plain homography chaining
// (RANSAC homographies between neighbours, composed, each frame warped over the last), and
// OpenCV's Stitcher in SCANS mode (affine, its own features and bundle adjustment).
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/png.h"
#include "core/recording.h"

namespace grove::algos {

enum class MosaicMethods { kAll, kCropEdge, kCropEdgeGps, kHomographyChain, kOpencvScans };  // the methods run
constexpr std::array<std::string_view, 5> ChoiceNames(MosaicMethods) {
  return {"all", "crop_edge", "crop_edge_gps", "homography_chain", "opencv_scans"};
}

struct MosaicOptions {
  bool enabled = false;
  MosaicMethods methods = MosaicMethods::kAll;
  int features = 300;     // Harris corners per frame for the flow
  double blend_px = 8.0;  // crop edge: width of the seam's alpha ramp
  int tile_width = 640;   // Table 7-1: the mosaic image is 640×480
  int tile_height = 480;
  int first_frame = 0;
  int max_frames = 0;                 // 0: to the Recording's end
  int stitch_every = 4;               // opencv_scans gets every n-th frame (it matches all pairs)
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

struct MosaicRun {
  std::string method;
  std::string status = "ok";                         // ok, or why it failed (then no image)
  std::vector<int> frames;                           // Recording frame numbers placed
  std::vector<Eigen::Vector2d> centres;              // each placed frame's centre in mosaic pixels (empty: unknown)
  core::Image mosaic;                                // RGBA, alpha 0 where no frame reached
  Eigen::Vector2i origin = Eigen::Vector2i::Zero();  // the image's top-left in mosaic pixels
  int lost_pairs = 0;                                // neighbours whose motion could not be measured
  int tiles = 0;                                     // crop edge: tiles written
  // Mean grey-level discord between neighbouring frames along the seams this method cut (the
  // crop edge's ramp; a chained frame's border), as the method placed them: parallax plus
  // misregistration. Negative: not known (the Stitcher's seams are its own).
  double seam_discord = -1.0;
  double level_deg = 0.0;     // crop_edge_gps: the turn applied to frames and path
  double ms_per_frame = 0.0;  // wall time, decoding excluded
};

// A position of the vehicle on the Recording's clock, in a local east-north-up frame (its GPS
// fixes; any point of the rigid vehicle: only the direction of travel and the climb are used).
struct TrackPoint {
  double t_s = 0.0;
  Eigen::Vector3d enu = Eigen::Vector3d::Zero();
};

// Runs the chosen methods over frames [first_frame, first_frame + max_frames). The crop-edge
// tiles go to `tile_folder` (r<row>_c<col>.png), which is created. crop_edge_gps runs (with "all"
// too) only with a `track` of at least two points over the frames' times.
std::vector<MosaicRun> MosaicSequence(const core::CameraRecording& recording, const MosaicOptions& options,
                                      const std::filesystem::path& tile_folder, const std::vector<TrackPoint>& track = {});

// The crop-edge method alone on decoded frames (Recording frame numbers from `first_frame`):
// each frame's shift measured from the last (the last motion again where it cannot be), pasted
// at the rounded accumulated offset with its crop alpha. Tiles go to `tile_folder`; with an empty
// one the mosaic stays in memory. Named crop_edge. With `level_rad`, every frame is turned by −level_rad about its
// centre and the path with it (crop_edge_gps; image y down, positive turns clockwise on screen).
MosaicRun CropEdgeMosaic(const std::vector<core::Image>& frames, int first_frame, const MosaicOptions& options,
                         const std::filesystem::path& tile_folder, double level_rad = 0.0);

// The homography chain alone on decoded frames: each frame's homography to the last (Harris +
// Lucas–Kanade, RANSAC at 3 px; the last one again where it fails), chained to frame 0 and warped
// onto one canvas. Named homography_chain; status "diverged …" where the chain blows up.
MosaicRun HomographyChainMosaic(const std::vector<core::Image>& frames, int first_frame, const MosaicOptions& options);

// The drift correction from GPS (ch. 7: a camera whose image x is not parallel to its travel
// makes the mosaic climb or sink, Fig 7-13): the angle of the flow path `centres` (mosaic px, at
// `times`) against the image x axis, less the angle the track climbs at over the same times (a
// level camera climbing by h over a travel d sees its path turn by −atan(h/d)): the camera's roll
// against the travel, which levels the mosaic. nullopt when the track does not span the frames
// or the path or the travel is shorter than 0.5 m / 50 px.
std::optional<double> GpsLevelAngle(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& times,
                                    const std::vector<TrackPoint>& track);

// OpenCV's Stitcher (SCANS) on RGB8 frames: the panorama (RGBA, alpha from its mask), or the
// failure in `status`.
core::Image StitchScans(const std::vector<core::Image>& frames, std::string* status);

}  // namespace grove::algos
