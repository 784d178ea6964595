// Platform Recordings end to end: the truth they carry agrees with their own frames, and the
// same scenario and seed give the same bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/camera_model.h"
#include "core/file_io.h"
#include "core/png.h"
#include "core/recording.h"
#include "core/tum.h"
#include "sensors/camera.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHarvest = R"(name: harvest_small
seed: 11
grove:
  rows: 1
  trees_per_row: 2
  row_spacing_m: 6
  canopy: {height_m: [2.4, 2.6], radius_m: [1.2, 1.4]}
  leaves: {area_density_m2_per_m3: 1.5}
  fruit: {per_tree: 80}
platform:
  type: arm
  arm:
    base_x_m: 0
    base_y_m: -2.7
    path: {tree: 1, shots: 8, width_m: 0.6, height_m: 0.4, stop_s: 1, standoff_m: 0.5}
    reported_pose_error: {position_m: 0.01}
sensors:
  camera: {preset: dissertation_table_8_1, image_noise_sigma: 2}
)";

constexpr const char* kScouting = R"(name: scouting_small
seed: 5
grove: {rows: 1, trees_per_row: 2, row_spacing_m: 6, leaves: {area_density_m2_per_m3: 1.0}}
platform:
  type: vehicle
  vehicle: {speed_mps: 1.0, duration_s: 6, start_margin_m: 0.5, vibration: {amplitude_m: 0.01}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 2}
  ladar: {rate_hz: 5}
  gps: {preset: dgps}
)";

TEST(PlatformTest, HarvestFramesAgreeWithTheFruitTruthAndRepeatByteForByte) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "h.yaml") << kHarvest;
  const auto a = testing::RunGrove("run h.yaml --out a", dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // 2 rows of 4 shots; the 0.4 m climb between the rows exceeds 10 in, so one shot is added.
  EXPECT_NE(
      a.err.find(
          "camera 9 frames (9 shots: 8 on the zigzag, 1 added so that no move exceeds max_step_in 10 in; every one reached)"),
      std::string::npos)
      << a.err;
  const fs::path run = dir.path() / "a";
  const core::CameraModel model = core::ReadIntrinsics(run);
  const auto poses = core::ParseTum(core::ReadFile(run / "truth/camera_poses.tum"), "camera_poses.tum");
  const auto reported = core::ParseTum(core::ReadFile(run / "camera/poses.tum"), "poses.tum");
  ASSERT_EQ(poses.size(), 9u);
  ASSERT_EQ(reported.size(), 9u);
  // Fruit centres projected with the true poses: where the depth there is the fruit's near side,
  // the id image names that fruit.
  std::istringstream fruits(core::ReadFile(run / "truth/fruits.csv"));
  std::string line;
  std::getline(fruits, line);
  struct Fruit {
    std::uint32_t id;
    Eigen::Vector3d c;
    double r;
  };
  std::vector<Fruit> list;
  while (std::getline(fruits, line)) {
    Fruit f;
    char comma;
    int tree, ripe;
    std::istringstream row(line);
    row >> f.id >> comma >> tree >> comma >> f.c.x() >> comma >> f.c.y() >> comma >> f.c.z() >> comma >> f.r >> comma >> ripe;
    list.push_back(f);
  }
  int checked = 0, agree = 0;
  double reported_offset = 0;
  for (size_t k = 0; k < poses.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", static_cast<int>(k));
    const core::Image ids = core::ReadPng(run / "truth/ids" / name);
    const core::Image depth = core::ReadPng(run / "truth/depth" / name);
    reported_offset += (reported[k].pose.translation - poses[k].pose.translation).norm();
    const core::Rigid3d camera_from_world = poses[k].pose.Inverse();
    for (const Fruit& f : list) {
      const Eigen::Vector3d p = camera_from_world * f.c;
      const auto px = model.Project(p);
      if (!px) continue;
      const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
      if (u < 0 || v < 0 || u >= model.width || v >= model.height) continue;
      const double d = *const_cast<core::Image&>(depth).Pixel16(u, v) / 1000.0;
      // The sphere's near side on the ray through its centre; nearer by more than the mesh's
      // facets and the depth's millimetre: a leaf or twig in front of it.
      const double front_z = (p.norm() - f.r) * p.z() / p.norm();
      if (d < front_z - 0.002 || d > p.z()) continue;
      ++checked;
      agree += sensors::IdFromRgba(&ids.data[(static_cast<size_t>(v) * ids.width + u) * 4]) == f.id;
    }
  }
  std::printf("fruit centres checked: %d, id agrees: %d\n", checked, agree);
  EXPECT_GT(checked, 10);
  // (On shoots a leaf may cut a fruit's near side where it hangs among them: 4 of 138 here.)
  EXPECT_GE(agree, 0.95 * checked) << agree << " of " << checked;
  EXPECT_GT(reported_offset / poses.size(), 0.005);  // the robot reports its pose with error
  // Same scenario, same seed: the same bytes.
  const auto b = testing::RunGrove("run h.yaml --out b", dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* f : {"camera/000005.png", "camera/poses.tum", "truth/camera_poses.tum", "truth/ids/000005.png",
                        "truth/depth/000005.png", "arm/shots.csv", "arm/joints.csv", "arm/arm.xml", "truth/grove.glb"}) {
    EXPECT_EQ(core::ReadFile(run / f), core::ReadFile(dir.path() / "b" / f)) << f;
  }
}

TEST(PlatformTest, ScoutingRecordingHasEverySensor) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "s.yaml") << kScouting;
  const auto r = testing::RunGrove("run s.yaml --out s", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("camera 13 frames, ladar 30 scans"), std::string::npos) << r.err;
  for (const char* f : {"camera/000012.png", "camera/intrinsics.yaml", "ladar/scans.csv", "gps/fixes.nmea",
                        "truth/vehicle_path.tum", "truth/ladar_clean.csv", "truth/ladar_poses.tum"}) {
    EXPECT_TRUE(fs::exists(dir.path() / "s" / f)) << f;
  }
  // What the sensors saw, drawn from the frames and the truth alone (no metrics.json needed).
  fs::remove(dir.path() / "s/metrics.json");
  const auto figures = testing::RunGrove("figures s", dir.path());
  ASSERT_EQ(figures.exit_code, 0) << figures.err;
  for (const char* f :
       {"sensor_camera_frames.png", "sensor_camera_frames.svg", "sensor_ladar_cloud.png", "sensor_ladar_cloud.svg"}) {
    EXPECT_TRUE(fs::exists(dir.path() / "s/figures" / f)) << f;
  }
  const std::string captions = core::ReadFile(dir.path() / "s/figures/captions.json");
  EXPECT_NE(
      captions.find("\"sensor_camera_frames\": \"The first, middle and last of the run's 13 camera frames (frames 0, 6, 12"),
      std::string::npos)
      << captions;
  EXPECT_NE(captions.find("\"sensor_ladar_cloud\": \"The LADAR's true returns"), std::string::npos) << captions;
  // Its scans are the run's summary's (30), those with a return apart.
  EXPECT_NE(captions.find(" beams in 30 scans, "), std::string::npos) << captions;
}

}  // namespace
}  // namespace grove
