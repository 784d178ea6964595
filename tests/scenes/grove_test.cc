#include "scenes/grove.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "core/error.h"
#include "core/hull.h"
#include "scenes/gltf_export.h"
#include "scenes/textures.h"
#include "scenes/truth_writer.h"

namespace grove::scenes {
namespace {

GroveOptions SmallGrove() {
  GroveOptions o;
  o.rows = 2;
  o.trees_per_row = 2;
  o.leaves.area_density_m2_per_m3 = 1.0;
  o.fruit.per_tree = 20;
  return o;
}

TEST(GroveTest, SameSeedGivesByteIdenticalFilesAndAnotherSeedDoesNot) {
  const Grove a = BuildGrove(SmallGrove(), 7), b = BuildGrove(SmallGrove(), 7), c = BuildGrove(SmallGrove(), 8);
  EXPECT_EQ(ExportGlb(a), ExportGlb(b));
  EXPECT_EQ(core::CanopiesCsv(CanopyTable(a)), core::CanopiesCsv(CanopyTable(b)));
  EXPECT_EQ(core::FruitsCsv(a.fruits), core::FruitsCsv(b.fruits));
  EXPECT_NE(ExportGlb(a), ExportGlb(c));
  EXPECT_NE(core::CanopiesCsv(CanopyTable(a)), core::CanopiesCsv(CanopyTable(c)));
  EXPECT_NE(core::FruitsCsv(a.fruits), core::FruitsCsv(c.fruits));
}

TEST(GroveTest, LayoutAndTreeNumbersFollowTheGrid) {
  const Grove g = BuildGrove(SmallGrove(), 3);
  ASSERT_EQ(g.trees.size(), 4u);
  for (const TreeTruth& t : g.trees) {
    EXPECT_EQ(t.tree, 1 + t.row * 2 + t.index);
    EXPECT_DOUBLE_EQ(t.base.x(), t.index * 4.0);
    EXPECT_DOUBLE_EQ(t.base.y(), t.row * 4.0);
    EXPECT_GE(t.height_m, 1.5 - 1e-6);
    EXPECT_LE(t.height_m, 3.0 + 1e-6);
    EXPECT_GE(t.hull_volume_m3, t.volume_m3 * (1.0 - 1e-5));  // a hull holds its envelope
  }
}

TEST(GroveTest, A_TreeDoesNotChangeWhenItsNeighboursAreRemoved) {
  GroveOptions full = SmallGrove();
  const Grove with_all = BuildGrove(full, 11);
  full.missing_fraction = 1.0;
  EXPECT_TRUE(BuildGrove(full, 11).trees.empty());
  GroveOptions bigger = SmallGrove();
  bigger.rows = 3;  // adds trees 5 and 6 after the first four
  const Grove more = BuildGrove(bigger, 11);
  for (size_t i = 0; i < with_all.trees.size(); ++i) {
    EXPECT_EQ(with_all.trees[i].volume_m3, more.trees[i].volume_m3);
    EXPECT_EQ(with_all.trees[i].leaves, more.trees[i].leaves);
  }
}

TEST(GroveTest, IdsFollowTheSchemeAndFruitTruthMatchesTheMeshes) {
  const Grove g = BuildGrove(SmallGrove(), 5);
  std::map<std::uint32_t, const FruitTruth*> fruits;
  for (const FruitTruth& f : g.fruits) fruits[f.id] = &f;
  EXPECT_EQ(fruits.size(), g.fruits.size());  // unique ids
  for (const Part& part : g.parts) {
    ASSERT_EQ(part.mesh.ids.size(), part.mesh.VertexCount()) << part.name;
    for (size_t i = 0; i < part.mesh.ids.size(); ++i) {
      const std::uint32_t id = part.mesh.ids[i];
      ASSERT_EQ(core::ClassOfId(id), part.id_class) << part.name;
      ASSERT_EQ(core::TreeOfId(id), static_cast<std::uint32_t>(part.tree)) << part.name;
      if (part.id_class == core::IdClass::kFruit) {
        const FruitTruth* f = fruits.at(id);
        const double d = (part.mesh.positions[i].cast<double>() - f->center).norm();
        ASSERT_NEAR(d, f->radius_m, 1e-5);
        EXPECT_EQ(part.material == Material::kRipeFruit, f->ripe);
      }
    }
  }
  for (const FruitTruth& a : g.fruits) {
    for (const FruitTruth& b : g.fruits) {
      if (a.id < b.id) {
        EXPECT_GE((a.center - b.center).norm(), a.radius_m + b.radius_m);
      }
    }
  }
}

TEST(GroveTest, LeafCountFollowsTheAreaDensity) {
  GroveOptions o = SmallGrove();
  o.rows = o.trees_per_row = 1;
  const Grove one = BuildGrove(o, 2);
  o.leaves.area_density_m2_per_m3 = 3.0;
  const Grove three = BuildGrove(o, 2);
  EXPECT_NEAR(three.trees[0].leaves, 3.0 * one.trees[0].leaves, 2.0);
  std::set<std::uint32_t> instances;
  for (const Part& p : three.parts) {
    if (p.id_class != core::IdClass::kLeaf) continue;
    EXPECT_EQ(p.mesh.VertexCount(), 4u * three.trees[0].leaves);
    for (std::uint32_t id : p.mesh.ids) instances.insert(core::InstanceOfId(id));
  }
  EXPECT_EQ(instances.size(), static_cast<size_t>(three.trees[0].leaves));
  EXPECT_EQ(*instances.begin(), 1u);
}

// Depth of p under a star-shaped crown's surface along its ray from the centre (m; < 0 outside).
double DepthUnder(const GaussianCrown& crown, const Eigen::Vector3d& p) {
  const Eigen::Vector3d u = (p - crown.center()).cwiseQuotient(crown.semi_axes()).normalized();
  return (crown.SurfacePoint(u) - crown.center()).norm() - (p - crown.center()).norm();
}

TEST(GroveTest, LeavesAndFruitGrowInTheShellUnderTheEnvelope) {
  GroveOptions o = SmallGrove();
  o.rows = 1;
  o.canopy.structure = CrownStructure::kShell;
  const Grove g = BuildGrove(o, 12);
  for (const TreeTruth& t : g.trees) {
    const auto& crown = dynamic_cast<const GaussianCrown&>(*t.crown);
    for (const Part& p : g.parts) {
      if (p.tree != t.tree || p.id_class != core::IdClass::kLeaf) continue;
      double deepest = 0.0;
      for (size_t v = 0; v < p.mesh.VertexCount(); v += 4) {
        const Eigen::Vector3d center = 0.5 * (p.mesh.positions[v].cast<double>() + p.mesh.positions[v + 2].cast<double>());
        const double depth = DepthUnder(crown, center);
        ASSERT_GT(depth, -0.02) << "leaf outside the envelope";  // mesh vs exact surface
        deepest = std::max(deepest, depth);
      }
      EXPECT_LT(deepest, 2.0 * o.leaves.shell_depth_m);
      EXPECT_GT(deepest, 0.5 * o.leaves.shell_depth_m);
    }
    for (const FruitTruth& f : g.fruits) {
      if (f.tree == t.tree) {
        EXPECT_GT(DepthUnder(crown, f.center), 0.5 * f.radius_m);
      }
    }
  }
}

// The segments of a tree's branch tubes (scenes/plant_parts.h's AppendTube: a ring at each end,
// their vertices alternating), by id.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> TubeAxes(const Mesh& wood) {
  std::map<std::uint32_t, std::pair<Eigen::Vector3d, Eigen::Vector3d>> sums;
  std::map<std::uint32_t, int> rings;
  for (size_t v = 0; v + 1 < wood.VertexCount(); v += 2) {
    auto& [from, to] = sums.try_emplace(wood.ids[v], Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).first->second;
    from += wood.positions[v].cast<double>();
    to += wood.positions[v + 1].cast<double>();
    ++rings[wood.ids[v]];
  }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> axes;
  for (const auto& [id, ends] : sums) axes.emplace_back(ends.first / rings[id], ends.second / rings[id]);
  return axes;
}

double DistanceToSegment(const Eigen::Vector3d& p, const std::pair<Eigen::Vector3d, Eigen::Vector3d>& s) {
  const Eigen::Vector3d d = s.second - s.first;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - s.first).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (s.first + t * d - p).norm();
}

