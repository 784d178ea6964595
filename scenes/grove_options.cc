#include "scenes/grove_options.h"

#include <array>
#include <cmath>
#include <numbers>

#include "core/pose.h"
#include "core/ids.h"

namespace grove::scenes {
void OriginOptions::Visit(core::FieldVisitor& v) {
  v.Real("lat_deg", lat_deg, -80.0, 84.0);  // UTM's band, in which the GIS layers are written
  v.Real("lon_deg", lon_deg, -180.0, 180.0);
  v.Real("alt_m", alt_m, -500.0, 9000.0);
}

void CanopyOptions::Visit(core::FieldVisitor& v) {
  v.Choice("model", model);
  v.Choice("structure", structure);
  v.RealInterval("height_m", height_m, 0.3, 15.0);
  v.RealInterval("radius_m", radius_m, 0.2, 6.0);
  v.RealInterval("skirt_height_m", skirt_height_m, 0.0, 3.0);
  v.IntegerInterval("bumps", bumps, 0, 32);
  v.RealInterval("bump_amplitude", bump_amplitude, -0.5, 1.0);
  v.RealInterval("bump_width_deg", bump_width_deg, 2.0, 90.0);
  v.Integer("mesh_level", mesh_level, 1, 6);
  v.Boolean("render_envelope", render_envelope);
  v.Require(skirt_height_m.max + 0.2 <= height_m.min, "skirt_height_m",
            "the crown needs at least 0.2 m: skirt_height_m's upper end must stay 0.2 m below "
            "height_m's lower end");
}

void TrunkOptions::Visit(core::FieldVisitor& v) {
  v.RealInterval("radius_m", radius_m, 0.01, 0.5);
  v.Integer("sides", sides, 3, 64);
}

void LeafOptions::Visit(core::FieldVisitor& v) {
  v.Real("area_density_m2_per_m3", area_density_m2_per_m3, 0.0, 20.0);
  v.Real("leaf_length_m", leaf_length_m, 0.01, 0.3);
  v.Real("shell_depth_m", shell_depth_m, 0.01, 2.0);
  v.Choice("angle_distribution", angle_distribution);
  v.Real("outward_tilt_sigma_deg", outward_tilt_sigma_deg, 0.0, 90.0);
}

void ShootOptions::Visit(core::FieldVisitor& v) {
  v.Integer("leaves_per_shoot", leaves_per_shoot, 1, 40);
  v.Real("length_m", length_m, 0.02, 1.0);
  v.RealInterval("leaf_length_m", leaf_length_m, 0.01, 0.3);
  v.Real("petiole_length_m", petiole_length_m, 0.0, 0.1);
  v.Real("phyllotaxis_deg", phyllotaxis_deg, 0.0, 360.0);
  v.Real("tip_depth_min_m", tip_depth_min_m, 0.0, 1.0);
  v.Real("depth_efold_m", depth_efold_m, 0.01, 5.0);
  v.Real("depth_max_m", depth_max_m, 0.01, 5.0);
  v.Integer("scaffolds", scaffolds, 1, 8);
  v.Real("twig_radius_m", twig_radius_m, 0.0005, 0.05);
  v.Real("peduncle_length_m", peduncle_length_m, 0.0, 0.3);
  v.Real("fruit_south_share", fruit_south_share, 0.2, 0.8);
}

FruitOptions FruitOptions::For(CrownStructure structure) {
  FruitOptions o;
  if (structure == CrownStructure::kShell) {
    o.per_tree = 60;
    o.radius_m = {0.035, 0.045};
  }
  return o;
}

void FruitOptions::Visit(core::FieldVisitor& v) {
  v.Integer("per_tree", per_tree, 0, 2000);
  v.Real("ripe_fraction", ripe_fraction, 0.0, 1.0);
  v.RealInterval("radius_m", radius_m, 0.005, 0.2);
}

void GroundOptions::Visit(core::FieldVisitor& v) {
  v.Real("margin_m", margin_m, 0.0, 200.0);
  v.Real("texture_tile_m", texture_tile_m, 0.05, 100.0);
}

Eigen::Vector3d LightOptions::ToSun() const {
  const double el = core::Radians(sun_elevation_deg);
  const double az = core::Radians(sun_azimuth_deg);  // clockwise from north
  return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

void LightOptions::Visit(core::FieldVisitor& v) {
  v.Real("sun_elevation_deg", sun_elevation_deg, -10.0, 90.0);
  v.Real("sun_azimuth_deg", sun_azimuth_deg, 0.0, 360.0);
  v.Boolean("shadows", shadows);
}

void GroveOptions::Visit(core::FieldVisitor& v) {
  v.Integer("rows", rows, 1, 64);
  v.Integer("trees_per_row", trees_per_row, 1, 64);
  v.Real("tree_spacing_m", tree_spacing_m, 0.5, 50.0);
  v.Real("row_spacing_m", row_spacing_m, 0.5, 50.0);
  v.Real("position_jitter_m", position_jitter_m, 0.0, 2.0);
  v.Real("missing_fraction", missing_fraction, 0.0, 1.0);
  v.Real("replant_fraction", replant_fraction, 0.0, 1.0);
  v.Real("replant_scale", replant_scale, 0.1, 1.0);
  v.Require(static_cast<long>(rows) * trees_per_row <= static_cast<long>(core::kMaxTree), "trees_per_row",
            "rows × trees_per_row must not exceed 4095 (the id scheme's 12 tree bits)");
  v.Section("origin", [&](core::FieldVisitor& s) { origin.Visit(s); });
  v.Section("canopy", [&](core::FieldVisitor& s) { canopy.Visit(s); });
  v.Section("trunk", [&](core::FieldVisitor& s) { trunk.Visit(s); });
  v.Section("leaves", [&](core::FieldVisitor& s) { leaves.Visit(s); });
  v.Section("shoots", [&](core::FieldVisitor& s) { shoots.Visit(s); });
  if (v.Reading()) fruit = FruitOptions::For(canopy.structure);  // the structure's defaults, then the file's
  v.Section("fruit", [&](core::FieldVisitor& s) { fruit.Visit(s); });
  v.Section("ground", [&](core::FieldVisitor& s) { ground.Visit(s); });
  v.Section("light", [&](core::FieldVisitor& s) { light.Visit(s); });
  v.Section("occluders", [&](core::FieldVisitor& s) { occluders.Visit(s); });
}

void GroveOptions::Validate() const {
  core::ValidateOptions(*this, "grove");
}

}  // namespace grove::scenes
