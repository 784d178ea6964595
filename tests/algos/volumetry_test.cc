// Volumetry on synthetic ground truth: a spline through exact fixes, a known path and ranges,
// ground on synthetic terrain, two crowns apart and touching, volumes of a sphere and a box.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "algos/volumetry/canopies.h"
#include "algos/volumetry/gis.h"
#include "algos/volumetry/gps_path.h"
#include "algos/volumetry/hedgerow.h"
#include "algos/volumetry/point_cloud.h"
#include "core/hull.h"
#include "core/rng.h"
#include "eval/cloud_checks.h"
#include "eval/volumetry_score.h"
#include "support/test_support.h"

namespace grove::algos {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A vehicle on a circle of radius 10 m at 1 m/s, fixes at 1 Hz.
Vector3d OnCircle(double t) {
  return Vector3d(10.0 * std::sin(t / 10.0), 10.0 - 10.0 * std::cos(t / 10.0), 0.8);
}

std::vector<TimedFix> Fixes(double sigma, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<TimedFix> fixes;
  for (int k = 0; k <= 60; ++k) {
    fixes.push_back({static_cast<double>(k), OnCircle(k) + sigma * Vector3d(rng.Normal(), rng.Normal(), 0.0), 4});
  }
  return fixes;
}

TEST(GpsPathTest, ASplineThroughExactFixesFollowsThePathWithinACentimetre) {
  const GpsPath path(Fixes(0.0, 1), 0.0);
  EXPECT_EQ(path.alpha(), 0.0);
  double worst = 0.0, worst_heading = 0.0;
  for (double t = 0.5; t < 59.5; t += 0.1) {
    worst = std::max(worst, (path.Position(t) - OnCircle(t)).norm());
    const double truth = t / 10.0;  // the tangent turns at 0.1 rad/s from east
    // (Within 2 s of the ends the natural spline's straight ends bend the tangent by ~0.01 rad.)
    if (t > 2 && t < 58) {
      worst_heading = std::max(worst_heading, std::abs(std::remainder(path.Heading(t) - truth, 2 * std::numbers::pi)));
    }
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(worst_heading, 0.003);  // rad (0.17°)
  // The spline's derivative is its own: compare with a difference quotient.
  const SmoothingSpline s({0, 1, 2.5, 3, 5}, {0, 2, 1, 4, 3}, 0.3);
  for (double t : {0.2, 1.7, 2.9, 4.4}) EXPECT_NEAR(s.Derivative(t), (s(t + 1e-6) - s(t - 1e-6)) / 2e-6, 1e-6);
}

TEST(GpsPathTest, SmoothingMatchesTheFixNoiseAndBeatsTheRawFixes) {
  const std::vector<TimedFix> noisy = Fixes(0.5, 2);
  const GpsPath path(noisy, 0.5);
  EXPECT_NEAR(path.residual_rms_m(), 0.5, 1e-3);
  double raw2 = 0.0, spline2 = 0.0;
  for (const TimedFix& f : noisy) {
    raw2 += (f.enu - OnCircle(f.t_s)).head<2>().squaredNorm();
    spline2 += (path.Position(f.t_s) - OnCircle(f.t_s)).head<2>().squaredNorm();
  }
  EXPECT_LT(spline2, 0.5 * raw2);
}

TEST(GpsPathTest, EquationNineThreeAndAKnownPathPutKnownRangesOnKnownPoints) {
  // Eq 9-3 with only γ is the passive turn about z: its transpose turns x towards y.
  EXPECT_LT((RotationYxz(0, 0, 0.3).transpose() - Eigen::AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-15);
  const Eigen::Matrix3d r = RotationYxz(0.2, -0.4, 1.1);
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  // Northward along x = 2 at 1 m/s: heading 90°. A line scanner on the axle, beam at 0 (+y, the
  // vehicle's left = west) and at 90° (up).
  std::vector<TimedFix> fixes;
  for (int k = 0; k <= 10; ++k) fixes.push_back({1.0 * k, Vector3d(2.0, k, 0.8), 4});
  const GpsPath path(fixes, 0.0);
  const std::vector<core::LadarBeam> beams = {
      {3.25, 0, 0, 0.0, 0.0, 1.5}, {4.5, 1, 90, std::numbers::pi / 2, 0.0, 2.0}, {5.0, 2, 3, 0.3, 0.0, 81.0}};  // no return
  const auto cloud = Georeference(beams, path, Eigen::Matrix3d::Identity(), 81.0, false);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_LT((cloud[0].world - Vector3d(0.5, 3.25, 0.8)).norm(), 1e-12);
  EXPECT_LT((cloud[1].world - Vector3d(2.0, 4.5, 2.8)).norm(), 1e-12);
  EXPECT_EQ(cloud[1].beam, 90);
}

TEST(GroundTest, APlaneFitsSlopedTerrainAndTheCutKeepsWhatStandsOnIt) {
  core::Rng rng(3);
  std::vector<CloudPoint> cloud;
  for (int i = 0; i < 4000; ++i) {  // ground sloping 5 % east, 1 cm noise
    const double x = rng.Uniform(-10, 10), y = rng.Uniform(-10, 10);
    cloud.push_back({Vector3d(x, y, 0.05 * x + 0.01 * rng.Normal()), 0.0, 0, 0});
  }
  for (int i = 0; i < 1500; ++i) {  // a box of returns 0.5 to 2 m above it
    const double x = rng.Uniform(-1, 1), y = rng.Uniform(-1, 1);
    cloud.push_back({Vector3d(x, y, 0.05 * x + rng.Uniform(0.5, 2.0)), 0.0, 1, 0});
  }
  const GroundPlane g = FitGround(cloud, GroundOptions{});
  EXPECT_GT(g.inliers, 1000);
  EXPECT_NEAR(g.Height(Vector3d(4, 3, 0.2)), 0.0, 0.005);
  EXPECT_NEAR(g.Height(Vector3d(-6, 0, 0.7)), 1.0, 0.005);
  const auto above = AboveGround(cloud, g, 0.2);
  EXPECT_EQ(above.size(), 1500u);
  for (int i : above) EXPECT_EQ(cloud[static_cast<size_t>(i)].scan, 1);
}

// Points on a sphere's surface and inside a box.
std::vector<Vector3d> Sphere(const Vector3d& c, double r, int n, core::Rng& rng) {
  std::vector<Vector3d> out;
  for (int i = 0; i < n; ++i) out.push_back(c + r * Vector3d(rng.Normal(), rng.Normal(), rng.Normal()).normalized());
  return out;
}

TEST(CanopyTest, TwoCrownsAMetreApartAreTwoAndTouchingOnesAreOne) {
  core::Rng rng(4);
  for (const auto& [gap, expected] : {std::pair{1.0, 2u}, std::pair{0.0, 1u}}) {
    std::vector<Vector3d> points = Sphere(Vector3d(0, 0, 2), 1.5, 3000, rng);
    const auto other = Sphere(Vector3d(3.0 + gap, 0, 2), 1.5, 3000, rng);
    points.insert(points.end(), other.begin(), other.end());
    const auto groups = EuclideanClusters(points, ClusterOptions{});
    ASSERT_EQ(groups.size(), expected) << gap;
    if (expected == 2u) {
      for (int i : groups[0]) EXPECT_EQ(i < 3000, groups[0][0] < 3000);
    }
  }
  // With a planting map the touching pair is split again.
  std::vector<Vector3d> touching = Sphere(Vector3d(0, 0, 2), 1.5, 500, rng);
  const auto other = Sphere(Vector3d(3.0, 0, 2), 1.5, 500, rng);
  touching.insert(touching.end(), other.begin(), other.end());
  const auto by_tree = AssignToTrees(touching, {Vector2d(0, 0), Vector2d(3, 0), Vector2d(20, 0)}, 2.0);
  EXPECT_EQ(by_tree[0].size(), 500u);
  EXPECT_EQ(by_tree[1].size(), 500u);
  EXPECT_TRUE(by_tree[2].empty());
}

// A crown of 3000 returns, a sparse tuft of 5 returns 0.6 m beyond it (too few for a canopy of
// their own) and a post of 5 returns 3 m away: the tuft joins the crown, the post is clutter; with
// attach_m 0 both are dropped.
TEST(CanopyTest, SparseReturnsNearACanopyJoinItAndFarOnesAreClutter) {
  core::Rng rng(7);
  std::vector<Vector3d> points = Sphere(Vector3d(0, 0, 2), 1.5, 3000, rng);
  for (int k = 0; k < 5; ++k) points.emplace_back(2.1 + 0.02 * k, 0.0, 2.0);  // 0.6 m past the crown's side
  for (int k = 0; k < 5; ++k) points.emplace_back(4.5, 0.0, 0.5 + 0.05 * k);  // a post, 3 m from it
  const auto joined = EuclideanClusters(points, ClusterOptions{});
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), 3005u);
  EXPECT_TRUE(std::is_sorted(joined[0].begin(), joined[0].end()));
  EXPECT_EQ(joined[0].back(), 3004);  // the tuft's last, not the post's first
  ClusterOptions drop;
  drop.attach_m = 0.0;
  const auto dropped = EuclideanClusters(points, drop);
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].size(), 3000u);
}

