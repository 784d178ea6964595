#include "scenes/grove.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>

#include "core/pose.h"
#include "core/error.h"
#include "core/rng.h"
#include "scenes/plant_parts.h"
#include "scenes/skeleton.h"
#include "scenes/textures.h"

namespace grove::scenes {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;
constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = core::kRadiansPerDegree;
constexpr int kFruitLevel = 2;    // fruit sphere subdivisions (320 triangles)
constexpr int kFruitTries = 100;  // placement attempts before a fruit is given up
// A shoot's leaves lean toward its tip: the petiole by this much of the shoot's direction added to
// a unit vector across it, the blade by this much added to the petiole's direction.
constexpr double kPetioleLean = 0.7, kBladeLean = 0.5;

// Samples points on a surface mesh uniformly by area.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const Mesh& mesh) : mesh_(mesh) {
    cumulative_.reserve(mesh.triangles.size());
    double total = 0.0;
    for (const auto& t : mesh.triangles) {
      const Vector3d a = mesh.positions[t[0]].cast<double>();
      const Vector3d n = (mesh.positions[t[1]].cast<double>() - a).cross(mesh.positions[t[2]].cast<double>() - a);
      total += 0.5 * n.norm();
      cumulative_.push_back(total);
      normals_.push_back(n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::UnitZ());
    }
  }
  double area() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

  // A point on the surface and the outward normal of its face.
  std::pair<Vector3d, Vector3d> Sample(core::Rng& rng) const {
    const double target = rng.Uniform() * area();
    const size_t face = std::min<size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), target) - cumulative_.begin(),
                                         cumulative_.size() - 1);
    const auto& t = mesh_.triangles[face];
    double u = rng.Uniform(), v = rng.Uniform();
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Vector3d a = mesh_.positions[t[0]].cast<double>();
    const Vector3d p = a + u * (mesh_.positions[t[1]].cast<double>() - a) + v * (mesh_.positions[t[2]].cast<double>() - a);
    return {p, normals_[face]};
  }

 private:
  const Mesh& mesh_;
  std::vector<double> cumulative_;
  std::vector<Vector3d> normals_;
};

// A leaf normal drawn from the configured leaf-angle distribution, facing `outward`'s side.
Vector3d LeafNormal(const LeafOptions& o, const Vector3d& outward, core::Rng& rng) {
  if (o.angle_distribution == LeafAngles::kOutward) {
    const double tilt = std::min(std::abs(rng.Normal()) * o.outward_tilt_sigma_deg * kDegToRad, 0.49 * kPi);
    const double spin = rng.Uniform(0.0, 2.0 * kPi);
    const Vector3d e1 = outward.unitOrthogonal(), e2 = outward.cross(e1);
    return (std::cos(tilt) * outward + std::sin(tilt) * (std::cos(spin) * e1 + std::sin(spin) * e2)).normalized();
  }
  // Inclination θ of the normal from the zenith, density g(θ) on [0, π/2] (de Wit's forms).
  const auto density = [&](double theta) {
    if (o.angle_distribution == LeafAngles::kSpherical) return std::sin(theta);
    if (o.angle_distribution == LeafAngles::kPlanophile) return (1.0 + std::cos(2.0 * theta)) / 2.0;
    return (1.0 - std::cos(2.0 * theta)) / 2.0;  // erectophile
  };
  double theta = 0.0;
  do {
    theta = rng.Uniform(0.0, kPi / 2.0);
  } while (rng.Uniform() > density(theta));
  const double azimuth = rng.Uniform(0.0, 2.0 * kPi);
  Vector3d n(std::sin(theta) * std::cos(azimuth), std::sin(theta) * std::sin(azimuth), std::cos(theta));
  return n.dot(outward) < 0.0 ? Vector3d(-n) : n;
}

