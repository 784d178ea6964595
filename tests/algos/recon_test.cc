// The dissertation's reconstruction methods on synthetic correspondences with known answers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "algos/recon/bundle_adjustment.h"
#include "algos/recon/eight_point.h"
#include "algos/recon/opencv_baselines.h"
#include "algos/recon/plucker_triangulation.h"
#include "algos/recon/ransac.h"
#include "core/plucker.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

Matrix3d RandomRotation(core::Rng& rng, double max_angle) {
  const Vector3d axis = Vector3d(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
  return Eigen::AngleAxisd(rng.Uniform(-max_angle, max_angle), axis).toRotationMatrix();
}

struct Scene {
  Matrix3d r;
  Vector3d t;                    // x2 = R x1 + T
  std::vector<Vector3d> points;  // in camera 1
  std::vector<Vector2d> x1, x2;
};

// Points in front of both cameras, projected exactly.
Scene MakeScene(const Matrix3d& r, const Vector3d& t, int n, core::Rng& rng, bool planar = false) {
  Scene s{r, t, {}, {}, {}};
  for (int attempt = 0; static_cast<int>(s.points.size()) < n && attempt < 100000; ++attempt) {
    Vector3d p(rng.Uniform(-2, 2), rng.Uniform(-2, 2), rng.Uniform(2, 6));
    if (planar) p.z() = 4.0 + 0.2 * p.x() - 0.1 * p.y();
    const Vector3d q = r * p + t;
    if (p.z() < 0.5 || q.z() < 0.5) continue;
    s.points.push_back(p);
    s.x1.push_back(p.hnormalized());
    s.x2.push_back(q.hnormalized());
  }
  return s;
}

TEST(EightPointTest, ExactWithoutNoiseWithAndWithoutHartleyNormalization) {
  core::Rng rng(1);
  for (bool hartley : {true, false}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Matrix3d r = RandomRotation(rng, 0.4);
      const Vector3d t = Vector3d(rng.Normal(), rng.Normal(), 0.3 * rng.Normal()).normalized() * 0.3;
      const Scene s = MakeScene(r, t, 8 + trial * 5, rng);
      EightPointOptions o;
      o.hartley_normalization = hartley;
      o.baseline_m = t.norm();
      const EightPointResult e = EightPoint(s.x1, s.x2, o);
      ASSERT_TRUE(e.ok()) << trial;
      EXPECT_LT((e.rotation - r).norm(), 1e-9);
      EXPECT_LT((e.translation - t).norm(), 1e-9);
      for (size_t j = 0; j < s.points.size(); ++j)
        EXPECT_LT((e.points_in_camera1[j] - s.points[j]).norm(), 1e-9 * s.points[j].norm());
      EXPECT_LT(e.structure_residual, 1e-7);  // the sum of squares cancels to ~1e-16
      EXPECT_EQ(e.positive_depths[e.chosen], static_cast<int>(s.points.size()));
    }
  }
}

TEST(EightPointTest, EachCandidateIsChosenExactlyWhenItIsTheTruth) {
  core::Rng rng(2);
  const Matrix3d r0 = RandomRotation(rng, 0.3);
  // Motion mostly along the optical axis, so that every one of the four motions below keeps
  // points in front of both cameras (a sideways twisted pair would look away from the scene).
  const Vector3d t0 = Vector3d(0.05, 0.03, 0.5);
  // The four motions sharing one essential matrix up to sign: (R, ±T) and the twisted pair.
  const Matrix3d twist = Eigen::AngleAxisd(M_PI, t0.normalized()).toRotationMatrix();
  const std::pair<Matrix3d, Vector3d> truths[4] = {{r0, t0}, {r0, -t0}, {twist * r0, t0}, {twist * r0, -t0}};
  for (const auto& [r, t] : truths) {
    const Scene s = MakeScene(r, t, 40, rng);
    ASSERT_EQ(s.points.size(), 40u);
    const EightPointResult e = EightPoint(s.x1, s.x2, {});
    ASSERT_TRUE(e.ok());
    EXPECT_LT((e.rotation - r).norm(), 1e-8);
    EXPECT_LT((e.translation.normalized() - t.normalized()).norm(), 1e-8);
    // Only the chosen candidate has every point in front of both cameras.
    for (int k = 0; k < 4; ++k) {
      if (k == e.chosen) {
        EXPECT_EQ(e.positive_depths[k], 40);
      } else {
        EXPECT_LT(e.positive_depths[k], 40);
      }
    }
  }
}