TEST(CanopyTest, TetrahedraAndHullVolumesOfASphereAndABoxAreWithinAPercent) {
  core::Rng rng(5);
  const double r = 1.2;
  const CanopyMeasure sphere = MeasureCanopy(Sphere(Vector3d(0, 0, 2), r, 20000, rng), GroundPlane{}, 10.0);
  const double analytic = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  ASSERT_TRUE(sphere.ok);
  EXPECT_NEAR(sphere.delaunay_m3 / analytic, 1.0, 0.01);
  EXPECT_NEAR(sphere.convex_hull_m3 / analytic, 1.0, 0.01);
  EXPECT_NEAR(sphere.delaunay_m3, sphere.convex_hull_m3, 1e-9 * analytic);  // the same solid
  EXPECT_NEAR(sphere.height_m, 3.2, 0.01);
  std::vector<Vector3d> box;
  for (int i = 0; i < 20000; ++i) box.emplace_back(rng.Uniform(0, 2), rng.Uniform(0, 1), rng.Uniform(0, 0.5));
  const CanopyMeasure b = MeasureCanopy(box, GroundPlane{}, 10.0);
  EXPECT_NEAR(b.delaunay_m3, 1.0, 0.01);
  EXPECT_NEAR(b.convex_hull_m3, 1.0, 0.01);
  // A concave solid: two cubes joined by a thin bar. The hull fills the gap, the alpha shape not.
  std::vector<Vector3d> dumbbell;
  for (int i = 0; i < 6000; ++i) {
    const double x = rng.Uniform(0, 1), y = rng.Uniform(0, 1), z = rng.Uniform(0, 1);
    dumbbell.emplace_back(x, y, z);
    dumbbell.emplace_back(x + 3.0, y, z);
  }
  for (int i = 0; i < 2000; ++i) dumbbell.emplace_back(rng.Uniform(1, 3), 0.5 + 0.05 * rng.Uniform(), 0.5 + 0.05 * rng.Uniform());
  const CanopyMeasure d = MeasureCanopy(dumbbell, GroundPlane{}, 0.3);
  EXPECT_NEAR(d.convex_hull_m3, 4.0, 0.05);
  EXPECT_LT(d.alpha_shape_m3, 2.1);
  EXPECT_GT(d.alpha_shape_m3, 1.9);
  // A hollow crown, as a LADAR sees it: returns in its outer 10 cm only. Its inside is large
  // tetrahedra that no opening reaches, so the carved alpha shape keeps them (within 3 % of the
  // ball); keeping only the small tetrahedra, as before, kept under half of it.
  std::vector<Vector3d> shell_points;
  for (const Vector3d& p : Sphere(Vector3d(0, 0, 2), 1.0, 20000, rng)) {
    shell_points.push_back(Vector3d(0, 0, 2) + (p - Vector3d(0, 0, 2)) * rng.Uniform(1.1, 1.2));
  }
  const CanopyMeasure shell = MeasureCanopy(shell_points, GroundPlane{}, 0.3);
  EXPECT_NEAR(shell.alpha_shape_m3 / shell.convex_hull_m3, 1.0, 0.03);
  double small_only = 0.0;
  for (const auto& t : core::DelaunayTetrahedra(shell_points)) {
    const Vector3d &a = shell_points[t[0]], &b = shell_points[t[1]], &c = shell_points[t[2]], &e = shell_points[t[3]];
    Eigen::Matrix3d m;
    m.row(0) = (b - a).transpose(), m.row(1) = (c - a).transpose(), m.row(2) = (e - a).transpose();
    const Vector3d rhs(0.5 * (b - a).squaredNorm(), 0.5 * (c - a).squaredNorm(), 0.5 * (e - a).squaredNorm());
    if (std::abs(m.determinant()) > 1e-18 && (m.inverse() * rhs).norm() <= 0.3) small_only += std::abs(m.determinant()) / 6.0;
  }
  EXPECT_LT(small_only / shell.convex_hull_m3, 0.5);
  EXPECT_FALSE(MeasureCanopy({Vector3d(0, 0, 0)}, GroundPlane{}, 1.0).ok);
}

