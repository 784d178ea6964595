// The `grove:` section of a scenario: layout, canopies, leaves, fruit, ground, light and occluders.
// Rows run along world x (east), one after another along y (north); tree 1 stands at the origin.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/config.h"
#include "scenes/occluders.h"

namespace grove::scenes {

struct OriginOptions {  // the grove origin, where world (0, 0, 0) is
  double lat_deg = 29.64;
  double lon_deg = -82.35;
  double alt_m = 30.0;
  void Visit(core::FieldVisitor& v);
};

enum class CanopyModel { kGaussianCrown, kHeightField };  // height_field: the dissertation's ch. 9 form
constexpr std::array<std::string_view, 2> ChoiceNames(CanopyModel) {
  return {"gaussian_crown", "height_field"};
}

enum class LeafAngles { kOutward, kSpherical, kPlanophile, kErectophile };  // leaf normals' distribution
constexpr std::array<std::string_view, 4> ChoiceNames(LeafAngles) {
  return {"outward", "spherical", "planophile", "erectophile"};
}

// What grows under the envelope: shoots, a branch skeleton whose shoots bear the leaves and, on
// peduncles, the fruit; shell, the earlier crown (leaves scattered through a layer under the
// envelope around a bare trunk), kept so that earlier results reproduce byte for byte.
enum class CrownStructure { kShell, kShoots };
constexpr std::array<std::string_view, 2> ChoiceNames(CrownStructure) {
  return {"shell", "shoots"};
}

struct CanopyOptions {
  CanopyModel model = CanopyModel::kGaussianCrown;
  CrownStructure structure = CrownStructure::kShoots;
  core::Interval height_m{1.5, 3.0};          // ground to the top of the crown
  core::Interval radius_m{1.0, 1.8};          // horizontal radius before bumps
  core::Interval skirt_height_m{0.3, 0.5};    // ground to the crown's lowest point
  core::IntInterval bumps{3, 8};              // Gaussian bumps per crown
  core::Interval bump_amplitude{-0.2, 0.35};  // relative to the radius
  core::Interval bump_width_deg{20.0, 45.0};  // angular σ (gaussian_crown); σ = radius·width (height_field)
  int mesh_level = 4;                         // subdivisions of the envelope mesh
  bool render_envelope = false;               // draw the envelope itself as an opaque surface (ch. 9's canopy)
  void Visit(core::FieldVisitor& v);
};

struct TrunkOptions {
  core::Interval radius_m{0.05, 0.09};
  int sides = 12;
  void Visit(core::FieldVisitor& v);
};

struct LeafOptions {
  double area_density_m2_per_m3 = 4.0;  // one-sided leaf area per shell volume
  double leaf_length_m = 0.07;
  double shell_depth_m = 0.3;  // leaves grow this deep under the envelope
  LeafAngles angle_distribution = LeafAngles::kOutward;
  double outward_tilt_sigma_deg = 30.0;  // spread of "outward" normals about the envelope normal
  void Visit(core::FieldVisitor& v);
};

// grove.shoots: the `shoots` structure (scenes/skeleton.h). The leaves' total area is the shell's
// (leaves.area_density_m2_per_m3 × the envelope's area × leaves.shell_depth_m), so the two
// structures differ in where the leaves are, not how many square metres they make.
struct ShootOptions {
  int leaves_per_shoot = 8;
  double length_m = 0.2;                      // a shoot's leaf-bearing length
  core::Interval leaf_length_m{0.065, 0.15};  // sweet orange: 6.5–15 cm (Morton 1987)
  double petiole_length_m = 0.015;
  double phyllotaxis_deg = 144.0;  // divergence between successive leaves (2/5)
  double tip_depth_min_m = 0.08;   // the shallowest tip: the leaves' outline is then the envelope's
  double depth_efold_m = 0.25;     // tips thin out e-fold per this depth under the envelope
  double depth_max_m = 0.8;
  int scaffolds = 3;  // branches from the trunk's top
  double twig_radius_m = 0.003;
  double peduncle_length_m = 0.03;
  double fruit_south_share = 0.65;  // of the fruit, on the tree's south half
  void Visit(core::FieldVisitor& v);
};

// The defaults are a mature orange tree's (the shoots structure); a scenario read with
// canopy.structure: shell starts from the shell's own (60 fruit, 35–45 mm), as it always had.
struct FruitOptions {
  int per_tree = 435;  // California Valencia, 2008–09 (NASS objective survey)
  double ripe_fraction = 0.7;
  core::Interval radius_m{0.029, 0.037};              // mean 66 mm, as NASS's 65.3–65.7 mm; the spread assumed
  static FruitOptions For(CrownStructure structure);  // the defaults that go with a structure
  void Visit(core::FieldVisitor& v);
};

struct GroundOptions {
  double margin_m = 4.0;        // ground extends this far beyond the outermost crowns
  double texture_tile_m = 1.0;  // the soil texture repeats at this pitch
  void Visit(core::FieldVisitor& v);
};

struct LightOptions {  // read by the camera renderer
  double sun_elevation_deg = 50.0;
  double sun_azimuth_deg = 135.0;  // clockwise from north
  bool shadows = true;
  Eigen::Vector3d ToSun() const;  // unit vector toward the sun (x east, y north, z up)
  void Visit(core::FieldVisitor& v);
};

struct GroveOptions {
  int rows = 1;
  int trees_per_row = 3;
  double tree_spacing_m = 4.0;     // in-row pitch
  double row_spacing_m = 4.0;      // between rows
  double position_jitter_m = 0.0;  // σ of each tree's offset from its grid position
  double missing_fraction = 0.0;   // share of grid positions with no tree
  double replant_fraction = 0.0;   // share of trees that are young replants
  double replant_scale = 0.5;      // size of a replant relative to a grown tree
  OriginOptions origin;
  CanopyOptions canopy;
  TrunkOptions trunk;
  LeafOptions leaves;
  ShootOptions shoots;
  FruitOptions fruit;
  GroundOptions ground;
  LightOptions light;
  OccluderOptions occluders;
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

}  // namespace grove::scenes