// The shoots structure: every leaf's blade starts a petiole's length from a branch, every fruit
// hangs a peduncle's length below one, the branches are their own id class, and the leaves make
// the shell's leaf area (the same density, placed otherwise).
TEST(GroveTest, OnShootsEveryLeafAndFruitIsAttachedToTheSkeleton) {
  GroveOptions o = SmallGrove();
  o.rows = o.trees_per_row = 1;
  o.canopy.structure = CrownStructure::kShoots;
  o.fruit.per_tree = 60;
  const Grove g = BuildGrove(o, 9);
  ASSERT_EQ(g.trees.size(), 1u);
  const Mesh* wood = nullptr;
  const Mesh* leaves = nullptr;
  for (const Part& p : g.parts) {
    if (p.id_class == core::IdClass::kBranch) wood = &p.mesh;
    if (p.id_class == core::IdClass::kLeaf) leaves = &p.mesh;
  }
  ASSERT_TRUE(wood && leaves);
  for (const std::uint32_t id : wood->ids) {
    ASSERT_EQ(core::ClassOfId(id), core::IdClass::kBranch);
    ASSERT_EQ(core::TreeOfId(id), 1u);
  }
  const auto axes = TubeAxes(*wood);
  const auto nearest = [&](const Eigen::Vector3d& p) {
    double best = 1e9;
    for (const auto& a : axes) best = std::min(best, DistanceToSegment(p, a));
    return best;
  };
  // A leaf quad's corners 0 → 1 run along its length: the blade's base is the middle of its 0–3 edge.
  double area = 0.0, farthest = 0.0;
  for (size_t v = 0; v < leaves->VertexCount(); v += 4) {
    const Eigen::Vector3d base = 0.5 * (leaves->positions[v].cast<double>() + leaves->positions[v + 3].cast<double>());
    farthest = std::max(farthest, nearest(base));
    const double length = (leaves->positions[v + 1] - leaves->positions[v]).cast<double>().norm();
    EXPECT_GE(length, o.shoots.leaf_length_m.min - 1e-6);
    EXPECT_LE(length, o.shoots.leaf_length_m.max + 1e-6);
    area += 0.5 * length * length;
  }
  EXPECT_LE(farthest, o.shoots.petiole_length_m + 1e-4);
  EXPECT_EQ(static_cast<int>(leaves->VertexCount() / 4), g.trees[0].leaves);
  EXPECT_NEAR(g.trees[0].leaf_area_m2 / area, MakeLeafAtlas(9).blade_fraction, 1e-6);
  GroveOptions shell = o;
  shell.canopy.structure = CrownStructure::kShell;
  EXPECT_NEAR(g.trees[0].leaf_area_m2, BuildGrove(shell, 9).trees[0].leaf_area_m2, 0.02 * g.trees[0].leaf_area_m2);
  ASSERT_EQ(g.fruits.size(), 60u);
  // Each fruit's top ends a peduncle, a tube of the stated length whose other end is on a shoot.
  for (const FruitTruth& f : g.fruits) {
    const Eigen::Vector3d top = f.center + f.radius_m * Eigen::Vector3d::UnitZ();
    const auto peduncle = std::find_if(axes.begin(), axes.end(), [&](const auto& a) { return (a.second - top).norm() < 1e-4; });
    ASSERT_NE(peduncle, axes.end()) << f.id;
    EXPECT_NEAR((peduncle->first - peduncle->second).norm(), o.shoots.peduncle_length_m, 1e-4);
    double on = 1e9;
    for (const auto& a : axes) {
      if (&a != &*peduncle) on = std::min(on, DistanceToSegment(peduncle->first, a));
    }
    EXPECT_LT(on, 1e-4) << f.id;
  }
}

