#include "scenes/truth_writer.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "core/config.h"
#include "core/file_io.h"
#include "scenes/gltf_export.h"

namespace grove::scenes {
namespace {

// Fixed decimals keep the files byte-stable and readable: µm for lengths.
std::string Fixed(double value, int decimals = 6) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value == 0.0 ? 0.0 : value);
  return text;
}

}  // namespace

std::string CanopiesCsv(const Grove& grove) {
  std::string csv =
      "id,tree,x_m,y_m,z_base_m,height_m,volume_m3,hull_volume_m3,footprint_area_m2,"
      "footprint_radius_m,row,index,replant\n";
  for (const TreeTruth& t : grove.trees) {
    csv += std::to_string(t.canopy_id) + ',' + std::to_string(t.tree) + ',' + Fixed(t.base.x()) + ',' + Fixed(t.base.y()) + ',' +
           Fixed(t.base.z()) + ',' + Fixed(t.height_m) + ',' + Fixed(t.volume_m3) + ',' + Fixed(t.hull_volume_m3) + ',' +
           Fixed(t.footprint.area_m2) + ',' + Fixed(t.footprint.radius_m) + ',' + std::to_string(t.row) + ',' +
           std::to_string(t.index) + ',' + (t.replant ? "1" : "0") + '\n';
  }
  return csv;
}

std::string FruitsCsv(const Grove& grove) {
  std::string csv = "id,tree,x_m,y_m,z_m,radius_m,ripe\n";
  for (const FruitTruth& f : grove.fruits) {
    csv += std::to_string(f.id) + ',' + std::to_string(f.tree) + ',' + Fixed(f.center.x()) + ',' + Fixed(f.center.y()) + ',' +
           Fixed(f.center.z()) + ',' + Fixed(f.radius_m) + ',' + (f.ripe ? "1" : "0") + '\n';
  }
  return csv;
}

std::string IdsYaml(const Grove& grove) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "scheme" << YAML::Value << "id = class * 2^28 + tree * 2^16 + instance";
  out << YAML::Key << "bits" << YAML::Value << YAML::BeginMap << YAML::Key << "class" << YAML::Value << 4 << YAML::Key << "tree"
      << YAML::Value << 12 << YAML::Key << "instance" << YAML::Value << 16 << YAML::EndMap;
  out << YAML::Key << "classes" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "nothing" << YAML::Value << 0 << YAML::Key << "ground" << YAML::Value << 1 << YAML::Key << "trunk"
      << YAML::Value << 2 << YAML::Key << "leaf" << YAML::Value << 3 << YAML::Key << "fruit" << YAML::Value << 4 << YAML::Key
      << "occluder" << YAML::Value << 5 << YAML::EndMap;
  out << YAML::Key << "notes" << YAML::Value << YAML::BeginSeq << "0 is sky / no surface; the ground is tree 0"
      << "trees are numbered 1 + row * trees_per_row + index; missing trees keep their number"
      << "leaves and fruit are numbered from 1 within their tree; a trunk is instance 1"
      << "a canopy (its envelope) is the leaf class with instance 0"
      << "an occluder (a swaying branch) puts its number in the tree bits; its stick is instance 0, "
         "its leaves 1…; truth/occluder_poses.csv has its pose per camera frame"
      << YAML::EndSeq;
  const OriginOptions& origin = grove.options.origin;
  out << YAML::Key << "origin" << YAML::Value << YAML::BeginMap << YAML::Key << "lat_deg" << YAML::Value
      << core::FormatReal(origin.lat_deg) << YAML::Key << "lon_deg" << YAML::Value << core::FormatReal(origin.lon_deg)
      << YAML::Key << "alt_m" << YAML::Value << core::FormatReal(origin.alt_m) << YAML::Key << "frame" << YAML::Value
      << "ENU: x east, y north, z up, metres" << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void WriteGroveTruth(const Grove& grove, const std::filesystem::path& run_dir) {
  const std::filesystem::path truth = run_dir / "truth";
  core::WriteFileAtomic(truth / "grove.glb", ExportGlb(grove));
  core::WriteFileAtomic(truth / "canopies.csv", CanopiesCsv(grove));
  core::WriteFileAtomic(truth / "fruits.csv", FruitsCsv(grove));
  core::WriteFileAtomic(truth / "ids.yaml", IdsYaml(grove));
}

}  // namespace grove::scenes