std::shared_ptr<const Crown> MakeCrown(const CanopyOptions& o, const Vector2d& xy, double radius, double skirt, double height,
                                       core::Rng& rng) {
  const int bumps = rng.UniformInt(o.bumps.min, o.bumps.max);
  if (o.model == CanopyModel::kHeightField) {
    std::vector<HeightFieldCrown::Bump> list(bumps);
    for (auto& b : list) {
      const double r = 0.8 * radius * std::sqrt(rng.Uniform()), phi = rng.Uniform(0.0, 2.0 * kPi);
      b.offset = {r * std::cos(phi), r * std::sin(phi)};
      b.amplitude = o.bump_amplitude.Lerp(rng.Uniform());
      b.width_m = radius * o.bump_width_deg.Lerp(rng.Uniform()) * kDegToRad;
    }
    return std::make_shared<HeightFieldCrown>(xy, radius, skirt, height, std::move(list));
  }
  std::vector<GaussianCrown::Bump> list(bumps);
  for (auto& b : list) {
    b.direction = RandomUnitVector(rng);
    b.amplitude = o.bump_amplitude.Lerp(rng.Uniform());
    b.width_rad = o.bump_width_deg.Lerp(rng.Uniform()) * kDegToRad;
  }
  return std::make_shared<GaussianCrown>(xy, radius, skirt, height, std::move(list));
}

std::string TreeName(int tree) {
  char name[32];
  std::snprintf(name, sizeof(name), "tree_%04d", tree);
  return name;
}

// One tree's layout, from its own random stream: where it stands, its crown, trunk and foliage
// surface, and the leaves the density asks for (its truth's measures are BuildGrove's to take);
// nullopt for an empty slot. InputError when the
// leaves would overflow the id scheme (BuildGrove and CheckGroveLayout alike).
struct TreeLayout {
  TreeTruth truth;
  double skirt = 0.0, trunk_radius = 0.0, radius = 0.0;  // the crown's radius before bumps
  Mesh foliage;
  double leaf_count = 0.0;
};

// The shoots a tree of `leaf_count` leaves grows (scenes/skeleton.h), one every leaves_per_shoot.
int ShootCount(const ShootOptions& s, double leaf_count) {
  const int leaves = static_cast<int>(std::lround(leaf_count));
  return std::max(1, (leaves + s.leaves_per_shoot - 1) / s.leaves_per_shoot);
}

std::optional<TreeLayout> LayOutTree(const GroveOptions& o, std::uint64_t seed, int row, int index, double leaf_area) {
  const int tree = 1 + row * o.trees_per_row + index;
  core::Rng rng = core::Rng::Stream(seed, "scenes.tree", static_cast<std::uint64_t>(tree));
  if (rng.Bernoulli(o.missing_fraction)) return std::nullopt;
  TreeLayout l;
  TreeTruth& truth = l.truth;
  truth.tree = tree;
  truth.row = row;
  truth.index = index;
  truth.replant = rng.Bernoulli(o.replant_fraction);
  const double scale = truth.replant ? o.replant_scale : 1.0;
  truth.base = {index * o.tree_spacing_m + o.position_jitter_m * rng.Normal(),
                row * o.row_spacing_m + o.position_jitter_m * rng.Normal(), 0.0};
  const double height = scale * o.canopy.height_m.Lerp(rng.Uniform());
  l.skirt = scale * o.canopy.skirt_height_m.Lerp(rng.Uniform());
  l.radius = scale * o.canopy.radius_m.Lerp(rng.Uniform());
  l.trunk_radius = scale * o.trunk.radius_m.Lerp(rng.Uniform());
  truth.crown = MakeCrown(o.canopy, truth.base.head<2>(), l.radius, l.skirt, height, rng);
  truth.canopy_id = core::MakeId(core::IdClass::kLeaf, tree, 0);
  l.foliage = truth.crown->FoliageSurface(o.canopy.mesh_level);
  l.leaf_count = o.leaves.area_density_m2_per_m3 * SurfaceSampler(l.foliage).area() * o.leaves.shell_depth_m / leaf_area;
  if (l.leaf_count > core::kMaxInstance) {
    throw core::InputError(
        core::Problem{"", 0, 0, "grove.leaves.area_density_m2_per_m3",
                      "tree " + std::to_string(tree) + " would need " + std::to_string(std::lround(l.leaf_count)) +
                          " leaves, more than the id scheme's 65535 per tree; lower the density or the "
                          "shell depth, or raise " +
                          (o.canopy.structure == CrownStructure::kShoots ? "shoots.leaf_length_m" : "leaf_length_m")});
  }
  if (o.canopy.structure == CrownStructure::kShoots) {
    // At most four branches a shoot (its shoot, the twig to it, the branch into its group, and one
    // a split of the groups: scenes/skeleton.h) and a peduncle a fruit, each its own id.
    const double branches = 4.0 * ShootCount(o.shoots, l.leaf_count) + o.fruit.per_tree;
    if (branches > core::kMaxInstance) {
      throw core::InputError(core::Problem{"", 0, 0, "grove.shoots.leaves_per_shoot",
                                           "tree " + std::to_string(tree) + " may need up to " +
                                               std::to_string(std::lround(branches)) +
                                               " branches and peduncles, more than the id scheme's 65535 per tree; raise "
                                               "leaves_per_shoot or lower the leaf density"});
    }
  }
  return l;
}