TEST(EightPointTest, PureRotationAndPlanarScenesAreDegenerate) {
  core::Rng rng(3);
  const Scene rotation_only = MakeScene(RandomRotation(rng, 0.3), Vector3d::Zero(), 30, rng);
  EXPECT_EQ(EightPoint(rotation_only.x1, rotation_only.x2, {}).status, EightPointStatus::kDegenerate);
  const Scene planar = MakeScene(RandomRotation(rng, 0.3), Vector3d(0.3, 0.1, 0.0), 30, rng, true);
  EXPECT_EQ(EightPoint(planar.x1, planar.x2, {}).status, EightPointStatus::kDegenerate);
  EXPECT_EQ(EightPoint(planar.x1, {}, {}).status, EightPointStatus::kTooFewPoints);
  const std::vector<Vector2d> seven(7, Vector2d(0.1, 0.2));
  EXPECT_EQ(EightPoint(seven, seven, {}).status, EightPointStatus::kTooFewPoints);
}

// With noise the Kronecker system is full rank, so rank alone no longer flags a plane or a turn;
// model selection (GRIC, E against a homography) does, and leaves general scenes alone.
TEST(EightPointTest, NoisyPlanesAndTurnsAreRefusedByModelSelection) {
  core::Rng rng(4);
  const auto noisy = [&](Scene s) {
    for (auto* xs : {&s.x1, &s.x2}) {
      for (Vector2d& x : *xs) x += (1.0 / 800) * Vector2d(rng.Normal(), rng.Normal());  // 1 px at f = 800
    }
    return s;
  };
  int general_ok = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Scene planar = noisy(MakeScene(RandomRotation(rng, 0.3), Vector3d(0.3, 0.1, 0.0), 200, rng, true));
    EXPECT_EQ(EightPoint(planar.x1, planar.x2, {}).status, EightPointStatus::kPlanarOrRotation) << trial;
    const Scene turn = noisy(MakeScene(RandomRotation(rng, 0.3), Vector3d::Zero(), 200, rng));
    EXPECT_EQ(EightPoint(turn.x1, turn.x2, {}).status, EightPointStatus::kPlanarOrRotation) << trial;
    const Scene general = noisy(MakeScene(RandomRotation(rng, 0.3), Vector3d(0.3, 0.1, 0.0), 200, rng));
    general_ok += EightPoint(general.x1, general.x2, {}).ok();
    EightPointOptions off;
    off.model_selection = false;
    EXPECT_TRUE(EightPoint(planar.x1, planar.x2, off).ok()) << "without it the plane returns a (wrong) motion";
  }
  EXPECT_EQ(general_ok, 10);
}

TEST(EightPointTest, StructureMatchesTheDenseNullVectorOfM) {
  core::Rng rng(4);
  Scene s = MakeScene(RandomRotation(rng, 0.3), Vector3d(0.25, -0.05, 0.03), 12, rng);
  for (auto& x : s.x2) x += Vector2d(rng.Normal(), rng.Normal()) * 2e-3;  // noise: M has no exact null vector
  const Structure fast = *SolveStructure(s.x1, s.x2, s.r, s.t);
  // Eq 2-35 built densely, its smallest right singular vector.
  const size_t n = s.x1.size();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, n + 1);
  for (size_t j = 0; j < n; ++j) {
    const Vector3d x2 = s.x2[j].homogeneous();
    Matrix3d hat;
    hat << 0, -x2.z(), x2.y(), x2.z(), 0, -x2.x(), -x2.y(), x2.x(), 0;
    m.block<3, 1>(3 * j, j) = hat * s.r * s.x1[j].homogeneous();
    m.block<3, 1>(3 * j, n) = hat * s.t;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
  Eigen::VectorXd v = svd.matrixV().col(n);
  v /= v[n];  // γ = 1
  for (size_t j = 0; j < n; ++j) EXPECT_NEAR(fast.depths[j], v[j], 1e-9 * std::abs(v[j]));
  EXPECT_NEAR(fast.residual, svd.singularValues()[n] * std::sqrt(1.0 + 0.0), 1e-6);
}

