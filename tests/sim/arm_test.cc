#include "sim/arm.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include "core/rng.h"
#include "support/test_support.h"

namespace grove::sim {
namespace {

using Eigen::Vector3d;

// The arm as its design drawing gives it: each joint's axis and a point on it at zero angles,
// the flange 1.80 m up; the product of exponentials T(q) = Π exp([S_i] q_i) · M.
core::Rigid3d ProductOfExponentials(const JointVector& q, const core::Rigid3d& flange_from_camera) {
  const Vector3d axes[7] = {Vector3d::UnitZ(), Vector3d::UnitY(), Vector3d::UnitZ(), Vector3d::UnitY(),
                            Vector3d::UnitZ(), Vector3d::UnitY(), Vector3d::UnitZ()};
  const double heights[7] = {0.30, 0.50, 0.775, 1.05, 1.325, 1.60, 1.72};
  core::Rigid3d t;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Quaterniond r(Eigen::AngleAxisd(q[i], axes[i]));
    const Vector3d p(0, 0, heights[i]);
    t = t * core::Rigid3d(r, p - r * p);  // a rotation about the axis through p
  }
  const core::Rigid3d m(Eigen::Quaterniond::Identity(), Vector3d(0, 0, 1.80));
  return t * m * flange_from_camera;
}

core::Rigid3d Mount() {
  return core::Rigid3d::FromRollPitchYaw(0.1, -0.2, 0.3, Vector3d(0.03, -0.05, 0.06));
}

JointVector RandomQ(core::Rng& rng, const ArmModel& arm, double share = 0.8) {
  JointVector q;
  for (int i = 0; i < 7; ++i) q[i] = share * rng.Uniform(arm.lower_limits()[i], arm.upper_limits()[i]);
  return q;
}

// Steps `m` for `seconds` from its "home" key; the farthest the flange got from where it began.
double FlangeDriftFromHome(const mjModel* m, double seconds) {
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d);
  const int f = mj_name2id(m, mjOBJ_SITE, "flange");
  const Vector3d start(d->site_xpos[3 * f], d->site_xpos[3 * f + 1], d->site_xpos[3 * f + 2]);
  double drift = 0.0;
  while (d->time < seconds) {
    mj_step(m, d);
    drift = std::max(drift, (Vector3d(d->site_xpos[3 * f], d->site_xpos[3 * f + 1], d->site_xpos[3 * f + 2]) - start).norm());
  }
  mj_deleteData(d);
  return drift;
}

TEST(ArmTest, ModelFileLoadsInStockMujocoAndHoldsStillUnderGravity) {
  char error[1000] = {0};
  mjModel* m = mj_loadXML(ArmModel::DefaultModelPath().c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->njnt, 7);
  EXPECT_GE(mj_name2id(m, mjOBJ_SITE, "camera"), 0);
  EXPECT_EQ(m->ncam, 1);
  EXPECT_EQ(m->nu, 7);
  ASSERT_GE(mj_name2id(m, mjOBJ_KEY, "home"), 0);
  // The servos against gravity in a bent working pose (the flange ~1 m out): under 1 mm in 2 s.
  EXPECT_LT(FlangeDriftFromHome(m, 2.0), 1e-3);
  // Without them it falls: the test can tell.
  for (int i = 0; i < m->nu; ++i) m->actuator_gainprm[10 * i] = m->actuator_biasprm[10 * i + 1] = 0.0;
  EXPECT_GT(FlangeDriftFromHome(m, 2.0), 0.05);
  mj_deleteModel(m);
}

