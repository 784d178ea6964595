// Mosaics of a camera Recording's frames, each method on the same frames: the dissertation's
// crop-edge method (algos/mosaic/crop_edge.h) written as tiles, plain homography chaining
// (RANSAC homographies between neighbours, composed, each frame warped over the last), and
// OpenCV's Stitcher in SCANS mode (affine, its own features and bundle adjustment).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/png.h"
#include "core/recording.h"

namespace grove::algos {

struct MosaicOptions {
  bool enabled = false;
  std::string methods = "all";  // all, crop_edge, homography_chain or opencv_scans
  int features = 300;           // Harris corners per frame for the flow
  double blend_px = 8.0;        // crop edge: width of the seam's alpha ramp
  int tile_width = 640;         // Table 7-1: the mosaic image is 640×480
  int tile_height = 480;
  int first_frame = 0;
  int max_frames = 0;           // 0: to the Recording's end
  int stitch_every = 4;         // opencv_scans gets every n-th frame (it matches all pairs)
  void Visit(core::FieldVisitor& v);
};

struct MosaicRun {
  std::string method;
  std::string status = "ok";            // ok, or why it failed (then no image)
  std::vector<int> frames;              // Recording frame numbers placed
  std::vector<Eigen::Vector2d> centres;  // each placed frame's centre in mosaic pixels (empty: unknown)
  core::Image mosaic;                   // RGBA, alpha 0 where no frame reached
  Eigen::Vector2i origin = Eigen::Vector2i::Zero();  // the image's top-left in mosaic pixels
  int lost_pairs = 0;                   // neighbours whose motion could not be measured
  int tiles = 0;                        // crop edge: tiles written
  double ms_per_frame = 0.0;            // wall time, decoding excluded
};

// Runs the chosen methods over frames [first_frame, first_frame + max_frames). The crop-edge
// tiles go to `tile_folder` (r<row>_c<col>.png), which is created.
std::vector<MosaicRun> MosaicSequence(const core::CameraRecording& recording, const MosaicOptions& options,
                                      const std::filesystem::path& tile_folder);

// The crop-edge method alone on decoded frames (Recording frame numbers from `first_frame`):
// each frame's shift measured from the last (the last motion again where it cannot be), pasted
// at the rounded accumulated offset with its crop alpha. Tiles go to `tile_folder`; with an empty
// one the mosaic stays in memory.
MosaicRun CropEdgeMosaic(const std::vector<core::Image>& frames, int first_frame, const MosaicOptions& options,
                         const std::filesystem::path& tile_folder);

// OpenCV's Stitcher (SCANS) on RGB8 frames: the panorama (RGBA, alpha from its mask), or the
// failure in `status`.
core::Image StitchScans(const std::vector<core::Image>& frames, std::string* status);

}  // namespace grove::algos
