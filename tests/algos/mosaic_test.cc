// Mosaicing on synthetic frames with known motion: a textured planar strip seen through a
// 320×240 window moved by known offsets, the crop edge on known centre pairs, and the tiles
// joined back into the mosaic they were cut from.
#include "algos/mosaic/crop_edge.h"
#include "algos/mosaic/sequence_mosaic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "eval/image_similarity.h"
#include "eval/mosaic_score.h"
#include "support/test_support.h"

namespace grove::algos {
namespace {

// A strip of random coloured rectangles on a smooth background: corners everywhere.
core::Image Strip(int width, int height) {
  core::Image s = core::Image::Make(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = s.Pixel8(x, y);
      p[0] = static_cast<std::uint8_t>(90 + 40 * std::sin(x * 0.05));
      p[1] = static_cast<std::uint8_t>(110 + 40 * std::cos(y * 0.07));
      p[2] = 80;
    }
  }
  core::Rng rng = core::Rng::Stream(3, "test.strip");
  for (int k = 0; k < width * height / 600; ++k) {
    const int x0 = rng.UniformInt(0, width - 12), y0 = rng.UniformInt(0, height - 12);
    const int w = rng.UniformInt(4, 11), h = rng.UniformInt(4, 11);
    const std::uint8_t c[3] = {static_cast<std::uint8_t>(rng.UniformInt(0, 255)), static_cast<std::uint8_t>(rng.UniformInt(0, 255)),
                               static_cast<std::uint8_t>(rng.UniformInt(0, 255))};
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) std::copy(c, c + 3, s.Pixel8(x, y));
    }
  }
  return s;
}

core::Image Window(const core::Image& strip, int x0, int y0, int w, int h) {
  core::Image f = core::Image::Make(w, h, 3);
  for (int y = 0; y < h; ++y) std::copy(strip.Pixel8(x0, y0 + y), strip.Pixel8(x0, y0 + y) + 3 * w, f.Pixel8(0, y));
  return f;
}

TEST(MosaicTest, A_PlanarStripTranslatedByKnownOffsetsIsMosaickedExactly) {
  core::Image strip = Strip(1400, 300);
  testing::ScratchDir dir;
  std::vector<Eigen::Vector2i> offsets;
  for (int k = 0; k < 60; ++k) offsets.emplace_back(10 + 17 * k, 30 + static_cast<int>(std::lround(6 * std::sin(0.4 * k))));
  std::vector<core::Image> frames;
  for (const auto& o : offsets) frames.push_back(Window(strip, o.x(), o.y(), 320, 240));
  const MosaicRun run = CropEdgeMosaic(frames, 0, MosaicOptions{}, dir.path());
  ASSERT_EQ(run.centres.size(), frames.size());
  EXPECT_EQ(run.lost_pairs, 0);
  std::vector<Eigen::Vector2d> true_centres;
  double worst_shift = 0.0;
  for (size_t k = 0; k < frames.size(); ++k) {
    true_centres.push_back((offsets[k] - offsets[0]).cast<double>() + Eigen::Vector2d(159.5, 119.5));
    if (k > 0) {
      const Eigen::Vector2d moved = run.centres[k] - run.centres[k - 1];
      worst_shift = std::max(worst_shift, (moved - (offsets[k] - offsets[k - 1]).cast<double>()).norm());
    }
  }
  EXPECT_LT(worst_shift, 0.1);
  eval::TrueImagePath path;
  path.centres = true_centres;
  for (size_t k = 0; k < offsets.size(); ++k) path.travel_m.push_back(0.01 * k);
  const eval::MosaicScore score = eval::ScoreMosaicPath(run.centres, path, 460.0);
  EXPECT_LT(score.path_error_px, 0.5);
  EXPECT_GT(run.tiles, 1);
  // The joined mosaic against the strip where it was placed.
  const auto [image, origin] = JoinTiles(dir.path(), 640, 480);
  core::Image truth = core::Image::Make(image.width, image.height, 4), seen = truth;
  std::vector<std::uint8_t> mask(static_cast<size_t>(image.width) * image.height, 0);
  int differ = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const int sx = x + origin.x() + offsets[0].x(), sy = y + origin.y() + offsets[0].y();
      const std::uint8_t* m = &image.data[(static_cast<size_t>(y) * image.width + x) * 4];
      if (m[3] == 0 || sx < 0 || sy < 0 || sx >= strip.width || sy >= strip.height) continue;
      mask[static_cast<size_t>(y) * image.width + x] = 1;
      std::copy(strip.Pixel8(sx, sy), strip.Pixel8(sx, sy) + 3, truth.Pixel8(x, y));
      std::copy(m, m + 3, seen.Pixel8(x, y));
      differ += !std::equal(m, m + 3, strip.Pixel8(sx, sy));
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GE(*eval::Ssim(seen, truth, mask), 0.99);
}