// A model is one of the data, its inliers the data equal to it; eight samples a model, as the
// 8-point algorithm's.
struct PickEstimator {
  using Datum = double;
  using Model = double;
  static constexpr size_t kMinNumSamples = 8;
  std::vector<double> Estimate(const std::vector<double>& samples) const { return {samples[0]}; }
  double Residual(double model, double datum) const { return std::abs(model - datum); }
};

// With 1 % inliers the adaptive trial count (about 1e16) does not fit an int: RANSAC must run
// to max_trials, not stop at min_trials (its cast overflowed to a negative count; found by UBSan).
TEST(RansacTest, FewInliersRunToMaxTrialsInsteadOfOverflowingTheTrialCount) {
  std::vector<double> data;
  for (int i = 0; i < 95; ++i) data.push_back(10.0 + i);  // each its own model of one inlier
  for (int i = 0; i < 5; ++i) data.push_back(1.0);
  RansacOptions options;
  options.min_trials = 10;
  options.max_trials = 200;
  const auto report = Ransac(PickEstimator{}, data, options);
  EXPECT_EQ(report.trials, 200);
  ASSERT_TRUE(report.success);
  EXPECT_EQ(report.model, 1.0);
  EXPECT_EQ(report.num_inliers, 5u);
}

TEST(EightPointTest, RansacWithFortyPercentOutliersFindsTheExactInlierMask) {
  core::Rng rng(5);
  Scene s = MakeScene(RandomRotation(rng, 0.3), Vector3d(0.3, 0.02, 0.05), 100, rng);
  std::vector<char> truth(100, 1);
  for (int i = 0; i < 40; ++i) {  // 40 % replaced by random matches far from their epipolar lines
    const int j = 60 + i;
    truth[j] = 0;
    s.x2[j] += Vector2d(rng.Uniform(0.05, 0.2) * (rng.Bernoulli(0.5) ? 1 : -1), rng.Uniform(0.05, 0.2));
  }
  RansacOptions ransac;
  ransac.max_residual = 1e-6;
  ransac.seed = 3;
  std::vector<char> mask;
  const EightPointResult e = EightPointRansac(s.x1, s.x2, {}, ransac, &mask);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(mask, truth);
  EXPECT_LT((e.rotation - s.r).norm(), 1e-9);
}

TEST(PluckerTriangulationTest, ExactWithoutNoiseAndTheCommonNormalMidpointWithIt) {
  core::Rng rng(6);
  for (int trial = 0; trial < 100; ++trial) {
    const core::Rigid3d c1(Eigen::Quaterniond(RandomRotation(rng, 0.5)), Vector3d(rng.Normal(), rng.Normal(), 0));
    const core::Rigid3d c2(Eigen::Quaterniond(RandomRotation(rng, 0.5)), c1.translation + Vector3d(0.3, 0.1, 0.05));
    const Vector3d world = c1 * Vector3d(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(0.8, 2.0));
    const Vector3d p1 = c1.Inverse() * world, p2 = c2.Inverse() * world;
    if (p2.z() <= 0.1) continue;
    const TriangulatedPoint q = TriangulatePlucker(c1, p1.hnormalized(), c2, p2.hnormalized());
    ASSERT_TRUE(q.ok());
    EXPECT_LT((q.point - world).norm(), 1e-9);
    EXPECT_LT(q.gap_m, 1e-9);
    // With noise the rays miss: the result is the midpoint of their closest points.
    const Vector2d noisy = p2.hnormalized() + Vector2d(3e-3, -2e-3);
    const TriangulatedPoint m = TriangulatePlucker(c1, p1.hnormalized(), c2, noisy);
    const auto l1 = *core::LineThroughPoints(c1.translation, c1 * p1.hnormalized().homogeneous());
    const auto l2 = *core::LineThroughPoints(c2.translation, c2 * noisy.homogeneous());
    const core::ClosestPoints cp = *core::ClosestPointsBetweenLines(l1, l2);
    EXPECT_LT((m.point - 0.5 * (cp.on_first + cp.on_second)).norm(), 1e-12);
    EXPECT_NEAR(m.gap_m, cp.distance, 1e-12);
    EXPECT_GT(m.gap_m, 0.0);
  }
}

