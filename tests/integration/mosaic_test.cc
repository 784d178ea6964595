// The mosaicing stage on a rendered row: every method's mosaic and path, the crop edge's tiles
// joined into its mosaic, the paths scored against the true image motion, and the metrics repeat.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "algos/mosaic/crop_edge.h"
#include "core/file_io.h"
#include "core/png.h"
#include "support/metrics.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = R"(name: mosaic_small
seed: 11
grove: {rows: 1, trees_per_row: 2, row_spacing_m: 6.0, canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]}}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, speed_mps: 0.4, start_margin_m: 0.0, duration_s: 5,
            vibration: {amplitude_m: 0.01, frequency_hz: 2.0, roll_amplitude_deg: 0, yaw_amplitude_deg: 0},
            camera_mount: {z_m: 1.4, yaw_deg: 90}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 1.0}
pipeline:
  mosaic: {enabled: true, first_frame: 10, tile_width: 200, tile_height: 160}
)";

TEST(MosaicStageTest, EveryMethodMosaicsTheRowAndItsPathIsScored) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "m.yaml") << kScenario;
  const auto r = testing::RunGrove("run m.yaml --out a", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path run = dir.path() / "a";
  const std::map<std::string, double> m = testing::ReadMetrics(run / "metrics.json");
  for (const char* method : {"crop_edge", "homography_chain"}) {
    const std::string k = std::string("mosaic.") + method + ".";
    EXPECT_EQ(m.at(k + "frames"), 41) << method;
    EXPECT_EQ(m.at(k + "lost_pairs"), 0) << method;
    EXPECT_GT(m.at(k + "path_error_px"), 0.0) << method;
    EXPECT_LT(m.at(k + "path_error_px"), 60.0) << method;  // ~8 px a frame over 40 frames
    EXPECT_NEAR(m.at(k + "path_error_m"), m.at(k + "path_error_px") * 1.9 / 460.0, m.at(k + "path_error_m") * 0.5);
    EXPECT_TRUE(fs::exists(run / "mosaic" / (std::string(method) + ".png"))) << method;
  }
  EXPECT_GT(m.at("mosaic.crop_edge.tiles"), 2);
  // The true panorama, and every mosaic registered onto it and compared.
  for (const char* file : {"truth/panorama.png", "truth/panorama_ids.png", "truth/panorama.yaml"}) {
    EXPECT_TRUE(fs::exists(run / file)) << file;
  }
  for (const char* method : {"crop_edge", "crop_edge_gps", "homography_chain", "opencv_scans"}) {
    const std::string k = std::string("mosaic.") + method + ".";
    ASSERT_TRUE(m.count(k + "ssim")) << method << " was not registered";
    EXPECT_GT(m.at(k + "ssim"), 0.05) << method;
    EXPECT_LT(m.at(k + "ssim"), 0.9) << method;  // a 3-D canopy's parallax: never the truth
    EXPECT_GT(m.at(k + "psnr_db"), 8.0) << method;
    EXPECT_GE(m.at(k + "registration_landmarks"), 6) << method;
    EXPECT_NEAR(m.at(k + "registration_scale"), 1.0, 0.35) << method;
    EXPECT_TRUE(fs::exists(run / "mosaic/registered" / (std::string(method) + ".png"))) << method;
  }
  EXPECT_GT(m.at("mosaic.crop_edge.seam_discord"), 0.0);
  EXPECT_EQ(m.count("mosaic.opencv_scans.seam_discord"), 0u);
  // The camera is level against its level travel: GPS finds next to nothing to take out.
  EXPECT_LT(std::abs(m.at("mosaic.crop_edge_gps.level_deg")), 0.5);
  EXPECT_EQ(m.at("mosaic.opencv_scans.frames"), 11);  // every 4th frame
  // The crop edge's tiles join into its mosaic.
  const auto [joined, origin] = algos::JoinTiles(run / "mosaic/crop_edge_tiles", 200, 160);
  const core::Image whole = core::ReadPng(run / "mosaic/crop_edge.png");
  EXPECT_EQ(joined.data, whole.data);
  const std::string path = core::ReadFile(run / "mosaic/path.csv");
  EXPECT_EQ(path.rfind("method,frame,x_px,y_px,true_x_px,true_y_px\ncrop_edge,10,", 0), 0u) << path.substr(0, 80);
  // Same scenario, same seed: the same metrics.
  const auto b = testing::RunGrove("run m.yaml --out b", dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(core::ReadFile(dir.path() / "b/metrics.json"), core::ReadFile(run / "metrics.json"));
}

}  // namespace
}  // namespace grove
