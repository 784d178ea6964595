// The realism measures against canopies whose answer is known: Beer–Lambert's inversion of an
// exact gap fraction, and a random cloud of small square leaves (uniform positions, normals
// uniform on the sphere: G = 1/2) of known leaf area density, cast through by Embree, whose gap
// fraction is exp(−G·LAI/cos θ) and whose LAI the inversion gives back.
#include "eval/realism.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "core/ids.h"
#include "core/recording.h"
#include "scenes/mesh.h"
#include "sensors/embree_caster.h"
#include "sensors/ray_geometry.h"
#include "support/test_support.h"

namespace grove::eval {
namespace {

TEST(RealismTest, BeerLambertInvertsAnExactGapFraction) {
  const double theta = std::numbers::pi / 6;
  EXPECT_NEAR(*BeerLambertLai(std::exp(-0.5 * 3.0 / std::cos(theta)), theta), 3.0, 1e-12);
  EXPECT_NEAR(*BeerLambertLai(std::exp(-0.7 * 2.0), 0.0, 0.7), 2.0, 1e-12);
  EXPECT_EQ(*BeerLambertLai(1.0, 0.0), 0.0);  // every beam through: no leaves
  EXPECT_FALSE(BeerLambertLai(0.0, 0.0));     // none through: unbounded
  EXPECT_FALSE(BeerLambertLai(1.5, 0.0));
  EXPECT_FALSE(BeerLambertLai(0.5, std::numbers::pi / 2));
  EXPECT_FALSE(BeerLambertLai(std::nan(""), 0.0));
}

TEST(RealismTest, TheSilhouetteGapFractionCountsTheSkyInsideEachRowsSpan) {
  // 6 × 3: row 0's crown spans 1 … 4, one sky pixel and another tree's between; row 1 has none
  // of it; row 2 one pixel. Of the 5 pixels inside, 1 is sky.
  const std::uint32_t crown = core::MakeId(core::IdClass::kLeaf, 1, 0), other = core::MakeId(core::IdClass::kLeaf, 2, 0);
  const std::vector<std::uint32_t> ids = {0, crown, 0,     other, crown, 0,  //
                                          0, 0,     0,     0,     0,     0,  //
                                          0, 0,     crown, 0,     0,     0};
  const auto mine = [&](std::uint32_t id) { return id == crown; };
  EXPECT_DOUBLE_EQ(*SilhouetteGapFraction(ids, 6, 3, mine), 1.0 / 5.0);
  EXPECT_FALSE(SilhouetteGapFraction(ids, 6, 3, [](std::uint32_t) { return false; }));
  const std::vector<std::uint32_t> hits = {0, crown, other, 0};
  EXPECT_DOUBLE_EQ(*BeamGapFraction(hits, mine), 0.75);
  EXPECT_FALSE(BeamGapFraction({}, mine));
}

// `leaves` squares of side `side` at uniform positions in [0, size]² × [0, depth], their normals
// uniform on the sphere, each two triangles with its own leaf id.
scenes::Mesh RandomLeafCloud(int leaves, double side, double size, double depth, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  scenes::Mesh mesh;
  for (int i = 0; i < leaves; ++i) {
    const Eigen::Vector3d centre(size * uniform(rng), size * uniform(rng), depth * uniform(rng));
    const Eigen::Vector3d n = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
    const double spin = 2 * std::numbers::pi * uniform(rng);
    const Eigen::Vector3d e1 = 0.5 * side * (std::cos(spin) * a + std::sin(spin) * b), e2 = n.cross(e1);
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    const std::array<Eigen::Vector3d, 4> corners = {centre - e1 - e2, centre + e1 - e2, centre + e1 + e2, centre - e1 + e2};
    for (const Eigen::Vector3d& corner : corners) {
      mesh.positions.push_back(corner.cast<float>());
      mesh.normals.push_back(n.cast<float>());
      mesh.ids.push_back(core::MakeId(core::IdClass::kLeaf, 1, static_cast<std::uint32_t>(i % 0xffff)));
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.triangles.push_back({first, first + 2, first + 3});
  }
  return mesh;
}

// LAI 2: a leaf area density of 2 m²/m³ over 1 m, in leaves of 5 cm (7,200 over 3 m × 3 m: 18
// m² of leaves), ready to be cast through.
struct LeafSlab {
  static constexpr double kDensity = 2.0, kDepth = 1.0, kSize = 3.0, kSide = 0.05;
  explicit LeafSlab(unsigned seed)
      : cloud(RandomLeafCloud(static_cast<int>(std::lround(kDensity * kSize * kSize * kDepth / (kSide * kSide))), kSide, kSize,
                              kDepth, seed)) {
    geometry.surfaces.push_back({&cloud, nullptr});
    caster.emplace(geometry);
  }
  LeafSlab(const LeafSlab&) = delete;  // the caster holds the geometry, which holds the cloud
  std::vector<sensors::RayHit> Trace(const std::vector<sensors::Ray>& rays) const {
    std::vector<sensors::RayHit> hits(rays.size());
    caster->Trace(rays, hits);
    return hits;
  }
  scenes::Mesh cloud;
  sensors::RayGeometry geometry;
  std::optional<sensors::EmbreeCaster> caster;
};

TEST(RealismTest, ARandomLeafCloudsGapFractionAndLaiAreTheAnalyticOnes) {
  const LeafSlab slab(41);
  const double depth = LeafSlab::kDepth, lai = LeafSlab::kDensity * LeafSlab::kDepth;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> inner(1.0, 2.0);  // away from the cloud's sides
  for (const double theta : {0.0, std::numbers::pi / 6, std::numbers::pi / 4}) {
    const Eigen::Vector3d down(std::sin(theta), 0.0, -std::cos(theta));
    std::vector<sensors::Ray> rays;
    for (int i = 0; i < 8000; ++i) {
      const Eigen::Vector3d exit(inner(rng), inner(rng), 0.0);  // where the beam leaves the slab
      const Eigen::Vector3d origin = exit - down * ((depth + 0.5) / std::cos(theta));
      rays.push_back({origin, down, (depth + 1.0) / std::cos(theta)});
    }
    const std::vector<sensors::RayHit> hits = slab.Trace(rays);
    std::vector<std::uint32_t> ids;
    for (const sensors::RayHit& h : hits) ids.push_back(h.id);
    const double gap = *BeamGapFraction(ids, [](std::uint32_t id) { return id != 0; });
    const double expected = std::exp(-0.5 * lai / std::cos(theta));
    // The beams' binomial σ is ≤ 0.006 over 8,000; the cloud's own count in the column they cross
    // varies by about 3 % (some 800 leaves).
    EXPECT_NEAR(gap, expected, 0.03) << theta;
    const double measured = *BeerLambertLai(gap, theta);
    EXPECT_NEAR(measured, lai, 0.1 * lai) << theta;
    std::printf("zenith %.0f°: gap fraction %.4f (analytic %.4f), LAI %.3f (true %.1f)\n", theta * 180 / std::numbers::pi, gap,
                expected, measured, lai);
  }
}

// Two views of tree 1 through the run's camera (200 × 100 px, f = 100) 2 m from its fruit: the south view shows A whole,
// B's upper half (≥ 10 %: seen), F's 4 pixels (under 10 %: not) and tree 2's D whole; the north
// view shows C whole; E is behind the south view. Per view 3 and 1 fruit seen; tree 1's four
// fruit: 2/4 and 1/4 a view (the upper median of the two: 0.5), 3/4 both views together.
TEST(RealismTest, TreeViewsCountTheFruitEachShowsAndTheShareOfItsTrees) {
  testing::ScratchDir dir;
  const auto fruit = [](int tree, int k, double x, double y, double z) {
    return core::TrueFruit{core::MakeId(core::IdClass::kFruit, static_cast<std::uint32_t>(tree), static_cast<std::uint32_t>(k)),
                           tree, Eigen::Vector3d(x, y, z), 0.1, true};
  };
  const std::vector<core::TrueFruit> fruits = {fruit(1, 1, 0, 2, 0),       // A: south view (99.5, 49.5), r 5 px
                                               fruit(1, 2, 0.6, 2, 0),     // B: south view (129.5, 49.5)
                                               fruit(1, 3, -0.6, 2, 0),    // C: north view (129.5, 49.5)
                                               fruit(1, 4, 0, -2, 0),      // E: behind the south view
                                               fruit(2, 1, 0, 2, 0.6),     // D: south view (99.5, 19.5)
                                               fruit(2, 2, 0.6, 2, 0.6)};  // F: south view (129.5, 19.5)
  core::WriteTrueFruits(dir.path(), fruits);
  std::vector<core::TreeView> views(2);
  std::vector<core::Image> ids;
  for (int k = 0; k < 2; ++k) {
    core::TreeView& v = views[static_cast<size_t>(k)];
    v.view = k, v.tree = 1, v.side = k == 0 ? "south" : "north";
    const double north = k == 0 ? 1.0 : -1.0;
    Eigen::Matrix3d r;
    r.col(2) = Eigen::Vector3d(0, north, 0), r.col(1) = -Eigen::Vector3d::UnitZ(), r.col(0) = r.col(1).cross(r.col(2));
    v.world_from_camera = core::Rigid3d(Eigen::Quaterniond(r), Eigen::Vector3d(0, k == 0 ? 0.0 : 4.0, 0));
    ids.push_back(core::Image::Make(200, 100, 4));
  }
  core::CameraModel camera;  // the run's camera, which the views look through
  camera.width = 200, camera.height = 100, camera.fx = camera.fy = 100, camera.cx = 99.5, camera.cy = 49.5;
  core::WriteIntrinsics(dir.path(), camera);
  const auto paint = [&](int view, const core::TrueFruit& f, int u0, int u1, int v0, int v1) {
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        std::uint8_t* p = ids[static_cast<size_t>(view)].Pixel8(u, v);
        for (int b = 0; b < 4; ++b) p[b] = static_cast<std::uint8_t>(f.id >> (8 * b));
      }
    }
  };
  paint(0, fruits[0], 90, 109, 40, 59);   // A whole
  paint(0, fruits[1], 120, 139, 40, 49);  // B above its centre row
  paint(0, fruits[4], 90, 109, 10, 29);   // D whole
  paint(0, fruits[5], 129, 130, 19, 20);  // F: 4 of its ~80 points
  paint(1, fruits[2], 120, 139, 40, 59);  // C whole
  core::WriteTreeViews(dir.path(), views, ids);
  ASSERT_EQ(core::ReadTreeViews(dir.path()).size(), 2u);
  const TreeViewRealism r = MeasureTreeViewRealism(dir.path(), fruits);
  EXPECT_EQ(r.views, 2);
  EXPECT_EQ(r.trees, 1);
  EXPECT_EQ(*r.fruit_seen_median, 3.0);
  EXPECT_EQ(*r.fruit_seen_max, 3.0);
  EXPECT_EQ(*r.share_seen_one_view_median, 0.5);
  EXPECT_EQ(*r.share_seen_both_views_median, 0.75);
  // No views: nothing measured, null rather than 0.
  testing::ScratchDir none;
  const TreeViewRealism empty = MeasureTreeViewRealism(none.path(), fruits);
  EXPECT_EQ(empty.views, 0);
  EXPECT_FALSE(empty.fruit_seen_median);
  EXPECT_FALSE(empty.share_seen_both_views_median);
}

// A tree-views table that is not one is refused by file and line.
TEST(RealismTest, AMalformedTreeViewsTableIsNamedByItsLine) {
  testing::ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "truth");
  testing::WriteText(dir.path() / "truth/tree_views.csv",
                     "view,tree,side,tx,ty,tz,qx,qy,qz,qw\n0,1,south,0,0,0,0,0,0,1\n1,1,north,0,0,nan,0,0,0,1\n");
  try {
    core::ReadTreeViews(dir.path());
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tree_views.csv:3: expected view,tree,side"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("finite numbers"), std::string::npos) << e.what();
  }
  testing::WriteText(dir.path() / "truth/tree_views.csv", "view,tree,side,tx,ty,tz,qx,qy,qz,qw\n0,1,south,0,0,0,0,0,0,2\n");
  try {
    core::ReadTreeViews(dir.path());
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tree_views.csv:2: the rotation qx, qy, qz, qw is not a unit quaternion"),
              std::string::npos)
        << e.what();
  }
}