TEST(PluckerTriangulationTest, NearParallelRaysAndPointsBehindAreReported) {
  const core::Rigid3d c1, c2(Eigen::Quaterniond::Identity(), Vector3d(0.001, 0, 0));
  // The same pixel from two centres 1 mm apart: parallel rays.
  EXPECT_EQ(TriangulatePlucker(c1, Vector2d(0.1, 0.1), c2, Vector2d(0.1, 0.1)).status, TriangulationStatus::kNearParallel);
  const core::Rigid3d c3(Eigen::Quaterniond::Identity(), Vector3d(1, 0, 0));
  // Rays that diverge meet only behind the cameras.
  EXPECT_EQ(TriangulatePlucker(c1, Vector2d(-0.2, 0), c3, Vector2d(0.2, 0)).status, TriangulationStatus::kBehindCamera);
}

// The depth error of two parallel cameras B apart, each feature off by σ px (Gaussian, per axis)
// at focal f: to first order σ_Z = Z² / (f·B) · √2·σ (the disparity carries both views' noise).
// Measured on the harvest geometry (f = 747 px, B = 10 cm) at 15 in and twice that, 1 and 2 px.
TEST(PluckerTriangulationTest, DepthErrorScalesWithNoiseAsTheAnalyticStereoError) {
  const double f = 747.0, baseline = 0.1;
  const core::Rigid3d c1, c2(Eigen::Quaterniond::Identity(), Vector3d(baseline, 0, 0));
  for (double depth : {0.38, 0.76}) {
    for (double sigma : {1.0, 2.0}) {
      core::Rng rng(static_cast<std::uint64_t>(100 * depth + sigma));
      double squares = 0.0;
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        const Vector3d world(rng.Uniform(-0.05, 0.15), rng.Uniform(-0.1, 0.1), depth);
        const Vector2d x1 = world.hnormalized() + sigma / f * Vector2d(rng.Normal(), rng.Normal());
        const Vector2d x2 = (c2.Inverse() * world).hnormalized() + sigma / f * Vector2d(rng.Normal(), rng.Normal());
        const TriangulatedPoint p = TriangulatePlucker(c1, x1, c2, x2);
        ASSERT_TRUE(p.ok());
        squares += (p.point.z() - depth) * (p.point.z() - depth);
      }
      const double expected = depth * depth / (f * baseline) * std::sqrt(2.0) * sigma;
      EXPECT_NEAR(std::sqrt(squares / n) / expected, 1.0, 0.03) << depth << " m, " << sigma << " px";
    }
  }
}

