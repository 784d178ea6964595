// The conventions the Recording's files state (core/recording.h, docs/reference/recording.md), each checked
// against a run folder: a sentence a user builds on must be what the files hold.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/file_io.h"
#include "core/recording.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

// Each beam's direction in the LADAR's own frame, from the truth (world direction, and the pose
// at its scan's start: the scan: pass is straight, so the pose holds through the scan), beside
// the angles ladar/scans.csv gives it.
struct Beam {
  double angle_rad = 0.0, elevation_rad = 0.0;
  Eigen::Vector3d direction;
};

std::vector<Beam> BeamsInLadarFrame(const fs::path& run) {
  const std::vector<core::LadarBeam> scans = core::ReadLadarScans(run);
  const std::vector<core::CleanBeam> clean = core::ReadCleanBeams(run);
  const std::vector<core::StampedPose> poses = core::ReadPoses(run, core::files::kTrueLadarPoses);
  std::map<std::pair<int, int>, const core::LadarBeam*> by_beam;
  for (const core::LadarBeam& b : scans) by_beam[{b.scan, b.beam}] = &b;
  std::vector<Beam> out;
  for (const core::CleanBeam& c : clean) {
    const auto it = by_beam.find({c.scan, c.beam});
    if (it == by_beam.end() || c.scan >= static_cast<int>(poses.size())) continue;
    out.push_back({it->second->angle_rad, it->second->elevation_rad,
                   poses[static_cast<size_t>(c.scan)].pose.rotation.inverse() * c.direction});
  }
  return out;
}

// ladar/scans.csv's angle_rad: a line_2d scanner's beam is (0, cos a, sin a) in its frame (from
// +y towards +z, about its x axis, the travel); a spinning_3d scanner's is (cos e cos a, cos e sin
// a, sin e) (the azimuth from +x towards +y about z, the elevation from the xy plane).
TEST(ConventionsTest, TheLadarAnglesAreWhereTheFilesSayTheBeamsPoint) {
  testing::ScratchDir dir;
  const std::string grove = "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n";
  testing::WriteText(dir.path() / "line.yaml", grove + "sensors: {ladar: {pattern: line_2d, beams: 19, start_angle_deg: -30}}\n");
  testing::WriteText(dir.path() / "spin.yaml",
                     grove + "sensors: {ladar: {pattern: spinning_3d, channels: 4, azimuth_steps: 36}}\n");
  for (const char* name : {"line", "spin"}) {
    const auto r = testing::RunGrove(std::string("scan ") + name + ".yaml --out " + name + " --quiet", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::vector<Beam> line = BeamsInLadarFrame(dir.path() / "line");
  ASSERT_GT(line.size(), 100u);
  for (const Beam& b : line) {
    EXPECT_LT((b.direction - Eigen::Vector3d(0.0, std::cos(b.angle_rad), std::sin(b.angle_rad))).norm(), 1e-4)
        << b.angle_rad << ": " << b.direction.transpose();
  }
  const std::vector<Beam> spin = BeamsInLadarFrame(dir.path() / "spin");
  ASSERT_GT(spin.size(), 100u);
  for (const Beam& b : spin) {
    const Eigen::Vector3d said(std::cos(b.elevation_rad) * std::cos(b.angle_rad),
                               std::cos(b.elevation_rad) * std::sin(b.angle_rad), std::sin(b.elevation_rad));
    EXPECT_LT((b.direction - said).norm(), 1e-4) << b.angle_rad << ", " << b.elevation_rad << ": " << b.direction.transpose();
  }
  // And the sentence says so.
  EXPECT_NE(std::string(core::files::kLadarScans.frame).find("line_2d: (0, cos a, sin a)"), std::string::npos);
}

// A vehicle's mounts are metres from its rear-axle centre, which rides axle_height_m above the
// ground (sim/platform_options.h, docs/concepts.md): a LADAR at z_m 0.3 on a 0.5 m axle scans
// from 0.8 m over flat ground, and the vehicle's path is the axle's.
TEST(ConventionsTest, AMountsHeightIsAboveTheRearAxleCentre) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "v.yaml", R"(grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, duration_s: 1, camera: false, axle_height_m: 0.5,
            ladar_mount: {z_m: 0.3}}
sensors: {ladar: {rate_hz: 5}}
)");
  const auto r = testing::RunGrove("run v.yaml --out v --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<core::StampedPose> ladar = core::ReadPoses(dir.path() / "v", core::files::kTrueLadarPoses);
  const std::vector<core::StampedPose> vehicle = core::ReadPoses(dir.path() / "v", core::files::kTrueVehiclePath);
  ASSERT_FALSE(ladar.empty());
  ASSERT_FALSE(vehicle.empty());
  for (const core::StampedPose& p : ladar) EXPECT_NEAR(p.pose.translation.z(), 0.8, 1e-9) << p.t_s;
  for (const core::StampedPose& p : vehicle) EXPECT_NEAR(p.pose.translation.z(), 0.5, 1e-9) << p.t_s;
}

}  // namespace
}  // namespace grove
