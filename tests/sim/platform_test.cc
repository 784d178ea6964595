#include <gtest/gtest.h>

#include <cmath>

#include "sim/arm_path.h"
#include "sim/recorders.h"
#include "sim/simulate.h"
#include "sim/vehicle.h"

namespace grove::sim {
namespace {

scenes::GroveOptions Rows(int rows, int trees) {
  scenes::GroveOptions g;
  g.rows = rows;
  g.trees_per_row = trees;
  g.row_spacing_m = 6.0;
  g.leaves.area_density_m2_per_m3 = 0.2;
  g.fruit.per_tree = 5;
  return g;
}

TEST(VehicleTest, AlleyIsTheCentreLineBesideTheRow) {
  VehicleOptions o;
  o.first_alley = 1;
  const auto path = PlanVehiclePath(o, Rows(2, 5));
  ASSERT_GT(path.size(), 100u);
  for (const auto& p : path) EXPECT_DOUBLE_EQ(p.y(), 3.0);  // between rows 0 (y 0) and 1 (y 6)
  EXPECT_NEAR(path.front().x(), -3.0 - 1.8, 1e-12);
  EXPECT_NEAR(path.back().x(), 16.0 + 3.0 + 1.8, 1e-12);
}

TEST(VehicleTest, SerpentineDrivesEverySecondAlleyInTurn) {
  VehicleOptions o;
  o.path = VehiclePath::kSerpentine;
  o.alleys = 3;
  const auto path = PlanVehiclePath(o, Rows(6, 3));
  // Alleys 0, 2, 4 at y = −3, 9, 21: east, west, east.
  std::vector<double> ys;
  for (const auto& p : path) {
    if (ys.empty() || std::abs(p.y() - ys.back()) > 1e-9) {
      if (std::abs(std::fmod(p.y() + 3.0, 12.0)) < 1e-9) ys.push_back(p.y());
    }
  }
  ASSERT_EQ(ys.size(), 3u);
  EXPECT_DOUBLE_EQ(ys[0], -3.0);
  EXPECT_DOUBLE_EQ(ys[1], 9.0);
  EXPECT_DOUBLE_EQ(ys[2], 21.0);
  EXPECT_LT(path.back().x(), path.front().x() + 1e-9 + 100);  // it ends at the east end of alley 4
  EXPECT_GT(path.back().x(), 8.0);
}

TEST(VehicleTest, TheCarFollowsTheAlleyAtItsSpeed) {
  VehicleOptions o;
  o.speed_mps = 0.4;
  const auto path = PlanVehiclePath(o, Rows(1, 4));
  const PoseTrack track = DriveVehicle(o, path, 0.01);
  const double length = (path.back() - path.front()).norm();
  EXPECT_NEAR(track.end_s(), length / 0.4, 0.05);
  for (size_t k = 0; k < track.poses().size(); k += 50) {
    EXPECT_NEAR(track.poses()[k].translation.y(), -3.0, 0.01);  // cross-track error
    EXPECT_NEAR(track.poses()[k].translation.z(), 0.5, 1e-12);
  }
  // Vibration moves the axle up and down by its amplitude.
  o.vibration.amplitude_m = 0.02;
  const PoseTrack shaky = DriveVehicle(o, path, 0.01);
  double lo = 1e9, hi = -1e9;
  for (const auto& p : shaky.poses()) lo = std::min(lo, p.translation.z()), hi = std::max(hi, p.translation.z());
  EXPECT_NEAR(hi - lo, 0.04, 1e-3);
}

TEST(ArmPathTest, ZigzagStopsAndShootsWithinTheLimits) {
  scenes::GroveOptions g = Rows(1, 1);
  g.canopy.height_m = {2.5, 2.5};
  g.canopy.radius_m = {1.3, 1.3};
  const scenes::Grove grove = scenes::BuildGrove(g, 3);
  ArmOptions o;
  o.base_x_m = 0.0;
  o.base_y_m = -2.3;  // about 0.6 m behind the patch: every shot within reach
  o.path.tree = 1;
  o.path.shots = 12;
  o.path.stop_s = 2.0;
  const ArmModel arm(ArmModel::DefaultModelPath(), core::Rigid3d());
  const ArmTrajectory plan = ArmTrajectory::Plan(o, arm, grove);
  ASSERT_GE(plan.shots().size(), 12u);
  double previous_capture = -1e9;
  for (size_t i = 0; i < plan.shots().size(); ++i) {
    const Shot& s = plan.shots()[i];
    ASSERT_TRUE(s.reached) << i;
    // The trajectory passes through every shot, standing still around the capture.
    for (double dt : {-0.99, 0.0, 0.99}) {
      EXPECT_LT((plan.JointsAt(s.capture_t_s + dt) - s.q).norm(), 1e-12) << i;
    }
    EXPECT_LT((plan.world_from_base() * arm.CameraPose(s.q)).translation.x() - s.world_from_camera.translation.x(), 1e-3);
    EXPECT_GT(s.capture_t_s, previous_capture + 2.0);
    previous_capture = s.capture_t_s;
    if (i > 0) {
      EXPECT_LE((s.world_from_camera.translation - plan.shots()[i - 1].world_from_camera.translation).norm(), 10 * 0.0254 + 1e-9);
    }
  }
  for (double t = 0; t < plan.duration_s(); t += 0.05) EXPECT_TRUE(arm.WithinLimits(plan.JointsAt(t))) << t;
  // The zigzag's grid shots (first, last) face the envelope from the standoff along the optical axis.
  const scenes::Mesh envelope = grove.trees[0].crown->Surface(4);
  for (const Shot* s : {&plan.shots().front(), &plan.shots().back()}) {
    const auto hit =
        scenes::FirstHit(envelope, s->world_from_camera.translation, s->world_from_camera.rotation * Eigen::Vector3d::UnitZ());
    ASSERT_TRUE(hit);
    EXPECT_NEAR(*hit, o.path.standoff_m, 1e-6);
  }
  // Parked from far away (reach_m) at this placement's own working distance: the base lands where
  // it stood, on the line to the tree, and reaches the same shots.
  ArmOptions far = o;
  far.base_y_m = -6.0;
  const double footprint = grove.trees[0].footprint.radius_m;
  far.reach_m = -o.base_y_m - footprint - o.path.standoff_m;  // 0.32 m from the patch centre
  const ArmTrajectory parked = ArmTrajectory::Plan(far, arm, grove);
  EXPECT_NEAR(parked.world_from_base().translation.y(), o.base_y_m, 1e-12);
  EXPECT_NEAR(parked.world_from_base().translation.x(), 0.0, 1e-12);
  EXPECT_EQ(parked.world_from_base().translation.z(), o.base_z_m);
  ASSERT_EQ(parked.shots().size(), plan.shots().size());
  for (size_t i = 0; i < plan.shots().size(); ++i) {
    EXPECT_TRUE(parked.shots()[i].reached) << i;
    EXPECT_LT((parked.shots()[i].q - plan.shots()[i].q).norm(), 1e-9) << i;
  }
  far.reach_m = 0.0;  // … and without it, from 6 m, none: an input error that says what to change
  try {
    ArmTrajectory::Plan(far, arm, grove);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "platform.arm: the arm reaches none of the scan's camera poses; move base_x_m/base_y_m closer to "
                 "the tree, lower path.standoff_m, or park at reach_m");
  }
  // A tree that is not there is an input error naming its key.
  o.path.tree = 9;
  try {
    ArmTrajectory::Plan(o, arm, grove);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "platform.arm.path.tree: tree 9 is not in the grove");
  }
}