TEST(RealismTest, TheGrovesTruthGivesFruitPerTreeTheirDiameterAndTheLai) {
  // Three trees: 2 fruit, 1 fruit, none (counted: 0); diameters 70, 80, 90 mm; leaf areas 10, 20
  // and 30 m² over 5, 5 and 10 m² of footprint (LAI 2, 4, 3).
  std::vector<core::TrueCanopy> canopies(3);
  for (int k = 0; k < 3; ++k) {
    canopies[k].tree = k + 1;
    canopies[k].leaf_area_m2 = 10.0 * (k + 1);
    canopies[k].footprint_area_m2 = k < 2 ? 5.0 : 10.0;
  }
  const std::vector<core::TrueFruit> fruits = {{0, 1, Eigen::Vector3d::Zero(), 0.035, true},
                                               {0, 1, Eigen::Vector3d::Zero(), 0.045, false},
                                               {0, 2, Eigen::Vector3d::Zero(), 0.04, true}};
  const GroveRealism r = MeasureGroveRealism(canopies, fruits);
  EXPECT_EQ(r.trees, 3);
  EXPECT_EQ(*r.fruit_per_tree_median, 1.0);
  EXPECT_NEAR(*r.fruit_diameter_mm_median, 80.0, 1e-9);
  EXPECT_EQ(*r.leaf_area_m2_median, 20.0);
  EXPECT_EQ(*r.lai_median, 3.0);
  // A table without the column: no leaf area, no LAI.
  for (core::TrueCanopy& c : canopies) c.leaf_area_m2.reset();
  EXPECT_FALSE(MeasureGroveRealism(canopies, fruits).lai_median);
  EXPECT_FALSE(MeasureGroveRealism({}, {}).fruit_per_tree_median);
}