// The canopy's truth is its foliage's outline: on shoots, the convex hull of a tree's leaves is
// its envelope's within 5 % (tips start shoots.tip_depth_min_m under it: 0.97–1.00 measured), and
// its top leaf within 5 cm of the crown's top (0.3–2.5 cm); with the tips a leaf's full reach
// (0.165 m) under it, the outline shrinks well inside (0.78, 0.83), the reason for the default.
TEST(GroveTest, OnShootsTheLeavesOutlineIsTheEnvelope) {
  GroveOptions o;
  o.trees_per_row = 2;
  o.fruit.per_tree = 0;
  // Per tree: the leaves' hull over the envelope's, and the top leaf's height under the crown's top.
  const auto outline = [](const Grove& g) {
    std::vector<std::pair<double, double>> trees;
    for (const TreeTruth& t : g.trees) {
      std::vector<Eigen::Vector3d> points;
      double top = 0.0;
      for (const Part& p : g.parts) {
        if (p.tree != t.tree || p.id_class != core::IdClass::kLeaf) continue;
        for (const Eigen::Vector3f& v : p.mesh.positions)
          points.push_back(v.cast<double>()), top = std::max(top, points.back().z());
      }
      trees.emplace_back(core::ConvexHullVolume(points).value() / t.hull_volume_m3, t.crown->TopZ() - top);
    }
    return trees;
  };
  for (const std::uint64_t seed : {3u, 4u}) {
    for (const auto& [ratio, under_top] : outline(BuildGrove(o, seed))) {
      EXPECT_NEAR(ratio, 1.0, 0.05) << seed;
      EXPECT_NEAR(under_top, 0.0, 0.05) << seed;
    }
  }
  o.shoots.tip_depth_min_m = 0.165;  // the petiole and the longest blade
  for (const auto& [ratio, under_top] : outline(BuildGrove(o, 3))) EXPECT_LT(ratio, 0.9);
}