TEST(ReportedPoseTest, NoiseHasItsSigmaAndBiasItsSize) {
  ReportedPoseErrorOptions o;
  o.position_m = 0.01;
  o.rotation_deg = 0.5;
  const ReportedPoseModel model(o, 4);
  const core::Rigid3d truth = core::Rigid3d::FromRollPitchYaw(0.1, 0.2, 0.3, Eigen::Vector3d(1, 2, 3));
  double s2 = 0, r2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const core::Rigid3d r = model.Report(truth, i);
    s2 += (r.translation - truth.translation).squaredNorm();
    r2 += std::pow(r.rotation.angularDistance(truth.rotation), 2);
  }
  EXPECT_NEAR(std::sqrt(s2 / (3 * n)), 0.01, 0.0003);
  EXPECT_NEAR(std::sqrt(r2 / (3 * n)), 0.5 * M_PI / 180, 0.0003);
  ReportedPoseErrorOptions b;
  b.bias_position_m = 0.076;  // the 3 in the dissertation measured
  const ReportedPoseModel biased(b, 4);
  EXPECT_NEAR((biased.Report(truth, 0).translation - truth.translation).norm(), 0.076, 1e-12);
  EXPECT_EQ(biased.Report(truth, 0).translation, biased.Report(truth, 7).translation);  // constant
}

