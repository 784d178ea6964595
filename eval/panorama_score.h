// Scoring a mosaic against the true panorama of the canopy face (truth/panorama.*, core/panorama.h).
// The mosaic is registered onto it through landmarks whose truth is known: three patches of every
// few frames, found in the mosaic by normalised cross-correlation at 1/4 resolution (the scorer's
// own search, apart from what the method says it did; coarse, because parallax scrambles a
// mosaic of a 3-D canopy at leaf scale) and projected onto the panorama from the frame's true pose
// at the panorama's depth. An affine map fitted to them (outliers dropped) brings the mosaic
// over the truth; SSIM and PSNR then compare the canopy pixels (leaf, fruit, trunk) both cover.
// The map's stretch and shear, and how far the landmarks stray from any affine map (a bend), are
// reported beside it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/panorama.h"
#include "core/png.h"

namespace grove::eval {

class CameraTruth;

struct TruePanorama {
  core::PanoramaView view;
  core::Image rgb;                 // RGB8
  std::vector<std::uint32_t> ids;  // per pixel; 0: sky
};

// truth/panorama.yaml, panorama.png and panorama_ids.png. Throws InputError naming the file.
TruePanorama LoadTruePanorama(const std::filesystem::path& run_dir);

// A patch of a frame and where its centre truly lies on the panorama.
struct PanoramaLandmark {
  int frame = 0;
  core::Image patch;         // RGB8
  Eigen::Vector2d truth_px;  // panorama pixel of the patch centre's ray at the panorama's depth
};

// Landmarks from about 16 of `frames` (Recording frame numbers, evenly spread), `load` decoding a
// frame (RGB8).
std::vector<PanoramaLandmark> PanoramaLandmarks(CameraTruth& truth, const TruePanorama& panorama, const std::vector<int>& frames,
                                                const std::function<core::Image(int)>& load);

struct PanoramaScore {
  std::string status = "ok";  // or why the mosaic could not be registered
  int landmarks = 0;          // found in the mosaic and kept by the fit
  double residual_px = 0.0;   // RMS of the kept landmarks about the affine map
  double scale = 0.0;         // √|det|: panorama px per mosaic px
  double aspect = 0.0;        // stretch of the mosaic's x over its y (1: none)
  double rotation_deg = 0.0;  // of the mosaic's x axis
  double shear_deg = 0.0;     // the mapped axes' angle less 90°
  double ssim = 0.0, psnr_db = 0.0;
  double canopy_compared = 0.0;  // of the panorama's canopy pixels, the share compared
};

// `mosaic`: RGBA8, alpha 0 where no frame reached. With `registered`, the mosaic warped onto the
// panorama (RGBA, alpha 0 outside it).
PanoramaScore ScoreAgainstPanorama(const core::Image& mosaic, const std::vector<PanoramaLandmark>& landmarks,
                                   const TruePanorama& truth, core::Image* registered = nullptr);

}  // namespace grove::eval