// A leaf's mean one-sided area: a tile twice as long as wide, the blade its atlas share of it;
// for shoots, over lengths uniform in shoots.leaf_length_m (the mean of L² is (a² + ab + b²)/3).
double LeafArea(const GroveOptions& o, const LeafAtlas& atlas) {
  if (o.canopy.structure == CrownStructure::kShoots) {
    const double a = o.shoots.leaf_length_m.min, b = o.shoots.leaf_length_m.max;
    return (a * a + a * b + b * b) / 3.0 * 0.5 * atlas.blade_fraction;
  }
  return o.leaves.leaf_length_m * 0.5 * o.leaves.leaf_length_m * atlas.blade_fraction;
}

// A tube's faces for its radius: a scaffold round, a twig a prism.
int TubeSides(double radius_m) {
  return radius_m >= 0.03 ? 8 : radius_m >= 0.01 ? 6 : radius_m >= 0.005 ? 4 : 3;
}

// A tree's fruit, each placed at the first of kFruitTries centres `candidate(radius)` proposes that
// overlaps no fruit placed before and stays above the ground; `placed_one` hears each placed.
// Returns the fruit given up.
int PlaceFruit(const FruitOptions& o, int tree, const Mesh& fruit_sphere, core::Rng& rng,
               const std::function<Vector3d(double)>& candidate, const std::function<void(const FruitTruth&)>& placed_one,
               std::vector<FruitTruth>* placed, Part* ripe, Part* unripe) {
  int failures = 0;
  for (int k = 0; k < o.per_tree; ++k) {
    const double r = o.radius_m.Lerp(rng.Uniform());
    const bool is_ripe = rng.Bernoulli(o.ripe_fraction);
    bool done = false;
    for (int attempt = 0; attempt < kFruitTries && !done; ++attempt) {
      const Vector3d c = candidate(r);
      const bool free = std::none_of(placed->begin(), placed->end(),
                                     [&](const FruitTruth& f) { return (f.center - c).norm() < f.radius_m + r; });
      if (!free || c.z() - r < 0.0) continue;
      FruitTruth f;
      f.id = core::MakeId(core::IdClass::kFruit, tree, static_cast<std::uint32_t>(placed->size() + 1));
      f.tree = tree;
      f.center = c;
      f.radius_m = r;
      f.ripe = is_ripe;
      placed->push_back(f);
      Mesh sphere = fruit_sphere;
      for (auto& p : sphere.positions) p = (c + r * p.cast<double>()).cast<float>();
      sphere.ids.assign(sphere.positions.size(), f.id);
      (is_ripe ? ripe : unripe)->mesh.Append(sphere);
      if (placed_one) placed_one(f);
      done = true;
    }
    failures += !done;
  }
  return failures;
}