TEST(GroveTest, TooManyLeavesForTheIdSchemeIsAnInputErrorWithItsKey) {
  GroveOptions o = SmallGrove();
  o.leaves.area_density_m2_per_m3 = 20.0;
  o.leaves.shell_depth_m = 2.0;
  o.leaves.leaf_length_m = 0.01;
  try {
    BuildGrove(o, 1);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grove.leaves.area_density_m2_per_m3: tree 1 would need"), std::string::npos)
        << e.what();
  }
}

// Shoots: a tree whose branches and peduncles may not fit the id scheme is refused at its layout —
// by `grove validate` (CheckGroveLayout) before any geometry, and by the build alike.
TEST(GroveTest, TooManyBranchesForTheIdSchemeIsAnInputErrorWithItsKey) {
  GroveOptions o = SmallGrove();
  o.canopy.structure = CrownStructure::kShoots;
  o.shoots.leaves_per_shoot = 1;
  o.leaves.area_density_m2_per_m3 = 12.0;
  for (const auto& call :
       {std::function<void()>([&] { CheckGroveLayout(o, 1); }), std::function<void()>([&] { BuildGrove(o, 1); })}) {
    try {
      call();
      FAIL();
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("grove.shoots.leaves_per_shoot: tree 1 may need up to"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("more than the id scheme's 65535 per tree"), std::string::npos) << e.what();
    }
  }
  o.shoots.leaves_per_shoot = 8;  // the default: fits
  EXPECT_NO_THROW(CheckGroveLayout(o, 1));
}

TEST(GroveTest, EnvelopeAndHeightFieldModelsBuild) {
  GroveOptions o = SmallGrove();
  o.canopy.render_envelope = true;
  o.canopy.model = CanopyModel::kHeightField;
  const Grove g = BuildGrove(o, 4);
  int envelopes = 0;
  for (const Part& p : g.parts) {
    if (p.material != Material::kEnvelope) continue;
    ++envelopes;
    EXPECT_NEAR(p.mesh.EnclosedVolume() / g.trees[envelopes - 1].volume_m3, 1.0, 0.02);
  }
  EXPECT_EQ(envelopes, 4);
}

}  // namespace
}  // namespace grove::scenes

