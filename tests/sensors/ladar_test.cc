#include "sensors/ladar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/file_io.h"
#include "core/recording.h"
#include "scenes/grove.h"
#include "tests/support/test_support.h"

namespace grove::sensors {
namespace {

using Eigen::Vector3d;

TEST(LadarTest, LinePatternSpansTheFieldCounterClockwiseInTheLateralPlane) {
  LadarOptions o;  // the dissertation's 180°, 180 beams, 5 Hz
  const BeamPattern p = MakeBeamPattern(o);
  ASSERT_EQ(p.directions.size(), 180u);
  EXPECT_TRUE(p.directions.front().isApprox(Vector3d(0, 1, 0)));  // +y: left
  EXPECT_TRUE(p.directions.back().isApprox(Vector3d(0, -1, 0), 1e-12));
  EXPECT_NEAR(p.directions[90].z(), std::sin(90 * std::numbers::pi / 179), 1e-12);  // up through the middle
  EXPECT_NEAR(p.angles_rad[1] - p.angles_rad[0], std::numbers::pi / 179, 1e-15);
  EXPECT_EQ(p.time_offsets_s.front(), 0.0);
  EXPECT_NEAR(p.time_offsets_s.back(), 0.1, 1e-12);  // half a turn of a 5 Hz mirror
  for (const auto& d : p.directions) EXPECT_NEAR(d.x(), 0.0, 1e-15);
}

TEST(LadarTest, SpinningPatternHasEveryChannelAtEveryAzimuth) {
  LadarOptions o;
  o.pattern = ScanPattern::kSpinning3d;
  o.channels = 16;
  o.azimuth_steps = 360;
  o.rate_hz = 10;
  const BeamPattern p = MakeBeamPattern(o);
  ASSERT_EQ(p.directions.size(), 16u * 360u);
  EXPECT_NEAR(p.elevations_rad.front(), -15 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(p.elevations_rad[15], 15 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(p.time_offsets_s[16 * 180], 0.05, 1e-12);
  EXPECT_EQ(o.BeamsPerScan(), 16 * 360);
}

TEST(LadarTest, NoiseStatisticsMatchTheConfiguredSigmaAndDropout) {
  LadarOptions o;
  o.noise.range_sigma_m = 0.02;
  o.noise.range_sigma_per_m = 0.001;  // σ = 0.02 + 0.001 · 10 = 0.03 at 10 m
  o.noise.dropout_probability = 0.1;
  const int n = 100000;
  double sum = 0, sum2 = 0;
  int dropped = 0, kept = 0;
  for (int i = 0; i < n; ++i) {
    core::Rng rng = core::Rng::Stream(3, "test", i);
    const double r = NoisyRange(o, true, 10.0, 1.0, rng);
    if (r == o.max_range_m) {
      ++dropped;
      continue;
    }
    ++kept;
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / kept, sd = std::sqrt(sum2 / kept - mean * mean);
  EXPECT_NEAR(mean, 10.0, 5 * 0.03 / std::sqrt(kept));
  EXPECT_NEAR(sd, 0.03, 5 * 0.03 / std::sqrt(2.0 * kept));
  const double p = 0.1;
  EXPECT_NEAR(dropped / double(n), p, 5 * std::sqrt(p * (1 - p) / n));
}

TEST(LadarTest, CalibrationIncidenceAndMaxRange) {
  LadarOptions o;
  o.noise.range_sigma_m = 0.0;
  o.noise.calibration_scale = 1.02;
  o.noise.calibration_offset_m = -0.05;
  core::Rng rng(1);
  EXPECT_NEAR(NoisyRange(o, true, 5.0, 1.0, rng), 1.02 * 5.0 - 0.05, 1e-12);
  EXPECT_EQ(NoisyRange(o, false, 0.0, 1.0, rng), 81.0);  // no return reads as max range
  EXPECT_EQ(NoisyRange(o, true, 90.0, 1.0, rng), 81.0);
  // Grazing incidence widens the spread: σ = 0.1 · (1/0.5 − 1) = 0.1 at 60°.
  o.noise = LadarNoiseOptions{};
  o.noise.range_sigma_m = 0.0;
  o.noise.incidence_sigma_m = 0.1;
  double sum2 = 0;
  for (int i = 0; i < 20000; ++i) {
    core::Rng r = core::Rng::Stream(9, "inc", i);
    sum2 += std::pow(NoisyRange(o, true, 20.0, 0.5, r) - 20.0, 2);
  }
  EXPECT_NEAR(std::sqrt(sum2 / 20000), 0.1, 0.005);
}

TEST(LadarTest, OutputIsTheSameForAnyThreadCountAndBeamsAreCastFromTheirOwnPose) {
  scenes::GroveOptions g;
  g.trees_per_row = 2;
  g.leaves.area_density_m2_per_m3 = 0.5;
  const scenes::Grove grove = scenes::BuildGrove(g, 2);
  const RayGeometry geometry = RayGeometry::FromGrove(grove);
  const EmbreeCaster caster(geometry);
  const core::PoseAtTime path = [](double t) {  // 0.5 m/s along x in the alley at y = −2
    return core::Rigid3d(Eigen::Quaterniond::Identity(), Vector3d(-1.0 + 0.5 * t, -2.0, 0.7));
  };
  std::string csv[3];
  for (int threads : {1, 2, 3}) {
    LadarOptions o;
    o.threads = threads;
    o.noise.dropout_probability = 0.05;
    LadarRecorder recorder(o);
    SimulateLadar(o, caster, 7, path, 0.0, 20, [&](std::span<const BeamRecord> scan) {
      recorder.Add(scan, path(scan.front().t_s));
      for (const BeamRecord& b : scan) {
        ASSERT_TRUE(b.ray.origin.isApprox(path(b.t_s).translation, 1e-12));
      }
    });
    const testing::ScratchDir dir;
    recorder.Write(dir.path());
    for (const auto& file : {core::files::kLadarScans, core::files::kTrueLadarClean, core::files::kTrueLadarPoses}) {
      csv[threads - 1] += core::ReadFile(core::PathOf(dir.path(), file));
    }
  }
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_EQ(csv[0], csv[2]);
  EXPECT_EQ(std::count(csv[0].begin(), csv[0].end(), '\n'), 3 + 2 * 20 * 180 + 20);
}

}  // namespace
}  // namespace grove::sensors
