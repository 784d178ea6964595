// The checks a cloud's georeferencing gets without truth (eval/cloud_checks.h): the ground's
// flatness, the agreement of the two halves of a pass, the trunks' tilt, the passes of a path.
#include "eval/cloud_checks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace grove::algos {
namespace {

using Eigen::Vector3d;

TEST(CloudChecksTest, GroundFlatnessAndTheHalvesAgreementHaveTheirKnownValues) {
  // A ground tilted 2° about x with 1 cm of noise, and a wall at y = 3 seen twice: the second time
  // (t ≥ 1) 4 cm further back, as a wrong clock or offset would put it.
  core::Rng rng = core::Rng::Stream(5, "test.cloud_checks");
  const double tilt = 2.0 * std::numbers::pi / 180.0;
  const Vector3d normal(0.0, -std::sin(tilt), std::cos(tilt));
  std::vector<Vector3d> points;
  std::vector<double> times;
  for (int i = 0; i < 4000; ++i) {
    const double x = rng.Uniform(-5, 5), y = rng.Uniform(-2, 2);
    const Vector3d on(x, y, y * std::tan(tilt));
    points.push_back(on + 0.01 * rng.Normal() * normal);
    times.push_back(i % 2 ? 0.5 : 1.5);
  }
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < 3000; ++i) {
      points.emplace_back(rng.Uniform(-2, 2), 3.0 + 0.04 * half, rng.Uniform(0.5, 2.5));
      times.push_back(half ? 1.5 : 0.5);
    }
  }
  const eval::CloudChecks c = eval::CheckCloud(points, times, normal, 0.0);
  EXPECT_EQ(c.ground_points, 4000);
  ASSERT_TRUE(c.ground_rms_m && c.ground_tilt_deg);
  EXPECT_NEAR(*c.ground_rms_m, 0.01, 0.0015);
  EXPECT_NEAR(*c.ground_tilt_deg, 2.0, 1e-9);
  ASSERT_TRUE(c.halves_agreement_m.has_value());
  EXPECT_GT(c.compared_points, 3000);
  // The wall's halves 4 cm apart; the ground's agree to its noise: the median lies between.
  EXPECT_GT(*c.halves_agreement_m, 0.005);
  EXPECT_LT(*c.halves_agreement_m, 0.045);
  // The wall alone: its halves' 4 cm, exactly.
  const std::vector<Vector3d> wall(points.begin() + 4000, points.end());
  const std::vector<double> wall_times(times.begin() + 4000, times.end());
  EXPECT_NEAR(*eval::CheckCloud(wall, wall_times, normal, 0.0).halves_agreement_m, 0.04, 1e-9);
  // Too few points near one another: no agreement figure.
  EXPECT_FALSE(eval::CheckCloud({Vector3d(0, 0, 0), Vector3d(5, 5, 5)}, {0.0, 1.0}, Vector3d::UnitZ(), 0.0).halves_agreement_m);
}

