// Both ray casters against analytic geometry, the leaf alpha test, and each other on a grove.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "scenes/grove.h"
#include "sensors/embree_caster.h"
#include "sensors/plucker_caster.h"

namespace grove::sensors {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

scenes::Mesh Quad(const Vector3d& center, const Vector3d& u, const Vector3d& v, std::uint32_t id) {
  scenes::Mesh m;
  for (const Vector3d& p : std::initializer_list<Vector3d>{center - u - v, center + u - v, center + u + v, center - u + v}) {
    m.positions.push_back(p.cast<float>());
  }
  m.uvs = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
  m.ids.assign(4, id);
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.ComputeNormals();
  return m;
}

// An axis-aligned box [lo, hi], 12 triangles facing out.
scenes::Mesh Box(const Vector3d& lo, const Vector3d& hi, std::uint32_t id) {
  scenes::Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.emplace_back(static_cast<float>(i & 1 ? hi.x() : lo.x()), static_cast<float>(i & 2 ? hi.y() : lo.y()),
                             static_cast<float>(i & 4 ? hi.z() : lo.z()));
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.ids.assign(8, id);
  m.ComputeNormals();
  return m;
}

void TraceBoth(const RayGeometry& g, const std::vector<Ray>& rays, std::vector<RayHit>* embree, std::vector<RayHit>* plucker) {
  const EmbreeCaster e(g);
  const PluckerCaster p(g);
  embree->resize(rays.size());
  plucker->resize(rays.size());
  e.Trace(rays, *embree);
  p.Trace(rays, *plucker);
}

TEST(RayTest, PlaneSphereAndBoxGiveExactRanges) {
  const scenes::Mesh wall = Quad(Vector3d(0, 5, 1), Vector3d(4, 0, 0), Vector3d(0, 0, 3), 11);
  const scenes::Mesh box = Box(Vector3d(-3.2, -1.5, 0.25), Vector3d(-2.2, -0.5, 1.25), 22);
  RayGeometry g;
  g.surfaces = {{&wall, nullptr}, {&box, nullptr}};
  g.spheres = {{Vector3d(2.5, -2.0, 1.0), 0.5, 33}};
  core::Rng rng(4);
  std::vector<Ray> rays;
  std::vector<double> expected;
  std::vector<std::uint32_t> ids;
  const Vector3d o(0.1, 0.2, 0.9);
  for (int i = 0; i < 300; ++i) {
    const int kind = i % 3;
    Vector3d target;
    if (kind == 0) target = Vector3d(rng.Uniform(-3, 3), 5.0, rng.Uniform(-1.5, 3.5));       // wall at y = 5
    if (kind == 1) target = Vector3d(-2.2, rng.Uniform(-1.4, -0.6), rng.Uniform(0.3, 1.2));  // box face x = −2.2
    if (kind == 2) {                                                                         // the sphere
      const Vector3d c(2.5, -2.0, 1.0);
      target = c + 0.3 * Vector3d(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    }
    const Vector3d d = (target - o).normalized();
    rays.push_back({o, d, 81.0});
    if (kind == 0) expected.push_back((5.0 - o.y()) / d.y());
    if (kind == 1) expected.push_back((-2.2 - o.x()) / d.x());
    if (kind == 2) {  // analytic ray–sphere
      const Vector3d oc = o - Vector3d(2.5, -2.0, 1.0);
      const double b = oc.dot(d), c = oc.squaredNorm() - 0.25;
      expected.push_back(-b - std::sqrt(b * b - c));
    }
    ids.push_back(kind == 0 ? 11 : kind == 1 ? 22 : 33);
  }
  std::vector<RayHit> e, p;
  TraceBoth(g, rays, &e, &p);
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(e[i].id, ids[i]) << i;
    ASSERT_EQ(p[i].id, ids[i]) << i;
    EXPECT_NEAR(e[i].range_m, expected[i], 1e-5) << i;
    EXPECT_NEAR(p[i].range_m, expected[i], 1e-5) << i;
    EXPECT_LT(e[i].normal.dot(rays[i].direction), 0.0);
  }
  // Nothing within range: no hit.
  std::vector<Ray> away = {{o, Vector3d(0, 0, 1), 81.0}, {o, Vector3d(0, 1, 0), 4.0}};
  TraceBoth(g, away, &e, &p);
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(e[i].hit());
    EXPECT_FALSE(p[i].hit());
  }
}

TEST(RayTest, BeamsPassThroughTheTransparentPartOfALeaf) {
  scenes::GroveOptions o;
  o.trees_per_row = 1;
  o.leaves.area_density_m2_per_m3 = 0.1;
  const scenes::Grove grove = scenes::BuildGrove(o, 1);
  // One leaf quad facing −y at y = 1, its tile's texture v range the first atlas variant.
  scenes::Mesh leaf = Quad(Vector3d(0, 1, 0), Vector3d(0.5, 0, 0), Vector3d(0, 0, 0.25), 44);
  leaf.uvs = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 0.25f}, {0.0f, 0.25f}};
  RayGeometry g;
  g.surfaces = {{&leaf, &grove.leaf_atlas}};
  const Vector3d eye(0, 0, 0);
  // Through the blade's middle (opaque) and near a corner of the quad (transparent).
  const std::vector<Ray> rays = {{eye, Vector3d(0, 1, 0), 10.0},
                                 {eye, (Vector3d(0.47, 1, 0.23) - eye).normalized(), 10.0},
                                 {eye, (Vector3d(-0.47, 1, -0.23) - eye).normalized(), 10.0}};
  std::vector<RayHit> e, p;
  TraceBoth(g, rays, &e, &p);
  EXPECT_EQ(e[0].id, 44u);
  EXPECT_NEAR(e[0].range_m, 1.0, 1e-6);
  EXPECT_EQ(p[0].id, 44u);
  for (int i = 1; i < 3; ++i) {
    EXPECT_FALSE(e[i].hit()) << i;
    EXPECT_FALSE(p[i].hit()) << i;
  }
}

TEST(RayTest, EmbreeAndThePluckerReferenceAgreeOnEveryBeamOfASmallGrove) {
  scenes::GroveOptions o;
  o.trees_per_row = 2;
  o.leaves.area_density_m2_per_m3 = 0.4;
  o.fruit.per_tree = 20;
  const scenes::Grove grove = scenes::BuildGrove(o, 5);
  const RayGeometry g = RayGeometry::FromGrove(grove);
  const EmbreeCaster embree(g);
  const PluckerCaster plucker(g);
  int compared = 0, hits = 0;
  for (int scan = 0; scan < 12; ++scan) {
    // A 2D scan of the lateral–vertical plane from the alley at y = −2, moving along x.
    const Vector3d origin(-1.0 + 0.5 * scan, -2.0, 0.8);
    std::vector<Ray> rays;
    for (int b = 0; b < 180; ++b) {
      const double a = -M_PI / 2 + b * M_PI / 179.0;  // from straight down, through the trees, to up
      rays.push_back({origin, Vector3d(0, std::cos(a), std::sin(a)), 81.0});
    }
    std::vector<RayHit> e(rays.size()), p(rays.size());
    embree.Trace(rays, e);
    plucker.Trace(rays, p, Vector3d::UnitX());
    for (size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(e[i].id, p[i].id) << "scan " << scan << " beam " << i;
      if (e[i].hit()) {
        ASSERT_NEAR(e[i].range_m, p[i].range_m, 1e-6) << "scan " << scan << " beam " << i;
        ++hits;
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12 * 180);
  EXPECT_GT(hits, 500);
}

}  // namespace
}  // namespace grove::sensors