// The `shoots` structure of one tree (scenes/skeleton.h): shoot tips under the envelope, a leaf's
// reach below it and thinning out e-fold per shoots.depth_efold_m deeper; the skeleton grown from the trunk's top to them;
// the leaves along each shoot on petioles, one every phyllotaxis_deg around it, their blades
// facing out and up; the fruit hanging on peduncles from shoots, more on the south half.
struct ShootParts {
  Part* wood;
  Part* leaves;
  Part* ripe;
  Part* unripe;
};
void GrowShoots(const GroveOptions& o, std::uint64_t seed, const TreeLayout& layout, const Vector3d& root, const LeafAtlas& atlas,
                const Mesh& fruit_sphere, TreeTruth* truth, const ShootParts& parts, std::vector<FruitTruth>* placed,
                int* fruit_failures) {
  const ShootOptions& s = o.shoots;
  const int tree = truth->tree;
  core::Rng rng = core::Rng::Stream(seed, "scenes.shoots", static_cast<std::uint64_t>(tree));
  const SurfaceSampler surface(layout.foliage);
  const int leaf_total = static_cast<int>(std::lround(layout.leaf_count));
  const int shoots = ShootCount(s, layout.leaf_count);
  // A tip shoots.tip_depth_min_m under the envelope at least, deeper by a truncated exponential.
  const double keep = 1.0 - std::exp(-s.depth_max_m / s.depth_efold_m);
  std::vector<Vector3d> tips;
  for (int k = 0; k < shoots; ++k) {
    const auto [on_surface, outward] = surface.Sample(rng);
    const double depth = s.tip_depth_min_m - s.depth_efold_m * std::log(1.0 - rng.Uniform() * keep);
    tips.push_back(on_surface - depth * outward);
  }
  // LayOutTree has checked that the branches and peduncles fit the id scheme.
  const Skeleton skeleton = GrowSkeleton(root, layout.trunk_radius, tips, {s.scaffolds, s.length_m, s.twig_radius_m});
  for (size_t i = 0; i < skeleton.branches.size(); ++i) {
    const Branch& b = skeleton.branches[i];
    AppendTube(b.from, b.to, b.radius_from_m, b.radius_to_m, TubeSides(b.radius_from_m),
               core::MakeId(core::IdClass::kBranch, tree, static_cast<std::uint32_t>(i + 1)), &parts.wood->mesh);
  }

  // Leaves: shoot j bears leaves [j·L/N, (j+1)·L/N) of the tree's L.
  const Vector3d up = Vector3d::UnitZ();
  double area = 0.0;
  int leaf = 0;
  for (int j = 0; j < shoots; ++j) {
    const Shoot& shoot = skeleton.shoots[static_cast<size_t>(j)];
    const Vector3d along = shoot.tip - shoot.base;
    const Vector3d u = along.norm() > 1e-9 ? Vector3d(along.normalized()) : up;
    const Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
    const int first = static_cast<int>(static_cast<long long>(j) * leaf_total / shoots);
    const int count = static_cast<int>(static_cast<long long>(j + 1) * leaf_total / shoots) - first;
    const double phase = rng.Uniform(0.0, 2.0 * kPi);
    for (int m = 0; m < count; ++m) {
      const Vector3d at = shoot.base + (m + 0.5) / count * along;
      const double phi = phase + m * s.phyllotaxis_deg * kDegToRad;
      const Vector3d petiole = (std::cos(phi) * e1 + std::sin(phi) * e2 + kPetioleLean * u).normalized();  // leaning to the tip
      const double length = s.leaf_length_m.Lerp(rng.Uniform());
      const Vector3d axis = (petiole + kBladeLean * u).normalized();
      const Vector3d centre = at + s.petiole_length_m * petiole + 0.5 * length * axis;
      Vector3d away = centre - truth->base;
      away.z() = 0.0;
      const Vector3d want = (away.norm() > 1e-9 ? Vector3d(away.normalized()) : up) + 0.5 * up + 0.3 * RandomUnitVector(rng);
      Vector3d normal = want - want.dot(axis) * axis;
      normal = normal.norm() > 1e-9 ? Vector3d(normal.normalized()) : axis.unitOrthogonal();
      const int variant = rng.UniformInt(0, kLeafVariants - 1);
      AppendLeafQuad(centre, normal, axis, length, variant,
                     core::MakeId(core::IdClass::kLeaf, tree, static_cast<std::uint32_t>(++leaf)), &parts.leaves->mesh);
      area += length * 0.5 * length * atlas.blade_fraction;
    }
  }
  truth->leaves = leaf;
  truth->leaf_area_m2 = area;

  // Fruit: a shoot drawn with weight 1 + b·(its southward reach), b such that fruit_south_share of
  // them hang on the south half; the fruit below a point of its outer 70 %, on a peduncle.
  const double b = (2.0 * s.fruit_south_share - 1.0) * kPi / 2.0;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const Shoot& shoot : skeleton.shoots) {
    Vector3d away = shoot.tip - truth->base;
    away.z() = 0.0;
    total += 1.0 + b * (away.norm() > 1e-9 ? -away.normalized().y() : 0.0);
    cumulative.push_back(total);
  }
  core::Rng fruit_rng = core::Rng::Stream(seed, "scenes.shoot_fruit", static_cast<std::uint64_t>(tree));
  *fruit_failures += PlaceFruit(
      o.fruit, tree, fruit_sphere, fruit_rng,
      [&](double r) {
        const size_t j = std::min<size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), fruit_rng.Uniform() * total) - cumulative.begin(),
            cumulative.size() - 1);
        const Shoot& shoot = skeleton.shoots[j];
        const Vector3d attach = shoot.base + fruit_rng.Uniform(0.3, 1.0) * (shoot.tip - shoot.base);
        return Vector3d(attach - (s.peduncle_length_m + r) * up);
      },
      [&](const FruitTruth& f) {  // its peduncle, from the shoot down to the fruit's top
        const Vector3d top = f.center + f.radius_m * up;
        AppendTube(
            top + s.peduncle_length_m * up, top, 0.5 * s.twig_radius_m, 0.5 * s.twig_radius_m, 3,
            core::MakeId(core::IdClass::kBranch, tree, static_cast<std::uint32_t>(skeleton.branches.size() + placed->size())),
            &parts.wood->mesh);
      },
      placed, parts.ripe, parts.unripe);
}

}  // namespace