TEST(GisTest, TheVolumeGridHoldsEachCellsColumnOfTheHullAndSumsToItsVolume) {
  const core::LocalFrame frame(core::Geodetic{29.64, -82.35, 30.0});
  EXPECT_EQ(UtmZoneOf(frame), std::make_pair(17, true));
  std::vector<Eigen::Vector3d> box;
  for (double x : {0.0, 2.0}) {
    for (double y : {0.0, 2.0}) {
      for (double z : {0.5, 1.5}) box.emplace_back(x, y, z);
    }
  }
  const std::vector<Eigen::Vector4d> planes = core::ConvexHullPlanes(box);
  ASSERT_FALSE(planes.empty());
  const auto inside = core::VerticalExtent(planes, 1.0, 1.3);
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->first, 0.5, 1e-9);
  EXPECT_NEAR(inside->second, 1.5, 1e-9);
  EXPECT_FALSE(core::VerticalExtent(planes, 2.1, 1.0));
  const UtmGrid g = CanopyVolumeGrid({box}, frame, 0.5, 1.0);
  EXPECT_EQ(g.zone, 17);
  EXPECT_EQ(std::fmod(g.west_m, 0.5), 0.0);  // corners on whole cells
  double sum = 0.0;
  int full = 0, empty = 0;
  for (float v : g.values) {
    if (std::isnan(v)) {
      ++empty;
      continue;
    }
    sum += v;
    full += std::abs(v - 0.25f) < 1e-4f;
  }
  // The box's sides are not on cell edges (the frame's origin is not, and the UTM grid turns by
  // the meridian convergence), so the cells along them are part in, part out: the midpoint rule
  // is off by at most the band of half a cell round the 8-m perimeter, 2 m³, and far less here.
  EXPECT_NEAR(sum, 4.0, 1.0);
  EXPECT_GE(full, 9);  // the 3 × 3 cells wholly inside at the least
  EXPECT_GT(empty, 0);
  // A finer grid converges to the volume.
  double fine = 0.0;
  for (float v : CanopyVolumeGrid({box}, frame, 0.05, 0.2).values) fine += std::isnan(v) ? 0.0 : v;
  EXPECT_NEAR(fine, 4.0, 0.1);
}