TEST(RealismTest, AVoxelGetsTheBeamsPathAndTheContactWhereItEnds) {
  // 1 m³ in 0.5 m voxels; a beam along x at y = z = 0.25 crosses two, ending on a leaf at 0.75
  // m: 0.5 m of path in the first (seen, empty), 0.25 m and the contact in the second (not yet
  // seen: less path than its size).
  VoxelLeafArea box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.5);
  box.Add({-1.0, 0.25, 0.25}, Eigen::Vector3d::UnitX(), 1.75, true);
  EXPECT_EQ(box.beams(), 1);
  EXPECT_EQ(box.LeafArea(), 0.0);
  EXPECT_DOUBLE_EQ(box.SeenShare(), 1.0 / 8.0);
  // A second beam through: 0.5 m more in each. LAD in the second 1/(G·0.75), times 0.125 m³.
  box.Add({-1.0, 0.25, 0.25}, Eigen::Vector3d::UnitX(), 81.0, false);
  EXPECT_NEAR(box.LeafArea(), 1.0 / (0.5 * 0.75) * 0.125, 1e-12);
  EXPECT_DOUBLE_EQ(box.SeenShare(), 2.0 / 8.0);
  box.Add({-1.0, 0.75, 0.75}, Eigen::Vector3d::UnitX(), 0.5, true);  // ends before the box
  box.Add({-1.0, 2.0, 0.25}, Eigen::Vector3d::UnitX(), 81.0, true);  // passes beside it
  EXPECT_EQ(box.beams(), 2);
  // An end on the ground, inside: the path up to it (0.5 m, in one voxel), no contact.
  box.Add({0.75, 0.75, 2.0}, -Eigen::Vector3d::UnitZ(), 1.5, false);
  EXPECT_NEAR(box.LeafArea(), 1.0 / (0.5 * 0.75) * 0.125, 1e-12);
  EXPECT_DOUBLE_EQ(box.SeenShare(), 3.0 / 8.0);
}