TEST(ReportedPoseTest, BoundedNoiseFillsItsBallAndStatesItsSigma) {
  ReportedPoseErrorOptions o;
  o.noise = PoseNoise::kBounded;
  o.position_m = 0.038;  // half the 3 in: two frames differ by at most 3 in
  o.rotation_deg = 0.5;
  const ReportedPoseModel model(o, 4);
  const core::Rigid3d truth = core::Rigid3d::FromRollPitchYaw(0.1, 0.2, 0.3, Eigen::Vector3d(1, 2, 3));
  double s2 = 0, largest = 0, largest_angle = 0, inner = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const core::Rigid3d r = model.Report(truth, i);
    const double d = (r.translation - truth.translation).norm();
    s2 += d * d;
    largest = std::max(largest, d);
    largest_angle = std::max(largest_angle, r.rotation.angularDistance(truth.rotation));
    inner += d <= 0.5 * o.position_m;
  }
  EXPECT_LE(largest, 0.038 + 1e-12);  // never beyond the bound …
  EXPECT_GT(largest, 0.99 * 0.038);   // … and the ball is filled to it
  EXPECT_LE(largest_angle, 0.5 * M_PI / 180 + 1e-12);
  EXPECT_NEAR(inner / n, 1.0 / 8.0, 0.01);                               // uniform in volume: an eighth within half the radius
  EXPECT_NEAR(std::sqrt(s2 / (3 * n)), 0.038 / std::sqrt(5.0), 0.0003);  // σ per axis r/√5
  EXPECT_NEAR(model.Stated().position_m, 0.038 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(model.Stated().rotation_deg, 0.5 / std::sqrt(5.0), 1e-15);
}

TEST(PanoramaTest, AStraightPassUnrollsAlongItsTravelAndATurnGivesNone) {
  core::CameraModel model = core::CameraModel::DissertationTable7_1();  // 320×240, 460 px
  std::vector<core::Rigid3d> poses;
  for (int k = 0; k <= 40; ++k) {  // east along y = −3 at 1.9 m, looking north, 1 cm of bounce
    poses.push_back(core::WorldFromCameraLooking(Eigen::Vector3d(0.05 * k, -3.0, 1.9 + 0.01 * std::sin(k)), 0, 0, M_PI / 2));
  }
  const auto view = PanoramaAlongPath(poses, model, 2.3);
  ASSERT_TRUE(view.has_value());
  const Eigen::Matrix3d r = view->world_from_view.rotation.toRotationMatrix();
  EXPECT_LT((r.col(0) - Eigen::Vector3d::UnitX()).norm(), 2e-4);  // x along the travel, the bounce aside
  EXPECT_LT((r.col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-9);  // looking at the row
  EXPECT_LT((r.col(1) + Eigen::Vector3d::UnitZ()).norm(), 2e-4);  // y down
  EXPECT_DOUBLE_EQ(view->px_per_m, 460.0 / 2.3);
  // Every frame's footprint at 2.3 m: 2 m of travel plus a frame's width, the bounce's height more.
  EXPECT_NEAR(view->width, 2.0 * 460.0 / 2.3 + 320.0, 1.0);
  EXPECT_GE(view->height, 240);
  EXPECT_LE(view->height, 240 + 2 * 0.01 * 460.0 / 2.3 + 1);
  // The first frame's centre ray lands where that frame's centre is.
  const auto centre =
      view->Project(poses[0] * Eigen::Vector3d((159.5 - model.cx) / model.fx * 2.3, (119.5 - model.cy) / model.fy * 2.3, 2.3));
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 159.5, 1e-6);
  // A pass that turns back (a serpentine's headland) has no single face to unroll.
  std::vector<core::Rigid3d> turning = poses;
  for (int k = 0; k <= 40; ++k) {
    turning.push_back(core::WorldFromCameraLooking(Eigen::Vector3d(2.0 - 0.05 * k, 3.0, 1.9), 0, 0, -M_PI / 2));
  }
  EXPECT_FALSE(PanoramaAlongPath(turning, model, 2.3).has_value());
  EXPECT_FALSE(PanoramaAlongPath({poses[0], poses[0]}, model, 2.3).has_value());
}

}  // namespace
}  // namespace grove::sim
