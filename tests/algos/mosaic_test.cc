// Mosaicing on synthetic frames with known motion: a textured planar strip seen through a
// 320×240 window moved by known offsets, the crop edge on known centre pairs, and the tiles
// joined back into the mosaic they were cut from.
#include "algos/mosaic/crop_edge.h"
#include "algos/mosaic/sequence_mosaic.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/rng.h"
#include "eval/image_similarity.h"
#include "core/ids.h"
#include "eval/mosaic_score.h"
#include "eval/panorama_score.h"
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
    const std::uint8_t c[3] = {static_cast<std::uint8_t>(rng.UniformInt(0, 255)),
                               static_cast<std::uint8_t>(rng.UniformInt(0, 255)),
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
  // A plane has no parallax and the shifts are whole pixels: the seams agree to the pixel.
  EXPECT_LT(run.seam_discord, 0.5);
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

// The same synthetic row through both methods: a plane seen by a translating window has no
// parallax, so the crop edge (shifts) and the homography chain (full homographies, chained) must
// both find the true path, and each other's, to within a pixel.
TEST(MosaicTest, CropEdgeAndTheHomographyChainAgreeOnASyntheticRow) {
  const core::Image strip = Strip(1200, 300);
  std::vector<Eigen::Vector2i> offsets;
  for (int k = 0; k < 40; ++k) offsets.emplace_back(10 + 21 * k, 30 + static_cast<int>(std::lround(8 * std::sin(0.3 * k))));
  std::vector<core::Image> frames;
  for (const auto& o : offsets) frames.push_back(Window(strip, o.x(), o.y(), 320, 240));
  const MosaicRun crop = CropEdgeMosaic(frames, 0, MosaicOptions{}, {});
  const MosaicRun chain = HomographyChainMosaic(frames, 0, MosaicOptions{});
  ASSERT_EQ(chain.status, "ok");
  ASSERT_EQ(crop.centres.size(), frames.size());
  ASSERT_EQ(chain.centres.size(), frames.size());
  EXPECT_EQ(chain.lost_pairs, 0);
  eval::TrueImagePath path;
  for (size_t k = 0; k < offsets.size(); ++k) {
    path.centres.push_back((offsets[k] - offsets[0]).cast<double>() + Eigen::Vector2d(159.5, 119.5));
    path.travel_m.push_back(0.01 * k);
  }
  double worst_apart = 0.0;
  for (size_t k = 0; k < frames.size(); ++k) {
    // The chain's canvas keeps frame 0 where it is; the crop edge's path starts at frame 0's centre too.
    worst_apart = std::max(worst_apart, (chain.centres[k] - crop.centres[k]).norm());
  }
  const auto crop_score = eval::ScoreMosaicPath(crop.centres, path, 460.0),
             chain_score = eval::ScoreMosaicPath(chain.centres, path, 460.0);
  // Whole-pixel shifts of a plane: the crop edge's shift model is exact. The chain's eight
  // degrees of freedom per step, fitted to tracked corners, may drift a little as they chain
  // (0.6 px after 40 frames when written), but must stay within a pixel of the crop edge and the truth.
  EXPECT_LT(crop_score.path_error_px, 0.05);
  EXPECT_LT(crop_score.final_path_error_px, 0.05);
  EXPECT_LT(chain_score.path_error_px, 0.6);
  EXPECT_LT(worst_apart, 1.0);
  EXPECT_LT(chain.seam_discord, 1.0);  // the chain's border bands lie on the last frame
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
  EXPECT_FALSE(CropEdge(320, 240, Eigen::Vector2d(159.5, 119.5)));   // the same centre
  EXPECT_FALSE(CropEdge(320, 240, Eigen::Vector2d(1159.5, 119.5)));  // the bisector misses the frame

  // The alpha channel: kept on this frame's side, removed between the centres, ramped across.
  const std::vector<float> a = CropAlpha(320, 240, Eigen::Vector2d(199.5, 119.5), 8.0);
  EXPECT_EQ(a[100 * 320 + 170], 1.0f);
  EXPECT_EQ(a[100 * 320 + 190], 0.0f);
  EXPECT_NEAR(a[100 * 320 + 179], 0.5 + 0.5 / 8.0, 1e-6);  // 0.5 px before the edge
  EXPECT_NEAR(a[5 * 320 + 181], 0.5 - 1.5 / 8.0, 1e-6);
  const std::vector<float> diag = CropAlpha(320, 240, Eigen::Vector2d(189.5, 149.5), 0.0);
  EXPECT_EQ(diag[0], 1.0f);                // (0, 0): x + y < 309
  EXPECT_EQ(diag[239 * 320 + 319], 0.0f);  // (319, 239): between the centres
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

TEST(MosaicTest, SeamDiscordIsTheGreyLevelDifferenceWhereTheFramesMeet) {
  const core::Image a = Window(Strip(400, 300), 20, 20, 160, 120);
  core::Image b = a;
  for (auto& v : b.data) v = static_cast<std::uint8_t>(std::min(255, v + 10));
  const std::vector<Eigen::Vector2i> seam = CropSeamPixels(160, 120, Eigen::Vector2d(99.5, 59.5), 6.0);
  EXPECT_EQ(seam.size(), 120u * 6u);  // |x − 89.5| ≤ 3 on every row
  double sum = 0.0;
  long n = 0;
  AddSeamDiscord(a, a, Eigen::Matrix3d::Identity(), seam, &sum, &n);
  EXPECT_EQ(sum, 0.0);
  EXPECT_EQ(n, 720);
  sum = 0.0, n = 0;
  AddSeamDiscord(a, b, Eigen::Matrix3d::Identity(), seam, &sum, &n);
  double clipped = 0;  // where a channel was already above 245
  for (const auto& p : seam) {
    const std::uint8_t* pa = a.Pixel8(p.x(), p.y());
    const std::uint8_t* pb = b.Pixel8(p.x(), p.y());
    clipped += 10.0 - (0.299 * (pb[0] - pa[0]) + 0.587 * (pb[1] - pa[1]) + 0.114 * (pb[2] - pa[2]));
  }
  EXPECT_NEAR(sum / n, 10.0 - clipped / n, 1e-9);
  // Mapped off the previous frame: nothing compared.
  Eigen::Matrix3d away = Eigen::Matrix3d::Identity();
  away(0, 2) = 1000.0;
  sum = 0.0, n = 0;
  AddSeamDiscord(a, b, away, seam, &sum, &n);
  EXPECT_EQ(n, 0);
}

TEST(MosaicTest, LevellingTurnsThePathAndTheGpsAngleIsTheRollAgainstTheTravel) {
  const core::Image strip = Strip(1400, 300);
  std::vector<core::Image> frames;
  for (int k = 0; k < 20; ++k) frames.push_back(Window(strip, 10 + 15 * k, 30, 320, 240));
  const MosaicRun plain = CropEdgeMosaic(frames, 0, MosaicOptions{}, {});
  const MosaicRun level = CropEdgeMosaic(frames, 0, MosaicOptions{}, {}, 0.05);
  ASSERT_EQ(level.centres.size(), plain.centres.size());
  EXPECT_NEAR(level.level_deg, 0.05 * 180.0 / M_PI, 1e-12);
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(-0.05).toRotationMatrix();
  for (size_t k = 0; k < plain.centres.size(); ++k) {
    const Eigen::Vector2d expected = turn * (plain.centres[k] - plain.centres[0]);
    EXPECT_LT((level.centres[k] - level.centres[0] - expected).norm(), 1e-9) << k;
  }
  // The levelled path scores like the plain one once turned back, and runs level itself.
  eval::TrueImagePath path;
  for (size_t k = 0; k < frames.size(); ++k) {
    path.centres.emplace_back(159.5 + 15.0 * k, 119.5);
    path.travel_m.push_back(0.03 * k);
  }
  const eval::MosaicScore a = eval::ScoreMosaicPath(plain.centres, path, 460.0);
  const eval::MosaicScore b = eval::ScoreMosaicPath(level.centres, path, 460.0, 0.05);
  EXPECT_NEAR(a.path_error_px, b.path_error_px, 1e-9);
  EXPECT_NEAR(b.vertical_deviation_px_per_10m, 15.0 / 0.03 * 10.0 * std::sin(-0.05), 1.0);

  // GPS: a path climbing at 0.03 rad in the image under a level track is a 0.03 rad roll; a level
  // camera climbing 2 % sees its path turn by −atan(0.02) and needs no levelling.
  std::vector<Eigen::Vector2d> rolled, climbing;
  std::vector<double> times;
  for (int k = 0; k < 50; ++k) {
    rolled.emplace_back(8.0 * k, 8.0 * k * std::tan(0.03));
    climbing.emplace_back(8.0 * k, -8.0 * k * 0.02);
    times.push_back(0.1 * k);
  }
  std::vector<TrackPoint> flat, up;
  for (int s = 0; s <= 6; ++s) {
    flat.push_back({1.0 * s, Eigen::Vector3d(0.3 * s, 0.4 * s, 2.0)});           // north-east, level
    up.push_back({1.0 * s, Eigen::Vector3d(0.3 * s, 0.4 * s, 2.0 + 0.01 * s)});  // 2 % over 0.5 m/s
  }
  EXPECT_NEAR(*GpsLevelAngle(rolled, times, flat), 0.03, 1e-9);
  EXPECT_NEAR(*GpsLevelAngle(climbing, times, up), 0.0, 1e-9);
  EXPECT_FALSE(GpsLevelAngle(rolled, times, {flat.begin(), flat.begin() + 3}));  // ends before the frames
  EXPECT_FALSE(GpsLevelAngle(rolled, times, {}));
}

// A true panorama of strip texture (canopy everywhere) and landmarks cut from it, as if frames had
// shown exactly its patches.
eval::TruePanorama StripPanorama(std::vector<eval::PanoramaLandmark>* landmarks) {
  eval::TruePanorama t;
  t.rgb = Strip(900, 200);
  t.view.width = 900, t.view.height = 200;
  t.ids.assign(900 * 200, core::MakeId(core::IdClass::kLeaf, 1, 1));
  for (int x0 = 40; x0 + 160 <= 700; x0 += 60) {
    for (int y0 : {20, 60, 100}) {
      eval::PanoramaLandmark l;
      l.patch = Window(t.rgb, x0, y0, 160, 80);
      l.truth_px = Eigen::Vector2d(x0 + 79.5, y0 + 39.5);
      landmarks->push_back(std::move(l));
    }
  }
  return t;
}

TEST(PanoramaScoreTest, AMosaicThatIsThePanoramaShiftedRegistersExactly) {
  std::vector<eval::PanoramaLandmark> landmarks;
  const eval::TruePanorama truth = StripPanorama(&landmarks);
  // The mosaic: the panorama's [37, 737) × [11, 191) with a border of nothing around it.
  core::Image mosaic = core::Image::Make(760, 220, 4);
  for (int y = 0; y < 180; ++y) {
    for (int x = 0; x < 700; ++x) {
      std::copy(truth.rgb.Pixel8(x + 37, y + 11), truth.rgb.Pixel8(x + 37, y + 11) + 3, mosaic.Pixel8(x + 20, y + 15));
      mosaic.Pixel8(x + 20, y + 15)[3] = 255;
    }
  }
  core::Image registered;
  const eval::PanoramaScore s = eval::ScoreAgainstPanorama(mosaic, landmarks, truth, &registered);
  ASSERT_EQ(s.status, "ok");
  EXPECT_EQ(s.landmarks, static_cast<int>(landmarks.size()));
  EXPECT_LT(s.residual_px, 0.3);
  EXPECT_NEAR(s.scale, 1.0, 2e-3);
  EXPECT_NEAR(s.aspect, 1.0, 2e-3);
  EXPECT_NEAR(s.rotation_deg, 0.0, 0.05);
  EXPECT_NEAR(s.shear_deg, 0.0, 0.1);
  EXPECT_GT(s.ssim, 0.95);
  EXPECT_GT(s.psnr_db, 25.0);
  EXPECT_NEAR(s.canopy_compared, (700.0 - 6) * (180 - 6) / (900.0 * 200), 0.01);
  EXPECT_EQ(registered.width, 900);

  // Something else altogether: no landmark is found, and nothing is scored.
  core::Image other = core::Image::Make(760, 220, 4);
  const core::Image texture = Strip(760, 220);
  for (size_t i = 0; i < 760u * 220u; ++i) {
    std::copy(&texture.data[3 * i], &texture.data[3 * i] + 3, &other.data[4 * i]);
    other.data[4 * i + 3] = 255;
  }
  const eval::PanoramaScore none = eval::ScoreAgainstPanorama(other, landmarks, truth);
  EXPECT_EQ(none.status.rfind("not registered", 0), 0u) << none.status;
  EXPECT_EQ(none.ssim, 0.0);
}

}  // namespace
}  // namespace grove::algos