TEST(RealismTest, VoxelBeerLambertGivesARandomLeafCloudsLeafArea) {
  // The cloud of the test above (18 m² of leaves in 3 m × 3 m × 1 m), seen by 60,000 beams from
  // every side of it, as a scanner driven around a tree sees it: the voxels' sum within 10 %.
  const LeafSlab slab(43);
  const double density = LeafSlab::kDensity, depth = LeafSlab::kDepth, size = LeafSlab::kSize;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<sensors::Ray> rays;
  for (int i = 0; i < 60000; ++i) {
    const Eigen::Vector3d target(size * uniform(rng), size * uniform(rng), depth * uniform(rng));
    const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), 0.3 * normal(rng)).normalized();
    rays.push_back({target - 6.0 * d, d, 20.0});
  }
  const std::vector<sensors::RayHit> hits = slab.Trace(rays);
  VoxelLeafArea box(Eigen::Vector3d::Zero(), Eigen::Vector3d(size, size, depth), kLaiVoxelM);
  for (size_t i = 0; i < rays.size(); ++i) {
    box.Add(rays[i].origin, rays[i].direction, hits[i].id != 0 ? hits[i].range_m : rays[i].max_range_m, hits[i].id != 0);
  }
  const double truth = density * size * size * depth;
  EXPECT_NEAR(box.LeafArea(), truth, 0.1 * truth);
  EXPECT_DOUBLE_EQ(box.SeenShare(), 1.0);
  std::printf("voxel Beer–Lambert: %.2f m² of leaves (true %.1f m²)\n", box.LeafArea(), truth);
}

