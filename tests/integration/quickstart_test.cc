// The quickstart end to end: the run folder it leaves is complete, valid and reproducible.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_io.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

size_t Lines(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(QuickstartTest, RunFolderIsCompleteValidAndReproducible) {
  testing::ScratchDir dir;
  const std::string scenario = "'" GROVE_SOURCE_DIR "/scenarios/quickstart.yaml'";
  const auto a = testing::RunGrove("run " + scenario + " --out a", dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, "a\n");
  // The resolved scenario runs again to the same bytes: same scenario and seed, same output.
  const auto c = testing::RunGrove("run a/scenario.yaml --out c", dir.path());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  for (const char* f : {"scenario.yaml",          "truth/grove.glb",        "truth/canopies.csv",
                        "truth/fruits.csv",       "truth/ids.yaml",         "ladar/scans.csv",
                        "gps/fixes.nmea",         "truth/ladar_clean.csv",  "truth/ladar_poses.tum",
                        "truth/vehicle_path.tum", "camera/intrinsics.yaml", "camera/000000.png",
                        "camera/000060.png",      "camera/poses.tum",       "truth/camera_poses.tum",
                        "truth/depth/000060.png", "truth/ids/000060.png",   "metrics.json",
                        "ladar/points.ply",       "volumetry/canopies.csv", "volumetry/canopies.geojson",
                        "recon/vertices.csv"}) {
    EXPECT_TRUE(fs::exists(dir.path() / "a" / f)) << f;
    EXPECT_EQ(core::ReadFile(dir.path() / "a" / f), core::ReadFile(dir.path() / "c" / f)) << f;
  }
  EXPECT_EQ(Lines(core::ReadFile(dir.path() / "a/truth/canopies.csv")), 1u + 3u);  // header + 3 trees
  EXPECT_GT(Lines(core::ReadFile(dir.path() / "a/truth/fruits.csv")), 1u + 150u);
  EXPECT_EQ(Lines(core::ReadFile(dir.path() / "a/ladar/scans.csv")), 1u + 75u * 180u);  // 15 s at 5 Hz
  EXPECT_EQ(Lines(core::ReadFile(dir.path() / "a/gps/fixes.nmea")), 2u * 16u);          // GGA + RMC at 1 Hz
  const std::string metrics = core::ReadFile(dir.path() / "a/metrics.json");
  for (const char* key :
       {"\"plucker\"", "\"dlt\"", "\"eight_point\"", "\"eight_point_ransac\"", "\"opencv_5pt\"", "\"median_error_m\"",
        "\"outlier_share\"", "\"recon_control\"", "\"recon_matches\"", "\"reconstructed_fraction\"", "\"bundle_adjusted\"",
        "\"volumetry\"", "\"trees_found\"", "\"path_ate_m\""}) {
    EXPECT_NE(metrics.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(metrics.find("nan"), std::string::npos);
  const std::string report = testing::ValidateGltf(dir.path() / "a/truth/grove.glb");
  EXPECT_NE(report.find("\"errors\":0,\"warnings\":0,"), std::string::npos) << report;
}

}  // namespace
}  // namespace grove