TEST(GisTest, TheIdwGridHasThePointsValueAtThePointAndNoDataBeyondItsReach) {
  const core::LocalFrame frame(core::Geodetic{29.64, -82.35, 30.0});
  const UtmGrid g = IdwGrid({{0.0, 0.0}, {4.0, 0.0}}, {2.0, 6.0}, frame, 0.5, 10.0, 2.0, 6.0);
  float low = 1e9f, high = -1e9f;
  int none = 0;
  for (float v : g.values) {
    if (std::isnan(v)) {
      ++none;
      continue;
    }
    low = std::min(low, v), high = std::max(high, v);
  }
  EXPECT_GT(none, 0);  // the corners, over 6 m from both points
  EXPECT_GE(low, 2.0f);
  EXPECT_LE(high, 6.0f);
  EXPECT_NEAR(low, 2.0f, 0.2f);  // the cell nearest each point takes nearly its value
  EXPECT_NEAR(high, 6.0f, 0.2f);
}

// Two true trees: one scanned all round (a ring of returns in its crown's outer half), one from
// one side (a half ring, with a stray return in every other sector: under a tenth of the busiest).
// The first is fully seen and headlines the errors; the second is scored apart. The fixes past the
// true path's end are left out of its ATE.
TEST(VolumetryScoreTest, OnlyFullySeenCanopiesHeadlineTheErrorsAndThePathEndIsNotStale) {
  testing::ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "truth");
  std::ofstream(dir.path() / "truth/canopies.csv")
      << "id,tree,x_m,y_m,z_base_m,height_m,volume_m3,hull_volume_m3,footprint_area_m2,footprint_radius_m,row,index,replant\n"
         "1,1,0,0,0,2.5,10,10,7.07,1.5,0,0,0\n"
         "2,2,10,0,0,2.5,10,10,7.07,1.5,0,1,0\n";
  std::ofstream(dir.path() / "truth/ladar_poses.tum") << "0 0 0 1 0 0 0 1\n10 10 0 1 0 0 0 1\n";
  const auto canopy = [](double cx, double turn, double volume) {
    eval::MeasuredCanopy c;
    for (int k = 0; k < 240; ++k) {
      const double a = turn * 2 * std::numbers::pi * k / 240.0;
      c.points_xy.emplace_back(cx + 1.2 * std::cos(a), 1.2 * std::sin(a));
      c.heights_m.push_back(0.1 + 2.3 * (k % 10) / 9.0);
    }
    c.volume_m3 = {{"convex_hull", volume}, {"delaunay", volume}, {"alpha_shape", volume}};
    c.height_m = 2.4;
    return c;
  };
  eval::MeasuredCanopy half = canopy(10.0, 0.5, 5.0);
  for (int s = 6; s < 12; ++s) {  // one stray return in each far sector
    const double a = (s + 0.5) * std::numbers::pi / 6 - std::numbers::pi;
    half.points_xy.emplace_back(10.0 + 1.2 * std::cos(a), 1.2 * std::sin(a));
    half.heights_m.push_back(1.0);
  }
  std::vector<eval::TimedPosition> fixes;
  for (int t = 0; t <= 12; ++t) fixes.push_back({static_cast<double>(t), Vector3d(t, 0, 1)});
  const eval::VolumetryScore s = eval::ScoreVolumetry(
      {canopy(0.0, 1.0, 9.0), half}, fixes, [](double t) { return Vector3d(t, 0, 1); }, dir.path());
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(s.rows[0].azimuth_coverage, 1.0);
  EXPECT_TRUE(s.rows[0].fully_seen);
  EXPECT_DOUBLE_EQ(s.rows[0].height_coverage, 1.0);
  EXPECT_DOUBLE_EQ(s.rows[1].azimuth_coverage, 0.5);
  EXPECT_FALSE(s.rows[1].fully_seen);
  EXPECT_EQ(s.scored, 1);
  EXPECT_EQ(s.partly_seen, 1);
  EXPECT_NEAR(s.volume_error_pct.at("convex_hull"), 10.0, 1e-9);  // the fully seen one only
  EXPECT_EQ(s.volume_errors.at("convex_hull").n, 1);
  EXPECT_NEAR(s.volume_errors.at("convex_hull").median_pct, -10.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.volume_errors.at("convex_hull").within_10pct_share, 1.0);
  EXPECT_NEAR(s.volume_errors_partly_seen.at("convex_hull").median_pct, -50.0, 1e-9);
  EXPECT_NEAR(s.height_error_m, 0.1, 1e-9);
  EXPECT_EQ(s.path_fixes_scored, 11);  // t = 11 and 12 lie past the last pose
  EXPECT_NEAR(s.path_ate_raw_m, 0.0, 1e-12);
}