void CheckGroveLayout(const GroveOptions& o, std::uint64_t seed) {
  o.Validate();
  const double leaf_area = LeafArea(o, MakeLeafAtlas(seed));
  for (int row = 0; row < o.rows; ++row) {
    for (int index = 0; index < o.trees_per_row; ++index) LayOutTree(o, seed, row, index, leaf_area);
  }
}

GroveSize EstimateGroveSize(const GroveOptions& o, std::uint64_t seed, int sample) {
  o.Validate();
  GroveSize size;
  size.slots = o.rows * o.trees_per_row;
  const double leaf_area = LeafArea(o, MakeLeafAtlas(seed));
  const int n = sample <= 0 || sample >= size.slots ? size.slots : sample;
  for (int k = 0; k < n; ++k) {
    // Evenly spread slots: k·slots/n, exact when n is the number of slots.
    const int slot = static_cast<int>(static_cast<long long>(k) * size.slots / n);
    const std::optional<TreeLayout> layout = LayOutTree(o, seed, slot / o.trees_per_row, slot % o.trees_per_row, leaf_area);
    ++size.laid_out;
    if (!layout) continue;
    size.trees += 1.0;
    size.leaves += std::lround(layout->leaf_count);
  }
  const double scale = size.laid_out > 0 ? static_cast<double>(size.slots) / size.laid_out : 0.0;
  size.trees *= scale;
  size.leaves *= scale;
  size.fruit = size.trees * o.fruit.per_tree;
  const double fruit_vertices = static_cast<double>(UnitIcosphere(kFruitLevel).VertexCount());
  const double fruit_triangles = static_cast<double>(UnitIcosphere(kFruitLevel).TriangleCount());
  const double envelope_vertices = o.canopy.render_envelope ? UnitIcosphere(o.canopy.mesh_level).VertexCount() : 0.0;
  const double envelope_triangles = o.canopy.render_envelope ? UnitIcosphere(o.canopy.mesh_level).TriangleCount() : 0.0;
  // Per vertex: position, normal (12 B each), id (4 B); uv (8 B) on leaves alone. 12 B a triangle.
  const double leaf_vertices = 4.0 * size.leaves, leaf_triangles = 2.0 * size.leaves;
  // Shoots: three tubes a shoot (the shoot, the twig to it and its share of the branches; 3.0
  // on the quickstart's trees) and one a fruit (its peduncle), nearly all twigs of 3 faces: about
  // 6 vertices and 6 triangles each (6.3 measured).
  const double tubes =
      o.canopy.structure == CrownStructure::kShoots ? 3.0 * size.leaves / o.shoots.leaves_per_shoot + size.fruit : 0.0;
  const double other_vertices =
      size.fruit * fruit_vertices + size.trees * (3.0 * o.trunk.sides + 1.0 + envelope_vertices) + 6.0 * tubes;
  const double other_triangles =
      size.fruit * fruit_triangles + size.trees * (3.0 * o.trunk.sides + envelope_triangles) + 6.0 * tubes;
  size.vertices = leaf_vertices + other_vertices;
  size.triangles = leaf_triangles + other_triangles;
  size.mesh_bytes = leaf_vertices * 36.0 + other_vertices * 28.0 + size.triangles * 12.0;
  return size;
}

size_t Grove::TriangleCount() const {
  size_t n = 0;
  for (const Part& p : parts) n += p.mesh.TriangleCount();
  return n;
}

