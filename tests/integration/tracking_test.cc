// The trackers on a rendered sequence, scored against each feature's true motion: the sky mask
// leaves no feature without a surface, Lucas–Kanade tracks the canopy to a few pixels, the
// active mesh holds features through frames where they are hidden, and the metrics repeat.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/file_io.h"
#include "eval/metrics_json.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = R"(name: tracking_small
seed: 5
grove: {rows: 1, trees_per_row: 2, row_spacing_m: 6.0, canopy: {height_m: [2.2, 2.8], radius_m: [1.2, 1.6]}}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, speed_mps: 0.4, start_margin_m: 0.0, duration_s: 5.5,
            camera_mount: {z_m: 1.2, yaw_deg: 90}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 10, image_noise_sigma: 1.0}
pipeline:
  tracking: {enabled: true, features: 200, first_frame: 35}
)";

TEST(TrackingTest, TrackersOnARenderedSequenceAreScoredAgainstTheTrueMotion) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "t.yaml") << kScenario;
  const auto a = testing::RunGrove("run t.yaml --out a", dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  std::map<std::string, double> m;
  const fs::path metrics = dir.path() / "a/metrics.json";
  for (const auto& [key, value] : eval::FlattenMetrics(core::ReadFile(metrics), metrics.string())) {
    m[key] = std::strtod(value.c_str(), nullptr);
  }
  for (const char* t : {"lk", "active_mesh"}) {
    const std::string k = std::string("tracking.") + t + ".";
    EXPECT_GT(m.at(k + "features"), 50) << t;
    EXPECT_EQ(m.at(k + "no_truth"), 0) << t;  // the sky mask
    EXPECT_GT(m.at(k + "median_error_px"), 0.0) << t;
    EXPECT_LT(m.at(k + "median_error_px"), 20.0) << t;
    EXPECT_GE(m.at(k + "p95_error_px"), m.at(k + "median_error_px")) << t;
    EXPECT_GT(m.at(k + "mean_lifetime_frames"), 1.0) << t;
  }
  // One frame after detection Lucas–Kanade is within a couple of pixels of the true motion; it
  // then drifts (~0.5 px a frame here: corners on leaf silhouettes slide between the front and
  // the back surface), which is what error_by_age.csv shows.
  const std::string by_age = core::ReadFile(dir.path() / "a/tracking/error_by_age.csv");
  const size_t row = by_age.find("\nlk,1,");
  ASSERT_NE(row, std::string::npos) << by_age;
  EXPECT_LT(std::strtod(by_age.c_str() + row + 6, nullptr), 2.5);
  EXPECT_GT(m.at("tracking.active_mesh.held_through_occlusion"), 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "a/tracking/timing.csv").rfind("tracker,ms_per_frame\nlk,", 0), 0u);
  // Same scenario, same seed: the same metrics (timings stay out of metrics.json).
  const auto b = testing::RunGrove("run t.yaml --out b", dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(core::ReadFile(dir.path() / "b/metrics.json"), core::ReadFile(metrics));
}

}  // namespace
}  // namespace grove