TEST(ArmTest, WrittenMjcfParksTheTrailerMountsTheCameraAndHolds) {
  testing::ScratchDir dir;
  const ArmModel arm(ArmModel::DefaultModelPath(), Mount());
  const core::Rigid3d world_from_base = core::Rigid3d::FromRollPitchYaw(0.0, 0.0, 1.2, Vector3d(4.0, -3.0, 0.5));
  JointVector home;
  home << 0.4, 0.7, -0.3, 1.1, 0.2, 0.6, -0.5;
  arm.WriteMjcf(dir.path() / "arm.xml", world_from_base, home, 51.3);
  char error[1000] = {0};
  mjModel* m = mj_loadXML((dir.path() / "arm.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d);
  // MuJoCo's camera is ours (OpenCV: z forward, y down) turned π about x, at the same place.
  const core::Rigid3d expected = world_from_base * arm.CameraPose(home);
  const int c = mj_name2id(m, mjOBJ_CAMERA, "camera");
  ASSERT_GE(c, 0);
  EXPECT_LT((Vector3d(d->cam_xpos[3 * c], d->cam_xpos[3 * c + 1], d->cam_xpos[3 * c + 2]) - expected.translation).norm(), 1e-8);
  const Eigen::Matrix3d r = expected.rotation.toRotationMatrix();
  for (int row = 0; row < 3; ++row) {
    EXPECT_NEAR(d->cam_xmat[9 * c + 3 * row + 0], r(row, 0), 1e-9);   // x: image right, both
    EXPECT_NEAR(d->cam_xmat[9 * c + 3 * row + 1], -r(row, 1), 1e-9);  // y: up vs down
    EXPECT_NEAR(d->cam_xmat[9 * c + 3 * row + 2], -r(row, 2), 1e-9);  // looks along −z vs +z
  }
  EXPECT_NEAR(m->cam_fovy[c], 51.3, 1e-9);
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(d->ctrl[i], home[i]);
  mj_deleteData(d);
  EXPECT_LT(FlangeDriftFromHome(m, 2.0), 1e-3);
  mj_deleteModel(m);
}

TEST(ArmTest, ForwardKinematicsMatchesTheProductOfExponentials) {
  const ArmModel arm(ArmModel::DefaultModelPath(), Mount());
  core::Rng rng(1);
  for (int k = 0; k < 50; ++k) {
    const JointVector q = RandomQ(rng, arm, 1.0);
    const core::Rigid3d mujoco = arm.CameraPose(q), poe = ProductOfExponentials(q, Mount());
    EXPECT_LT((mujoco.translation - poe.translation).norm(), 1e-9);
    EXPECT_LT(mujoco.rotation.angularDistance(poe.rotation), 1e-9);
  }
  // The reach: straight up, the flange is 1.30 m above the shoulder.
  EXPECT_NEAR(arm.FlangePose(JointVector::Zero()).translation.z() - 0.50, 1.30, 1e-12);
}

TEST(ArmTest, JacobianMatchesFiniteDifferences) {
  const ArmModel arm(ArmModel::DefaultModelPath(), Mount());
  core::Rng rng(2);
  const JointVector q = RandomQ(rng, arm);
  const auto j = arm.Jacobian(q);
  for (int i = 0; i < 7; ++i) {
    JointVector dq = JointVector::Zero();
    dq[i] = 1e-6;
    const Vector3d dp = (arm.CameraPose(q + dq).translation - arm.CameraPose(q - dq).translation) / 2e-6;
    EXPECT_LT((dp - j.block<3, 1>(0, i)).norm(), 1e-6);
  }
}

TEST(ArmTest, IkReachesReachableTargetsAndReportsUnreachableOnes) {
  const ArmModel arm(ArmModel::DefaultModelPath(), Mount());
  core::Rng rng(3);
  int reached = 0;
  for (int k = 0; k < 30; ++k) {
    const JointVector truth = RandomQ(rng, arm, 0.7);
    const core::Rigid3d target = arm.CameraPose(truth);
    JointVector seed = truth;
    for (int i = 0; i < 7; ++i) seed[i] += rng.Uniform(-0.3, 0.3);
    const IkResult r = arm.SolveIk(target, seed);
    ASSERT_EQ(r.status, IkResult::Status::kReached) << k;
    ++reached;
    EXPECT_TRUE(arm.WithinLimits(r.q));
    const core::Rigid3d got = arm.CameraPose(r.q);
    EXPECT_LT((got.translation - target.translation).norm(), 1e-3);                // 1 mm
    EXPECT_LT(got.rotation.angularDistance(target.rotation), 0.1 * M_PI / 180.0);  // 0.1°
  }
  EXPECT_EQ(reached, 30);
  const core::Rigid3d far(Eigen::Quaterniond::Identity(), Vector3d(2.5, 0, 1.0));
  const IkResult r = arm.SolveIk(far, JointVector::Zero());
  EXPECT_EQ(r.status, IkResult::Status::kUnreachable);
  EXPECT_GT(r.position_error_m, 0.5);
  EXPECT_TRUE(arm.WithinLimits(r.q));
}

}  // namespace
}  // namespace grove::sim