namespace grove::scenes {
namespace {

TEST(OccluderTest, A_BranchSwingsAboutItsFixedPivotByItsAmplitude) {
  OccluderTruth o;
  o.pivot = {1.0, 2.0, 2.5};
  o.length_m = 0.8;
  o.amplitude_rad[0] = 0.3;
  o.amplitude_rad[1] = 0.1;
  o.period_s[0] = 2.0;
  o.period_s[1] = 3.0;
  const Eigen::Vector3d tip = o.pivot - Eigen::Vector3d(0, 0, o.length_m);
  for (double t : {0.0, 0.37, 1.2, 5.0}) {
    EXPECT_LT((OccluderPose(o, t) * o.pivot - o.pivot).norm(), 1e-12) << t;
    EXPECT_NEAR((OccluderPose(o, t) * tip - o.pivot).norm(), o.length_m, 1e-12) << t;
  }
  // At a quarter of the period, phase 0: the full swing about y (the tip moves along −x)…
  o.amplitude_rad[1] = 0.0;
  const Eigen::Vector3d quarter = OccluderPose(o, 0.5) * tip;
  EXPECT_NEAR(quarter.x(), 1.0 - 0.8 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(quarter.y(), 2.0, 1e-12);
  EXPECT_NEAR(quarter.z(), 2.5 - 0.8 * std::cos(0.3), 1e-12);
  // … and back at rest after half of it.
  EXPECT_LT((OccluderPose(o, 1.0) * tip - tip).norm(), 1e-12);
}

TEST(OccluderTest, BranchesLineBothSidesOfEachRowWithTheirOwnIds) {
  GroveOptions o = SmallGrove();
  o.occluders.spacing_m = 1.5;
  o.occluders.leaves = 10;
  const Grove g = BuildGrove(o, 4);
  ASSERT_FALSE(g.occluders.empty());
  EXPECT_EQ(g.occluders.size() % 4, 0u);  // 2 rows × 2 sides, the same count each
  std::map<int, int> parts;
  for (const Part& p : g.parts) {
    if (p.occluder == 0) continue;
    EXPECT_EQ(p.id_class, core::IdClass::kOccluder);
    ++parts[p.occluder];
    for (std::uint32_t id : p.mesh.ids) {
      EXPECT_EQ(core::ClassOfId(id), core::IdClass::kOccluder);
      EXPECT_EQ(core::TreeOfId(id), static_cast<std::uint32_t>(p.occluder));
      EXPECT_LE(core::InstanceOfId(id), 10u);
    }
  }
  for (const OccluderTruth& t : g.occluders) {
    EXPECT_EQ(parts[t.number], 2) << t.number;  // its stick and its leaves
    const double offset = std::fmod(std::abs(t.pivot.y()), o.row_spacing_m);
    EXPECT_TRUE(std::abs(offset - 2.2) < 1e-9 || std::abs(offset - (o.row_spacing_m - 2.2)) < 1e-9) << t.pivot.y();
    EXPECT_EQ(t.pivot.z(), 2.0);
  }
  // Adding occluders leaves the trees as they were.
  const Grove plain = BuildGrove(SmallGrove(), 4);
  EXPECT_EQ(core::CanopiesCsv(CanopyTable(plain)), core::CanopiesCsv(CanopyTable(g)));
  EXPECT_EQ(core::FruitsCsv(plain.fruits), core::FruitsCsv(g.fruits));
}

TEST(OccluderTest, TooManyOccludersForTheIdSchemeIsAnInputErrorWithItsKey) {
  GroveOptions o = SmallGrove();
  o.trees_per_row = 2;
  o.rows = 30;  // 2 × 30 × ~80 branches
  o.leaves.area_density_m2_per_m3 = 0.0;
  o.fruit.per_tree = 0;
  o.occluders.spacing_m = 0.1;
  try {
    BuildGrove(o, 1);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grove.occluders.spacing_m: the grove would need"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grove::scenes