TEST(CloudChecksTest, TrunksAreFoundAndTheirTiltsMeasured) {
  // On a ground sloping 3° (heights are taken above it, tilts against the vertical): three trunks
  // leaning 0°, 4° and 8° seen from one side only (the half-cylinder facing a scanner), a bush
  // (too wide), a stump (too short) and stray returns (too few), with 5 mm of noise.
  core::Rng rng = core::Rng::Stream(7, "test.trunks");
  const double slope = 3.0 * std::numbers::pi / 180.0;
  const Vector3d normal = Vector3d(-std::sin(slope), 0.0, std::cos(slope));
  const auto ground_z = [&](double x) { return x * std::tan(slope); };
  std::vector<Vector3d> points;
  for (int i = 0; i < 3000; ++i) {
    const double x = rng.Uniform(-1, 7), y = rng.Uniform(-1, 1);
    points.emplace_back(x, y, ground_z(x) + 0.01 * rng.Normal());
  }
  const auto noise = [&]() -> Vector3d { return 0.005 * core::NormalVector3(rng); };
  const double leans_deg[] = {0.0, 4.0, 8.0};
  for (int k = 0; k < 3; ++k) {
    const double x0 = 2.0 * k, lean = leans_deg[k] * std::numbers::pi / 180.0, toward = 0.7 * k;
    const Eigen::Matrix3d r = Eigen::AngleAxisd(lean, Vector3d(std::cos(toward), std::sin(toward), 0.0)).toRotationMatrix();
    // On a regular grid over the half surface: scattered samples would lean the fitted axis by their
    // own spread (about 1° for 300 returns; what a real trunk's few rings of returns give too).
    for (int i = 0; i < 24; ++i) {
      for (int j = 0; j <= 60; ++j) {
        const double a = std::numbers::pi * (1.0 + (i + 0.5) / 24.0), s = 0.02 * j;
        points.push_back(Vector3d(x0, 0.0, ground_z(x0)) + r * Vector3d(0.07 * std::cos(a), 0.07 * std::sin(a), s) + noise());
      }
    }
  }
  for (int i = 0; i < 2000; ++i) {  // the bush: a ball of radius 0.4 m
    points.push_back(Vector3d(1.0, 0.0, ground_z(1.0) + 0.6) + 0.4 * core::NormalVector3(rng).normalized());
  }
  for (int i = 0; i < 200; ++i) {  // the stump: 0.25 m tall
    const double a = rng.Uniform(0.0, 2.0 * std::numbers::pi);
    points.push_back(Vector3d(3.0 + 0.1 * std::cos(a), 0.1 * std::sin(a), ground_z(3.0) + rng.Uniform(0.0, 0.25)));
  }
  for (int i = 0; i < 10; ++i) points.push_back(Vector3d(5.0, 0.5, ground_z(5.0) + 0.2 + 0.06 * i));
  const std::vector<double> tilts = eval::TrunkTilts(points, normal, 0.0);
  ASSERT_EQ(tilts.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(tilts[k], leans_deg[k], 0.25) << "trunk " << k;
  const eval::CloudChecks c = eval::CheckCloud(points, std::vector<double>(points.size(), 0.0), normal, 0.0);
  EXPECT_EQ(c.trunks, 3);
  eval::CloudCheckOptions line_scanner;
  line_scanner.trunks = false;
  EXPECT_FALSE(eval::CheckCloud(points, std::vector<double>(points.size(), 0.0), normal, 0.0, line_scanner).trunks);
  ASSERT_TRUE(c.trunk_tilt_deg.has_value());
  EXPECT_DOUBLE_EQ(*c.trunk_tilt_deg, tilts[1]);
  // The ground's normal the other way up names the same heights.
  EXPECT_EQ(eval::TrunkTilts(points, -normal, 0.0), tilts);
  // No trunk: no tilt.
  EXPECT_FALSE(eval::CheckCloud({Vector3d(0, 0, 0)}, {0.0}, Vector3d::UnitZ(), 0.0).trunk_tilt_deg);
}

TEST(CloudChecksTest, AnOutAndBackPathIsTwoPassesAndTheirAgreementIsKnown) {
  // East 10 m at 1 m/s, a U-turn of radius 2 m, west 10 m, fixes at 5 Hz with 2 cm of noise.
  core::Rng rng = core::Rng::Stream(3, "test.passes");
  std::vector<double> t;
  std::vector<Vector3d> xyz;
  const double turn_s = std::numbers::pi * 2.0;  // half a circle of radius 2 at 1 m/s
  for (int k = 0; k <= static_cast<int>((20.0 + turn_s) * 5); ++k) {
    const double s = 0.2 * k;
    Vector3d p;
    if (s <= 10.0) {
      p = Vector3d(s, 0, 0);
    } else if (s <= 10.0 + turn_s) {
      const double a = (s - 10.0) / 2.0;  // radians along the turn
      p = Vector3d(10.0 + 2.0 * std::sin(a), 2.0 - 2.0 * std::cos(a), 0);
    } else {
      p = Vector3d(10.0 - (s - 10.0 - turn_s), 4.0, 0);
    }
    t.push_back(s);
    xyz.push_back(p + 0.02 * Vector3d(rng.Normal(), 0, 0));
  }
  const std::vector<eval::Pass> passes = eval::SplitPasses(t, xyz);
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].t0_s, 0.0);
  EXPECT_GT(passes[0].t1_s, 10.0);  // into the turn while within 60° of east
  EXPECT_LT(passes[0].t1_s, 10.0 + turn_s / 2);
  EXPECT_GT(passes[1].t0_s, 10.0 + turn_s / 3);
  EXPECT_LT(passes[1].t0_s, 10.0 + turn_s);
  EXPECT_NEAR(passes[1].t1_s, t.back(), 0.3);  // its last 0.3-m move
  // A straight line is one pass, however short; standing still, none.
  const std::vector<eval::Pass> line = eval::SplitPasses({0, 1, 2}, {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2.5, 0, 0)});
  ASSERT_EQ(line.size(), 1u);
  EXPECT_EQ(line[0].t0_s, 0.0);
  EXPECT_EQ(line[0].t1_s, 2.0);
  EXPECT_TRUE(eval::SplitPasses({0, 1}, {Vector3d(0, 0, 0), Vector3d(0.1, 0, 0)}).empty());

  // A wall seen on both passes, the second time 4 cm further back; returns in the turn between
  // (t = 1.1) take no part.
  std::vector<Vector3d> wall;
  std::vector<double> times;
  for (int pass = 0; pass < 3; ++pass) {
    for (int i = 0; i < 3000; ++i) {
      wall.emplace_back(rng.Uniform(-2, 2), 3.0 + (pass == 1 ? 0.04 : pass == 2 ? 0.1 : 0.0), rng.Uniform(0.5, 2.5));
      times.push_back(pass == 0 ? 0.5 : pass == 1 ? 1.5 : 1.1);
    }
  }
  const std::vector<eval::Pass> two = {{0.0, 1.0}, {1.2, 2.0}};
  const eval::CloudChecks c = eval::CheckCloud(wall, times, Vector3d::UnitZ(), -10.0, {}, two);
  EXPECT_EQ(c.passes, 2);
  EXPECT_GT(c.pass_compared_points, 5000);
  ASSERT_TRUE(c.pass_agreement_m.has_value());
  EXPECT_NEAR(*c.pass_agreement_m, 0.04, 1e-9);
  // A pass without returns does not count.
  EXPECT_EQ(eval::CheckCloud(wall, times, Vector3d::UnitZ(), -10.0, {}, {{0.0, 1.0}, {1.2, 2.0}, {5.0, 9.0}}).passes, 2);
  // One pass: no pass agreement (the halves' figure stands alone).
  const eval::CloudChecks one = eval::CheckCloud(wall, times, Vector3d::UnitZ(), -10.0, {}, {{0.0, 2.0}});
  EXPECT_EQ(one.passes, 1);
  EXPECT_FALSE(one.pass_agreement_m);
}

// A 2 m × 2 m × 1 m box whose corners lie on whole UTM cells: a hull's vertical extent is 1 m
// inside and none outside, so every 0.5-m cell over it holds 0.25 m³ and the cells sum to 4 m³.

}  // namespace
}  // namespace grove::algos