TEST(VolumetryScoreTest, VolumeErrorsSummariseTheSignedErrors) {
  const eval::VolumeErrors e = eval::SummariseVolumeErrors({-12.0, -8.0, 4.0, 20.0});
  EXPECT_EQ(e.n, 4);
  EXPECT_DOUBLE_EQ(e.mean_abs_pct, 11.0);
  EXPECT_DOUBLE_EQ(e.median_pct, 4.0);       // the sample at rank round(0.5 · 3) = 2 (core::Median)
  EXPECT_DOUBLE_EQ(e.median_abs_pct, 12.0);  // of 4, 8, 12, 20
  EXPECT_DOUBLE_EQ(e.p95_abs_pct, 20.0);
  EXPECT_DOUBLE_EQ(e.max_abs_pct, 20.0);
  EXPECT_DOUBLE_EQ(e.within_10pct_share, 0.5);
  EXPECT_EQ(eval::SummariseVolumeErrors({}).n, 0);
}

// Two hedges 3 m apart, 10 m long, 1 m wide, from 0.5 m to 2.5 m above a level ground, their
// returns on a 5-cm grid through the whole box: every metre is 2.5 m high, 0.85 m wide (the 5–95 %
// spread of the 20 grid columns, 0.075 to 0.925), 0.95 m × 2 m in cross-section (20 bands of
// 0.1 m, give or take the one the band edge splits); TRV = H · W · 10 000 / 3. A handful of stray
// returns 1.5 m beyond the second row is no third row.
// A block wider across its rows than along them (six 4-m hedges 3 m apart: 4 m × 15.9 m) has its
// major axis across the rows; the direction of travel (a serpentine's alleys) gives the rows'.
TEST(HedgerowTest, TheTravelPicksTheRowsAxisOfABlock) {
  std::vector<Vector3d> points;
  for (int row = 0; row < 6; ++row) {
    for (double x = 0.025; x < 4.0; x += 0.05) {
      for (double y = 0.025; y < 0.9; y += 0.05) {
        for (double z = 0.5; z <= 2.0 + 1e-9; z += 0.1) points.emplace_back(x, 3.0 * row + y, z);
      }
    }
  }
  GroundPlane ground;
  const Hedgerows major = MeasureHedgerows(points, ground, HedgerowOptions{});
  EXPECT_NEAR(std::abs(major.along.y()), 1.0, 1e-9);  // across: one "row" 15.9 m long
  ASSERT_EQ(major.rows.size(), 1u);
  // A serpentine down the alleys: long legs along ±x, short turns along y.
  std::vector<Vector3d> path;
  for (int alley = 0; alley < 7; ++alley) {
    const double y = 3.0 * alley - 1.05;
    for (double x = -1.0; x <= 5.0 + 1e-9; x += 0.5) path.emplace_back(alley % 2 ? 4.0 - x : x, y, 0.5);
  }
  const std::optional<Eigen::Vector2d> travel = MainTravelAxis(path);
  ASSERT_TRUE(travel);
  EXPECT_NEAR(std::abs(travel->x()), 1.0, 0.02);
  HedgerowOptions o;
  o.travel = travel;
  const Hedgerows h = MeasureHedgerows(points, ground, o);
  EXPECT_NEAR(std::abs(h.along.x()), 1.0, 1e-4);
  ASSERT_EQ(h.rows.size(), 6u);
  for (const HedgerowRow& r : h.rows) EXPECT_NEAR(r.length_m, 3.95, 1e-3);
  ASSERT_TRUE(h.row_spacing_m);
  EXPECT_NEAR(*h.row_spacing_m, 3.0, 1e-6);
  EXPECT_FALSE(MainTravelAxis({Vector3d::Zero(), Vector3d(0.001, 0, 0)}));  // shorter than 1 cm
}