TEST(PluckerTriangulationTest, NViewsAreExactTheTwoViewCaseForTwoAndTheLeastSquaresPointWithNoise) {
  core::Rng rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d world(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3), rng.Uniform(0.8, 1.5));
    std::vector<core::Rigid3d> poses;
    std::vector<Vector2d> exact, noisy;
    for (int i = 0; i < 6; ++i) {  // centres 8 cm apart along x, each turned a little
      poses.emplace_back(Eigen::Quaterniond(RandomRotation(rng, 0.1)), Vector3d(0.08 * i, 0.02 * rng.Normal(), 0));
      const Vector2d x = (poses.back().Inverse() * world).hnormalized();
      exact.push_back(x);
      noisy.push_back(x + 2e-3 * Vector2d(rng.Normal(), rng.Normal()));
    }
    const TriangulatedPoint all = TriangulatePluckerViews(poses, exact);
    ASSERT_TRUE(all.ok());
    EXPECT_LT((all.point - world).norm(), 1e-9);
    EXPECT_LT(all.gap_m, 1e-9);
    // Two views: the common normal's midpoint, as TriangulatePlucker gives it.
    const TriangulatedPoint two = TriangulatePluckerViews({poses[0], poses[3]}, {noisy[0], noisy[3]});
    const TriangulatedPoint pair = TriangulatePlucker(poses[0], noisy[0], poses[3], noisy[3]);
    ASSERT_TRUE(two.ok() && pair.ok());
    EXPECT_LT((two.point - pair.point).norm(), 1e-12);
    EXPECT_NEAR(two.angle_rad, pair.angle_rad, 1e-12);
    // With noise: no step in any direction lowers the sum of squared distances to the six lines.
    const TriangulatedPoint six = TriangulatePluckerViews(poses, noisy);
    ASSERT_TRUE(six.ok());
    const auto sum = [&](const Vector3d& x) {
      double total = 0.0;
      for (size_t i = 0; i < poses.size(); ++i) {
        const auto l = *core::LineThroughPoints(poses[i].translation, poses[i] * noisy[i].homogeneous());
        total += (x.cross(l.direction) - l.moment).squaredNorm();
      }
      return total;
    };
    EXPECT_NEAR(std::sqrt(sum(six.point) / 6.0), six.gap_m, 1e-12);
    for (int axis = 0; axis < 3; ++axis) {
      for (double step : {-1e-4, 1e-4}) EXPECT_GT(sum(six.point + step * Vector3d::Unit(axis)), sum(six.point));
    }
  }
}

TEST(PluckerTriangulationTest, NViewsReportParallelRaysPointsBehindAndMismatchedInput) {
  const core::Rigid3d c1, c2(Eigen::Quaterniond::Identity(), Vector3d(0.001, 0, 0)),
      c3(Eigen::Quaterniond::Identity(), Vector3d(1, 0, 0));
  EXPECT_EQ(TriangulatePluckerViews({c1, c2, c1}, {Vector2d(0.1, 0.1), Vector2d(0.1, 0.1), Vector2d(0.1, 0.1)}).status,
            TriangulationStatus::kNearParallel);
  EXPECT_EQ(TriangulatePluckerViews({c1, c3}, {Vector2d(-0.2, 0), Vector2d(0.2, 0)}).status, TriangulationStatus::kBehindCamera);
  // One view, or views and pixels that do not pair up: nothing to triangulate.
  EXPECT_FALSE(TriangulatePluckerViews({c1}, {Vector2d(0.1, 0)}).ok());
  EXPECT_FALSE(TriangulatePluckerViews({c1, c3}, {Vector2d(0.1, 0)}).ok());
}

TEST(OpenCvBaselineTest, DltTriangulationIsExactWithoutNoise) {
  core::Rng rng(7);
  const core::Rigid3d c1(Eigen::Quaterniond(RandomRotation(rng, 0.3)), Vector3d(0.1, 0.2, 0.0));
  const core::Rigid3d c2(Eigen::Quaterniond(RandomRotation(rng, 0.3)), Vector3d(0.4, 0.25, 0.05));
  std::vector<Vector2d> a, b;
  std::vector<Vector3d> world;
  for (int i = 0; i < 50; ++i) {
    const Vector3d w = c1 * Vector3d(rng.Uniform(-0.4, 0.4), rng.Uniform(-0.4, 0.4), rng.Uniform(1, 2));
    const Vector3d p2 = c2.Inverse() * w;
    if (p2.z() < 0.2) continue;
    world.push_back(w);
    a.push_back((c1.Inverse() * w).hnormalized());
    b.push_back(p2.hnormalized());
  }
  const auto points = TriangulateDlt(c1, a, c2, b);
  for (size_t i = 0; i < world.size(); ++i) {
    ASSERT_TRUE(points[i]);
    EXPECT_LT((*points[i] - world[i]).norm(), 1e-9);
    // The dissertation's Plücker lines agree.
    EXPECT_LT((TriangulatePlucker(c1, a[i], c2, b[i]).point - world[i]).norm(), 1e-9);
  }
}