TEST(RealismTest, TheLadarMeterCountsTheBeamsThroughEachCrownsCore) {
  // A tree at the origin, 2 m tall, footprint radius 1 m (π m², 6.28 m² of leaves: LAI 2); beams
  // from y = −5 along +y at 1 m (inside the 0.8 … 1.4 m band), within 0.4 m of the axis: of 40,
  // 10 stop on the tree and 30 pass (gap fraction 0.75). Not counted: one stopped by another tree
  // before this crown, one at 1.6 m (above the band), one 0.6 m off the axis (outside the core).
  core::TrueCanopy tree;
  tree.id = core::MakeId(core::IdClass::kLeaf, 1, 0);
  tree.tree = 1;
  tree.height_m = 2.0;
  tree.footprint_radius_m = 1.0;
  tree.footprint_area_m2 = std::numbers::pi;
  tree.leaf_area_m2 = 2.0 * std::numbers::pi;
  LadarRealismMeter meter({tree});
  const auto beam = [&](double x, double z, std::uint32_t id, double range) {
    core::CleanBeam b;
    b.origin = {x, -5.0, z};
    b.direction = Eigen::Vector3d::UnitY();
    b.id = id;
    b.range_m = range;
    meter.Add(b);
  };
  const std::uint32_t leaf = core::MakeId(core::IdClass::kLeaf, 1, 7), other = core::MakeId(core::IdClass::kLeaf, 2, 3);
  for (int k = 0; k < 40; ++k) beam(-0.4 + 0.02 * k, 1.0, k % 4 == 0 ? leaf : 0u, k % 4 == 0 ? 4.5 : 81.0);
  beam(0.0, 1.0, other, 1.0);
  beam(0.0, 1.6, 0u, 81.0);
  beam(0.6, 1.0, 0u, 81.0);
  const LadarRealism r = meter.Result();
  EXPECT_EQ(r.beams, 43);
  EXPECT_EQ(r.trees, 1);
  EXPECT_EQ(r.trees_crossed, 1);
  EXPECT_DOUBLE_EQ(*r.gap_fraction_median, 0.75);
  EXPECT_EQ(r.trees_scanned, 1);
  EXPECT_DOUBLE_EQ(*r.lai_true_median, 2.0);
  ASSERT_TRUE(r.lai_median);
  EXPECT_GT(*r.lai_median, 0.0);
  // Fewer than kMinCoreBeams through a core: no gap fraction, and none for a meter of no trees.
  // One beam that only cuts the box's corner (0.07 m of path, under a voxel's size) and ends on a
  // leaf there sees no voxel: the tree is not scanned, its LAI not measured (not 0).
  LadarRealismMeter few({tree});
  core::CleanBeam grazing;
  grazing.origin = {0.8, -1.1, 1.0};
  grazing.direction = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  grazing.range_m = 0.15 * std::sqrt(2.0);  // at (0.95, −0.95): inside the box
  grazing.id = leaf;
  few.Add(grazing);
  EXPECT_FALSE(few.Result().gap_fraction_median);
  EXPECT_EQ(few.Result().trees_scanned, 0);
  EXPECT_FALSE(few.Result().lai_median);
  EXPECT_FALSE(LadarRealismMeter({}).Result().lai_median);
}

}  // namespace
}  // namespace grove::eval