Grove BuildGrove(const GroveOptions& o, std::uint64_t seed, const core::ProgressFn& progress) {
  o.Validate();
  Grove grove;
  grove.options = o;
  grove.seed = seed;
  const LeafAtlas atlas = MakeLeafAtlas(seed);
  grove.leaf_atlas = atlas.rgba;
  grove.ground_texture = MakeGroundTexture(seed);
  const double leaf_area = LeafArea(o, atlas);
  const Mesh fruit_sphere = UnitIcosphere(kFruitLevel);

  double x_min = 0, x_max = 0, y_min = 0, y_max = 0, reach = 0;
  bool any_tree = false;
  for (int row = 0; row < o.rows; ++row) {
    for (int index = 0; index < o.trees_per_row; ++index) {
      const int tree = 1 + row * o.trees_per_row + index;
      if (progress) progress("building trees", tree - 1, o.rows * o.trees_per_row);
      std::optional<TreeLayout> layout = LayOutTree(o, seed, row, index, leaf_area);
      if (!layout) continue;
      TreeTruth truth = std::move(layout->truth);
      const Crown& crown = *truth.crown;
      truth.height_m = crown.TopZ() - truth.base.z();
      truth.volume_m3 = crown.Volume();
      truth.hull_volume_m3 = crown.HullVolume();
      truth.footprint = crown.GroundFootprint();
      const double leaf_count = layout->leaf_count;

      // Trunk: from the ground to the crown's middle height (shell), or to a quarter of the way up
      // the crown, where the scaffolds branch (shoots).
      const bool shoots = o.canopy.structure == CrownStructure::kShoots;
      const double trunk_top = layout->skirt + (shoots ? 0.25 : 0.5) * (crown.TopZ() - layout->skirt);
      Part trunk{TreeName(tree) + "/trunk", Material::kTrunk, core::IdClass::kTrunk, tree,
                 MakeUprightCylinder(truth.base, layout->trunk_radius, trunk_top, o.trunk.sides,
                                     core::MakeId(core::IdClass::kTrunk, tree, 1))};
      trunk.mesh.ShrinkToFit();
      Part leaves{TreeName(tree) + "/leaves", Material::kLeaf, core::IdClass::kLeaf, tree, {}};
      Part ripe{TreeName(tree) + "/fruit_ripe", Material::kRipeFruit, core::IdClass::kFruit, tree, {}};
      Part unripe{TreeName(tree) + "/fruit_unripe", Material::kUnripeFruit, core::IdClass::kFruit, tree, {}};
      Part wood{TreeName(tree) + "/branches", Material::kTrunk, core::IdClass::kBranch, tree, {}};
      std::vector<FruitTruth> placed;
      if (shoots) {
        GrowShoots(o, seed, *layout, Vector3d(truth.base.x(), truth.base.y(), trunk_top), atlas, fruit_sphere, &truth,
                   {&wood, &leaves, &ripe, &unripe}, &placed, &grove.fruit_placement_failures);
      } else {
        // Leaves in the shell under the envelope.
        const SurfaceSampler surface(layout->foliage);
        core::Rng leaf_rng = core::Rng::Stream(seed, "scenes.leaves", static_cast<std::uint64_t>(tree));
        truth.leaves = static_cast<int>(std::lround(leaf_count));
        truth.leaf_area_m2 = truth.leaves * leaf_area;
        // Exactly what the quads take: no growth slack, so the memory model's count is the cost.
        leaves.mesh.positions.reserve(4 * static_cast<size_t>(truth.leaves));
        leaves.mesh.normals.reserve(4 * static_cast<size_t>(truth.leaves));
        leaves.mesh.uvs.reserve(4 * static_cast<size_t>(truth.leaves));
        leaves.mesh.ids.reserve(4 * static_cast<size_t>(truth.leaves));
        leaves.mesh.triangles.reserve(2 * static_cast<size_t>(truth.leaves));
        for (int k = 1; k <= truth.leaves; ++k) {
          const auto [on_surface, outward] = surface.Sample(leaf_rng);
          const Vector3d center = on_surface - leaf_rng.Uniform(0.0, o.leaves.shell_depth_m) * outward;
          const Vector3d normal = LeafNormal(o.leaves, outward, leaf_rng);
          const Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
          const double spin = leaf_rng.Uniform(0.0, 2.0 * kPi);
          const Vector3d axis = std::cos(spin) * e1 + std::sin(spin) * e2;
          const int variant = leaf_rng.UniformInt(0, kLeafVariants - 1);
          AppendLeafQuad(center, normal, axis, o.leaves.leaf_length_m, variant,
                         core::MakeId(core::IdClass::kLeaf, tree, static_cast<std::uint32_t>(k)), &leaves.mesh);
        }

        // Fruit inside the shell, not overlapping each other.
        core::Rng fruit_rng = core::Rng::Stream(seed, "scenes.fruit", static_cast<std::uint64_t>(tree));
        grove.fruit_placement_failures += PlaceFruit(
            o.fruit, tree, fruit_sphere, fruit_rng,
            [&](double r) {
              const auto [on_surface, outward] = surface.Sample(fruit_rng);
              return Vector3d(on_surface - fruit_rng.Uniform(r, std::max(r, o.leaves.shell_depth_m)) * outward);
            },
            {}, &placed, &ripe, &unripe);
      }
      truth.fruits = static_cast<int>(placed.size());
      grove.fruits.insert(grove.fruits.end(), placed.begin(), placed.end());

      leaves.mesh.ShrinkToFit();  // the shoots' leaves grow by appending
      grove.parts.push_back(std::move(trunk));
      grove.parts.push_back(std::move(leaves));
      for (Part* p : {&wood, &ripe, &unripe}) {
        p->mesh.ShrinkToFit();
        if (p->mesh.TriangleCount() > 0) grove.parts.push_back(std::move(*p));
      }
      if (o.canopy.render_envelope) {
        Part envelope{TreeName(tree) + "/envelope", Material::kEnvelope, core::IdClass::kLeaf, tree,
                      crown.Surface(o.canopy.mesh_level)};
        envelope.mesh.ids.assign(envelope.mesh.positions.size(), truth.canopy_id);
        grove.parts.push_back(std::move(envelope));
      }

      const double x = truth.base.x(), y = truth.base.y();
      x_min = any_tree ? std::min(x_min, x) : x;
      x_max = any_tree ? std::max(x_max, x) : x;
      y_min = any_tree ? std::min(y_min, y) : y;
      y_max = any_tree ? std::max(y_max, y) : y;
      reach = std::max(reach, layout->radius * (1.0 + std::max(0.0, o.canopy.bump_amplitude.max)));
      any_tree = true;
      grove.trees.push_back(std::move(truth));
    }
  }

  // Occluders hang into the alleys along the rows' extent.
  grove.occluders = PlaceOccluders(o.occluders, o.rows, o.row_spacing_m, x_min - reach, x_max + reach, seed);
  for (const OccluderTruth& occluder : grove.occluders) {
    char name[32];
    std::snprintf(name, sizeof(name), "occluder_%04d", occluder.number);
    Part stick{std::string(name) + "/stick", Material::kTrunk, core::IdClass::kOccluder, 0,
               OccluderStick(occluder),      occluder.number};
    Part leaves{std::string(name) + "/leaves",
                Material::kLeaf,
                core::IdClass::kOccluder,
                0,
                OccluderLeaves(occluder, o.occluders.leaves, o.leaves.leaf_length_m, seed),
                occluder.number};
    grove.parts.push_back(std::move(stick));
    if (leaves.mesh.TriangleCount() > 0) grove.parts.push_back(std::move(leaves));
  }

  // Ground: one textured rectangle under the whole grove.
  const double pad = reach + o.ground.margin_m;
  const double gx0 = x_min - pad, gx1 = x_max + pad, gy0 = y_min - pad, gy1 = y_max + pad;
  Part ground{"ground", Material::kGround, core::IdClass::kGround, 0, {}};
  const double tile = o.ground.texture_tile_m;
  for (const auto& [x, y] : {std::pair{gx0, gy0}, {gx1, gy0}, {gx1, gy1}, {gx0, gy1}}) {
    ground.mesh.positions.push_back(Vector3f(static_cast<float>(x), static_cast<float>(y), 0.0f));
    ground.mesh.normals.push_back(Vector3f::UnitZ());
    ground.mesh.uvs.push_back(Eigen::Vector2f(static_cast<float>(x / tile), static_cast<float>(-y / tile)));
    ground.mesh.ids.push_back(core::MakeId(core::IdClass::kGround, 0, 0));
  }
  ground.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  grove.parts.insert(grove.parts.begin(), std::move(ground));
  return grove;
}

}  // namespace grove::scenes