TEST(OpenCvBaselineTest, FivePointRecoversTheMotionAmongOutliers) {
  core::Rng rng(8);
  Scene s = MakeScene(RandomRotation(rng, 0.3), Vector3d(0.3, 0.05, 0.05), 80, rng);
  for (int j = 56; j < 80; ++j) s.x2[j] += Vector2d(0.1, -0.08);  // 30 % outliers
  const FivePointResult f = FivePointOpenCv(s.x1, s.x2, 1e-4, s.t.norm(), 3);
  ASSERT_TRUE(f.ok);
  EXPECT_LT((f.rotation - s.r).norm(), 1e-6);
  EXPECT_LT((f.translation - s.t).norm(), 1e-6);
  int inliers = 0;
  for (int j = 0; j < 80; ++j) inliers += f.inlier_mask[j];
  EXPECT_EQ(inliers, 56);
  for (int j = 0; j < 56; ++j) EXPECT_LT((f.points_in_camera1[j] - s.points[j]).norm(), 1e-5 * s.points[j].norm());
}

}  // namespace
}  // namespace grove::algos

namespace grove::algos {
namespace {

// Bundle adjustment from perturbed points and a perturbed second camera returns to the exact
// scene (exact observations); with the poses held, the points alone come back.
TEST(BundleAdjustTest, PerturbedPointsAndMotionReturnToTheExactScene) {
  core::Rng rng(5);
  const Matrix3d r = RandomRotation(rng, 0.2);
  const Vector3d t(0.3, 0.05, -0.02);
  const Scene s = MakeScene(r, t, 60, rng);
  const core::Rigid3d world_from_1(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3d::UnitZ())), Vector3d(1, 2, 3));
  const core::Rigid3d c2_from_c1(Eigen::Quaterniond(r), t);
  const core::Rigid3d world_from_2 = world_from_1 * c2_from_c1.Inverse();
  std::vector<Vector3d> truth, start;
  for (const Vector3d& p : s.points) {
    truth.push_back(world_from_1 * p);
    start.push_back(truth.back() + 0.01 * Vector3d(rng.Normal(), rng.Normal(), rng.Normal()));
  }
  // The reported second camera: turned by 0.5° and shifted sideways by 1 cm.
  const core::Rigid3d nudge(Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI / 180, Vector3d(0, 1, 0))), Vector3d(0.0, 0.01, 0.0));
  const core::Rigid3d reported_2 = world_from_2 * nudge;
  BundleAdjustOptions o;
  o.focal_px = 800;
  o.max_iterations = 100;
  const BundleAdjustResult full = BundleAdjustPair(world_from_1, reported_2, s.x1, s.x2, start, o);
  ASSERT_TRUE(full.ok);
  EXPECT_GT(full.initial_rms_px, 1.0);
  EXPECT_LT(full.final_rms_px, 1e-6);
  // The baseline length is kept; with the reported one 0.1 % longer, the scene is that much bigger.
  const double scale = (reported_2.translation - world_from_1.translation).norm() / t.norm();
  for (size_t i = 0; i < truth.size(); ++i) {
    ASSERT_TRUE(full.in_front[i]);
    const Vector3d expected = world_from_1 * (scale * s.points[i]);
    EXPECT_LT((full.points[i] - expected).norm(), 1e-6) << i;
  }
  EXPECT_LT((full.world_from_camera2.rotation.toRotationMatrix() - world_from_2.rotation.toRotationMatrix()).norm(), 1e-7);
  o.refine_pose = false;
  const BundleAdjustResult points_only = BundleAdjustPair(world_from_1, world_from_2, s.x1, s.x2, start, o);
  ASSERT_TRUE(points_only.ok);
  for (size_t i = 0; i < truth.size(); ++i) EXPECT_LT((points_only.points[i] - truth[i]).norm(), 1e-6) << i;
  EXPECT_FALSE(BundleAdjustPair(world_from_1, world_from_2, {}, {}, {}, o).ok);
}

}  // namespace
}  // namespace grove::algos