TEST(HedgerowTest, ABoxHedgeHasItsHeightWidthCrossSectionAndTreeRowVolume) {
  std::vector<Vector3d> points;
  for (double across : {0.0, 3.0}) {
    for (double x = 0.025; x < 10.0; x += 0.05) {
      for (double y = 0.025; y < 1.0; y += 0.05) {
        for (double z = 0.5; z <= 2.5 + 1e-9; z += 0.05) points.emplace_back(x, across + y, z);
      }
    }
  }
  for (int k = 0; k < 20; ++k) points.emplace_back(0.5 * k, 5.5, 1.0);
  GroundPlane ground;  // z = 0
  const Hedgerows h = MeasureHedgerows(points, ground, HedgerowOptions{});
  ASSERT_EQ(h.rows.size(), 2u);
  EXPECT_NEAR(std::abs(h.along.x()), 1.0, 1e-9);
  ASSERT_TRUE(h.row_spacing_m);
  EXPECT_NEAR(*h.row_spacing_m, 3.0, 1e-9);
  for (const HedgerowRow& r : h.rows) {
    EXPECT_NEAR(r.length_m, 9.95, 1e-4);  // the axis turned a few µrad by the stray returns
    EXPECT_DOUBLE_EQ(r.continuity, 1.0);
    EXPECT_NEAR(r.height_m, 2.5, 1e-6);
    EXPECT_NEAR(r.width_m, 0.85, 0.015);
    EXPECT_NEAR(r.cross_section_m2, 0.95 * 2.0, 0.1);
    EXPECT_NEAR(r.volume_m3, 10.0 * r.cross_section_m2, 1e-6);
    ASSERT_TRUE(r.trv_m3_per_ha);
    EXPECT_NEAR(*r.trv_m3_per_ha, r.height_m * r.width_m * 10000.0 / 3.0, 1e-6);
  }
  // A 3-m gap in one hedge empties two of its ten metre slices: continuity 0.8.
  std::vector<Vector3d> gappy;
  for (const Vector3d& p : points) {
    if (p.y() < 2.0 && (p.x() < 3.5 || p.x() >= 6.5)) gappy.push_back(p);
  }
  const Hedgerows one = MeasureHedgerows(gappy, ground, HedgerowOptions{});
  ASSERT_EQ(one.rows.size(), 1u);
  EXPECT_DOUBLE_EQ(one.rows[0].continuity, 0.8);
  EXPECT_FALSE(one.row_spacing_m);  // one row and no spacing given: no TRV
  EXPECT_FALSE(one.rows[0].trv_m3_per_ha);
}

}  // namespace
}  // namespace grove::algos
