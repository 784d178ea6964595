// Sequential image mosaicing for a camera travelling past the canopy (dissertation ch. 7): the
// translation model (camera orthogonal to the row, travel along image x, small vibration in y),
// where the optical flow between frames is the camera's motion in pixels, and the crop-edge
// alignment of Fig 7-5 A: each new frame is cut along the line perpendicular to the line joining
// the two frame centres, halfway between them, and only the part around its own centre (where
// parallax is smallest) is kept, through an alpha channel, with the seam blended.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/png.h"

namespace grove::algos {

// The shift of image content from `from` to `to` (RGB8 frames of one size): the median flow of
// Harris corners tracked by Lucas–Kanade, after the dominant-flow outlier rule. The camera moved
// by its negative. nullopt when fewer than `min_tracks` corners were tracked.
std::optional<Eigen::Vector2d> FrameShift(const core::Image& from, const core::Image& to, int features = 300, int min_tracks = 8);

// Where the crop edge of a w×h frame meets the frame's border, in that frame's pixels: the
// perpendicular bisector of its centre and `previous_centre` (the last frame's centre in this
// frame's pixels). nullopt when the centres coincide or the bisector misses the frame.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> CropEdge(int width, int height,
                                                                    const Eigen::Vector2d& previous_centre);

// The alpha channel of the cropped frame: 1 on its own centre's side of the crop edge, 0 on the
// side between the centres (the region the dissertation flood-fills), a linear ramp `blend_px`
// wide across the edge; all 1 without a previous centre. Row-major, width·height values.
std::vector<float> CropAlpha(int width, int height, const std::optional<Eigen::Vector2d>& previous_centre, double blend_px);

// The parallax discord along a seam: the grey levels (luma, 0…255) of `current` at `seam` pixels
// against `previous` at current_to_previous(pixel), bilinear, where that falls inside it. Adds
// the absolute differences to `sum` and their number to `count`.
void AddSeamDiscord(const core::Image& previous, const core::Image& current, const Eigen::Matrix3d& current_to_previous,
                    const std::vector<Eigen::Vector2i>& seam, double* sum, long* count);

// The pixels of a w×h frame on its crop edge's blend ramp (CropAlpha with `previous_centre`, at
// least a pixel either side of the edge).
std::vector<Eigen::Vector2i> CropSeamPixels(int width, int height, const Eigen::Vector2d& previous_centre, double blend_px);

// A mosaic kept as fixed-size tiles in mosaic pixels: tile (row, col) covers x in
// [col·tile_width, (col + 1)·tile_width) and y likewise, numbered like a matrix (Fig 7-6 A) so
// tiles join without recomputation. With a `folder`, whenever the live tiles span more than twice
// the tile width the columns the newest frame does not touch are written there as
// r<row>_c<col>.png (RGBA; alpha 0 where nothing was pasted) and dropped from memory, and read
// back if a later frame reaches them again. Without one, every tile stays in memory.
class TiledMosaic {
 public:
  TiledMosaic(int tile_width, int tile_height, std::filesystem::path folder = {});
  // Blends `frame` (RGB8) in with its top-left corner at mosaic pixel `origin`: where nothing was
  // pasted yet the frame's pixel is taken whole, elsewhere mixed by `alpha` (CropAlpha's layout).
  // With `valid` (same layout), only the frame's pixels marked non-zero are pasted.
  void Paste(const core::Image& frame, const Eigen::Vector2i& origin, const std::vector<float>& alpha,
             const std::vector<std::uint8_t>* valid = nullptr);
  // Writes every tile still in memory (with a folder); the tile file names, sorted.
  std::vector<std::string> Finish();
  // The whole mosaic (RGBA, bounding box of the tiles) and its top-left in mosaic pixels.
  std::pair<core::Image, Eigen::Vector2i> Whole();
  int tiles_written() const { return tiles_written_; }

 private:
  struct Tile {
    core::Image rgba;
  };
  Tile& TileAt(int row, int col);
  void Flush(int keep_col_min, int keep_col_max);
  int tile_w_, tile_h_;
  std::filesystem::path folder_;
  std::map<std::pair<int, int>, Tile> live_;  // (row, col)
  std::set<std::pair<int, int>> on_disk_;
  int tiles_written_ = 0;
};

// Tiles r<row>_c<col>.png of a folder joined into one RGBA image (the bounding box of the tiles)
// and its top-left in mosaic pixels. Throws InputError on a misnamed or missized tile.
std::pair<core::Image, Eigen::Vector2i> JoinTiles(const std::filesystem::path& folder, int tile_width, int tile_height);

}  // namespace grove::algos