TEST(MosaicTest, TheCropEdgeIsThePerpendicularBisectorOfTheCentres) {
  const auto vertical = CropEdge(320, 240, Eigen::Vector2d(199.5, 119.5));
  ASSERT_TRUE(vertical);
  EXPECT_LT((vertical->first - Eigen::Vector2d(179.5, 0)).norm(), 1e-9);
  EXPECT_LT((vertical->second - Eigen::Vector2d(179.5, 239)).norm(), 1e-9);
  // Moved diagonally: x + y = 309 through the midpoint (174.5, 134.5).
  const auto diagonal = CropEdge(320, 240, Eigen::Vector2d(189.5, 149.5));
  ASSERT_TRUE(diagonal);
  EXPECT_LT((diagonal->first - Eigen::Vector2d(309, 0)).norm(), 1e-9);
  EXPECT_LT((diagonal->second - Eigen::Vector2d(70, 239)).norm(), 1e-9);
  EXPECT_FALSE(CropEdge(320, 240, Eigen::Vector2d(159.5, 119.5)));  // the same centre
  EXPECT_FALSE(CropEdge(320, 240, Eigen::Vector2d(1159.5, 119.5)));  // the bisector misses the frame

  // The alpha channel: kept on this frame's side, removed between the centres, ramped across.
  const std::vector<float> a = CropAlpha(320, 240, Eigen::Vector2d(199.5, 119.5), 8.0);
  EXPECT_EQ(a[100 * 320 + 170], 1.0f);
  EXPECT_EQ(a[100 * 320 + 190], 0.0f);
  EXPECT_NEAR(a[100 * 320 + 179], 0.5 + 0.5 / 8.0, 1e-6);  // 0.5 px before the edge
  EXPECT_NEAR(a[5 * 320 + 181], 0.5 - 1.5 / 8.0, 1e-6);
  const std::vector<float> diag = CropAlpha(320, 240, Eigen::Vector2d(189.5, 149.5), 0.0);
  EXPECT_EQ(diag[0], 1.0f);                  // (0, 0): x + y < 309
  EXPECT_EQ(diag[239 * 320 + 319], 0.0f);    // (319, 239): between the centres
  for (float v : CropAlpha(320, 240, std::nullopt, 8.0)) ASSERT_EQ(v, 1.0f);
}

TEST(MosaicTest, TilesJoinedAgainAreTheUntiledMosaicByteForByte) {
  const core::Image strip = Strip(900, 500);
  testing::ScratchDir dir;
  TiledMosaic tiled(100, 80, dir.path()), whole(100, 80);
  // Forward, then back over tiles already written, and up across a tile row.
  const int xs[] = {300, 330, 370, 420, 470, 520, 560, 600, 640, 600, 500, 420, 300, 200, 120, 60};
  for (size_t k = 0; k < std::size(xs); ++k) {
    const int y = 120 - 9 * static_cast<int>(k);
    const core::Image frame = Window(strip, xs[k], y + 200, 160, 120);
    std::optional<Eigen::Vector2d> previous;
    if (k > 0) previous = Eigen::Vector2d(79.5 + xs[k - 1] - xs[k], 59.5 + 9);
    const auto alpha = CropAlpha(160, 120, previous, 6.0);
    tiled.Paste(frame, {xs[k], y}, alpha);
    whole.Paste(frame, {xs[k], y}, alpha);
  }
  const std::vector<std::string> names = tiled.Finish();
  EXPECT_GT(tiled.tiles_written(), static_cast<int>(names.size()));  // some were written twice
  EXPECT_NE(std::find(names.begin(), names.end(), "r-1_c1.png"), names.end());
  const auto [joined, joined_origin] = JoinTiles(dir.path(), 100, 80);
  const auto [untiled, untiled_origin] = whole.Whole();
  EXPECT_EQ(joined_origin, untiled_origin);
  EXPECT_EQ(joined.width, untiled.width);
  EXPECT_EQ(joined.height, untiled.height);
  EXPECT_TRUE(joined.data == untiled.data);
}

TEST(MosaicTest, ImageSimilarityHasItsKnownValues) {
  core::Image a = Strip(200, 100), b = a;
  std::vector<std::uint8_t> mask(200 * 100, 1);
  EXPECT_DOUBLE_EQ(*eval::Ssim(a, b, mask), 1.0);
  EXPECT_DOUBLE_EQ(*eval::PsnrDb(a, b, mask), 99.0);
  for (size_t i = 0; i < b.data.size(); ++i) b.data[i] = static_cast<std::uint8_t>(std::clamp(b.data[i] + 3, 0, 255));
  // +3 on every channel is +3 on luma: MSE 9 wherever nothing clipped.
  std::vector<std::uint8_t> unclipped(200 * 100, 0);
  for (size_t i = 0; i < unclipped.size(); ++i) {
    unclipped[i] = a.data[3 * i] <= 252 && a.data[3 * i + 1] <= 252 && a.data[3 * i + 2] <= 252;
  }
  EXPECT_NEAR(*eval::PsnrDb(a, b, unclipped), 10.0 * std::log10(255.0 * 255.0 / 9.0), 1e-6);
  EXPECT_LT(*eval::Ssim(a, b, mask), 1.0);
  EXPECT_FALSE(eval::PsnrDb(a, b, std::vector<std::uint8_t>(200 * 100, 0)));
  EXPECT_FALSE(eval::Ssim(a, b, std::vector<std::uint8_t>(200 * 100, 0)));
}

TEST(MosaicTest, PathScoresSeeAConstantOffsetAsNoErrorAndAVerticalDriftAsItsSlope) {
  eval::TrueImagePath path;
  std::vector<Eigen::Vector2d> est;
  for (int k = 0; k < 20; ++k) {
    path.centres.emplace_back(159.5 + 10 * k, 119.5);
    path.travel_m.push_back(0.05 * k);
    est.emplace_back(500 + 10 * k, 50 + 3.0 * (0.05 * k));  // 3 px per metre: 30 px per 10 m
  }
  path.depth_m = 2.0;
  const eval::MosaicScore s = eval::ScoreMosaicPath(est, path, 400.0);
  EXPECT_NEAR(s.drift_px_per_10m, 30.0, 1e-9);
  EXPECT_NEAR(s.vertical_deviation_px_per_10m, 30.0, 1e-9);
  EXPECT_NEAR(s.final_path_error_px, 3.0 * 0.95, 1e-9);
  EXPECT_NEAR(s.path_error_m, s.path_error_px * 2.0 / 400.0, 1e-12);
  EXPECT_FALSE(eval::ScoreMosaicPath({}, path, 400.0).has_path);
}

}  // namespace
}  // namespace grove::algos
