// The Recording's truth/ tables: canopies, fruits, the id scheme, the occluders' poses, the panorama.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/config.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/ids.h"
#include "core/recording.h"
#include "core/recording_rows.h"

namespace grove::core {
namespace {

constexpr const char* kCanopiesHeader =
    "id,tree,x_m,y_m,z_base_m,height_m,volume_m3,hull_volume_m3,footprint_area_m2,footprint_radius_m,row,index,replant";
constexpr const char* kLeafAreaColumn = ",leaf_area_m2";  // appended later: files without it still read
constexpr const char* kFruitsHeader = "id,tree,x_m,y_m,z_m,radius_m,ripe";
constexpr const char* kOccludersHeader = "frame,occluder,t_s,tx,ty,tz,qx,qy,qz,qw";

// Fixed decimals keep the files byte-stable and readable: µm for lengths (and no "-0.000000").
std::string Fixed(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6f", value == 0.0 ? 0.0 : value);
  return text;
}

}  // namespace

std::string CanopiesCsv(std::span<const TrueCanopy> canopies) {
  const bool leaf_area = std::all_of(canopies.begin(), canopies.end(), [](const TrueCanopy& t) { return t.leaf_area_m2; });
  std::string csv = std::string(kCanopiesHeader) + (leaf_area ? kLeafAreaColumn : "") + "\n";
  for (const TrueCanopy& t : canopies) {
    csv += std::to_string(t.id) + ',' + std::to_string(t.tree) + ',' + Fixed(t.base.x()) + ',' + Fixed(t.base.y()) + ',' +
           Fixed(t.base.z()) + ',' + Fixed(t.height_m) + ',' + Fixed(t.volume_m3) + ',' + Fixed(t.hull_volume_m3) + ',' +
           Fixed(t.footprint_area_m2) + ',' + Fixed(t.footprint_radius_m) + ',' + std::to_string(t.row) + ',' +
           std::to_string(t.index) + ',' + (t.replant ? "1" : "0") + (leaf_area ? ',' + Fixed(*t.leaf_area_m2) : "") + '\n';
  }
  return csv;
}

void WriteTrueCanopies(const std::filesystem::path& run_dir, std::span<const TrueCanopy> canopies) {
  WriteRecordingFile(run_dir, files::kTrueCanopies, CanopiesCsv(canopies));
}

std::vector<TrueCanopy> ReadTrueCanopies(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kTrueCanopies);
  std::vector<TrueCanopy> out;
  const std::string text = ReadFile(file);
  const bool leaf_area = text.substr(0, text.find('\n')) == std::string(kCanopiesHeader) + kLeafAreaColumn;
  ForEachCsvRow(text, file.string(), kCanopiesHeader, [&](const std::string& row, int line) {
    TrueCanopy c;
    int replant = 0, used = 0;
    unsigned long long id = 0;
    double area = 0.0;
    bool ok = std::sscanf(row.c_str(), "%llu,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d,%d,%d%n", &id, &c.tree, &c.base.x(),
                          &c.base.y(), &c.base.z(), &c.height_m, &c.volume_m3, &c.hull_volume_m3, &c.footprint_area_m2,
                          &c.footprint_radius_m, &c.row, &c.index, &replant, &used) == 13;
    if (ok && leaf_area) ok = std::sscanf(row.c_str() + used, ",%lf", &area) == 1 && std::isfinite(area) && area >= 0.0;
    if (!ok) {
      throw InputError(
          Problem{file.string(), line, 0, "", std::string("expected ") + kCanopiesHeader + (leaf_area ? kLeafAreaColumn : "")});
    }
    if (leaf_area) c.leaf_area_m2 = area;
    c.id = IdColumn(id, file.string(), line);
    c.replant = FlagColumn(replant, file.string(), line, "replant");
    out.push_back(c);
  });
  return out;
}

std::string FruitsCsv(std::span<const TrueFruit> fruits) {
  std::string csv = std::string(kFruitsHeader) + "\n";
  for (const TrueFruit& f : fruits) {
    csv += std::to_string(f.id) + ',' + std::to_string(f.tree) + ',' + Fixed(f.center.x()) + ',' + Fixed(f.center.y()) + ',' +
           Fixed(f.center.z()) + ',' + Fixed(f.radius_m) + ',' + (f.ripe ? "1" : "0") + '\n';
  }
  return csv;
}

void WriteTrueFruits(const std::filesystem::path& run_dir, std::span<const TrueFruit> fruits) {
  WriteRecordingFile(run_dir, files::kTrueFruits, FruitsCsv(fruits));
}

std::vector<TrueFruit> ReadTrueFruits(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kTrueFruits);
  std::vector<TrueFruit> out;
  ForEachCsvRow(ReadFile(file), file.string(), kFruitsHeader, [&](const std::string& row, int line) {
    TrueFruit f;
    int ripe = 1;
    unsigned long long id = 0;
    if (std::sscanf(row.c_str(), "%llu,%d,%lf,%lf,%lf,%lf,%d", &id, &f.tree, &f.center.x(), &f.center.y(), &f.center.z(),
                    &f.radius_m, &ripe) != 7) {
      throw InputError(Problem{file.string(), line, 0, "", std::string("expected ") + kFruitsHeader});
    }
    f.id = IdColumn(id, file.string(), line);
    f.ripe = FlagColumn(ripe, file.string(), line, "ripe");
    out.push_back(f);
  });
  return out;
}

std::string IdsYaml(const Geodetic& origin) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "scheme" << YAML::Value << "id = class * 2^28 + tree * 2^16 + instance";
  out << YAML::Key << "bits" << YAML::Value << YAML::BeginMap << YAML::Key << "class" << YAML::Value << 4 << YAML::Key << "tree"
      << YAML::Value << 12 << YAML::Key << "instance" << YAML::Value << 16 << YAML::EndMap;
  out << YAML::Key << "classes" << YAML::Value << YAML::BeginMap;
  for (const auto& [c, name] : kIdClasses) out << YAML::Key << std::string(name) << YAML::Value << static_cast<int>(c);
  out << YAML::EndMap;
  out << YAML::Key << "notes" << YAML::Value << YAML::BeginSeq << "0 is sky / no surface; the ground is tree 0"
      << "trees are numbered 1 + row * trees_per_row + index; missing trees keep their number"
      << "leaves and fruit are numbered from 1 within their tree; a trunk is instance 1"
      << "a tree's branches, shoots and peduncles (the shoots structure) are the branch class, numbered from 1"
      << "a canopy (its envelope) is the leaf class with instance 0"
      << "an occluder (a swaying branch) puts its number in the tree bits; its stick is instance 0, "
         "its leaves 1…; truth/occluder_poses.csv has its pose per camera frame"
      << YAML::EndSeq;
  out << YAML::Key << "origin" << YAML::Value << YAML::BeginMap << YAML::Key << "lat_deg" << YAML::Value
      << FormatReal(origin.lat_deg) << YAML::Key << "lon_deg" << YAML::Value << FormatReal(origin.lon_deg) << YAML::Key << "alt_m"
      << YAML::Value << FormatReal(origin.alt_m) << YAML::Key << "frame" << YAML::Value << "ENU: x east, y north, z up, metres"
      << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void WriteIdsYaml(const std::filesystem::path& run_dir, const Geodetic& origin) {
  WriteRecordingFile(run_dir, files::kTrueIds, IdsYaml(origin));
}

Geodetic ReadGroveOrigin(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kTrueIds);
  const YAML::Node origin = LoadYaml(ReadFile(file), file.string())["origin"];
  Geodetic g;
  for (auto [key, value] : {std::pair{"lat_deg", &g.lat_deg}, {"lon_deg", &g.lon_deg}, {"alt_m", &g.alt_m}}) {
    try {
      *value = origin[key].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(Problem{file.string(), origin.IsDefined() ? origin.Mark().line + 1 : 0, 0, std::string("origin.") + key,
                               "missing or not a number"});
    }
  }
  return g;
}

OccluderPosesWriter::OccluderPosesWriter() : text_(std::string(kOccludersHeader) + "\n") {}

void OccluderPosesWriter::Add(const OccluderPose& p) {
  std::string line = TumLine(p.t_s, p.world_from_rest);
  std::replace(line.begin(), line.end(), ' ', ',');
  text_ += std::to_string(p.frame) + ',' + std::to_string(p.occluder) + ',' + line;
}

void OccluderPosesWriter::Write(const std::filesystem::path& run_dir) const {
  WriteRecordingFile(run_dir, files::kTrueOccluderPoses, text_);
}

std::vector<OccluderPose> ReadOccluderPoses(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kTrueOccluderPoses);
  std::vector<OccluderPose> out;
  ForEachCsvRow(ReadFile(file), file.string(), kOccludersHeader, [&](const std::string& row, int line) {
    OccluderPose p;
    double x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 1;
    if (std::sscanf(row.c_str(), "%d,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &p.frame, &p.occluder, &p.t_s, &x, &y, &z, &qx, &qy,
                    &qz, &qw) != 10) {
      throw InputError(Problem{file.string(), line, 0, "", std::string("expected ") + kOccludersHeader});
    }
    p.world_from_rest = Rigid3d(Eigen::Quaterniond(qw, qx, qy, qz), Eigen::Vector3d(x, y, z));
    out.push_back(p);
  });
  return out;
}

void WriteTruePanorama(const std::filesystem::path& run_dir, const TruePanoramaImages& panorama) {
  WriteFileAtomic(PathOf(run_dir, files::kTruePanorama), EncodePng(panorama.rgb));
  WriteFileAtomic(PathOf(run_dir, files::kTruePanoramaIds), EncodePng(panorama.ids));
  WriteRecordingFile(run_dir, files::kTruePanoramaView, PanoramaYaml(panorama.view));
}

TruePanoramaImages ReadTruePanorama(const std::filesystem::path& run_dir) {
  TruePanoramaImages t;
  const std::filesystem::path view = PathOf(run_dir, files::kTruePanoramaView);
  t.view = ParsePanoramaYaml(ReadFile(view), view.string());
  const auto load = [&](const RecordingFile& which, int channels) {
    const std::filesystem::path file = PathOf(run_dir, which);
    Image image = ReadPng(file);
    if (image.width != t.view.width || image.height != t.view.height || image.channels != channels || image.bit_depth != 8) {
      throw InputError(Problem{file.string(), 0, 0, "",
                               "expected " + std::to_string(t.view.width) + "×" + std::to_string(t.view.height) + " 8-bit with " +
                                   std::to_string(channels) + " channels, as panorama.yaml says"});
    }
    return image;
  };
  t.rgb = load(files::kTruePanorama, 3);
  t.ids = load(files::kTruePanoramaIds, 4);
  return t;
}

namespace {
constexpr const char* kTreeViewsHeader = "view,tree,side,tx,ty,tz,qx,qy,qz,qw";
}  // namespace

void WriteTreeViews(const std::filesystem::path& run_dir, std::span<const TreeView> views, std::span<const Image> ids) {
  std::string text = std::string(kTreeViewsHeader) + "\n";
  char row[512];
  for (size_t k = 0; k < views.size(); ++k) {
    const TreeView& v = views[k];
    const Eigen::Quaterniond q(v.world_from_camera.rotation);
    const Eigen::Vector3d& t = v.world_from_camera.translation;
    std::snprintf(row, sizeof(row), "%d,%d,%s,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f\n", v.view, v.tree, v.side.c_str(), t.x(), t.y(),
                  t.z(), q.x(), q.y(), q.z(), q.w());
    text += row;
    WriteFileAtomic(PathOf(run_dir, files::kTrueTreeViewIds, v.view), EncodePng(ids[k]));
  }
  WriteRecordingFile(run_dir, files::kTrueTreeViews, text);
}

std::vector<TreeView> ReadTreeViews(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kTrueTreeViews);
  std::vector<TreeView> out;
  if (!std::filesystem::exists(file)) return out;
  ForEachCsvRow(ReadFile(file), file.string(), kTreeViewsHeader, [&](const std::string& row, int line) {
    TreeView v;
    char side[16] = {};
    double x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 1;
    if (std::sscanf(row.c_str(), "%d,%d,%15[a-z],%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v.view, &v.tree, side, &x, &y, &z, &qx, &qy, &qz,
                    &qw) != 10 ||
        v.view < 0 || !std::isfinite(x + y + z + qx + qy + qz + qw)) {
      throw InputError(
          Problem{file.string(), line, 0, "", std::string("expected ") + kTreeViewsHeader + " (a view ≥ 0, finite numbers)"});
    }
    const Eigen::Quaterniond q(qw, qx, qy, qz);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw InputError(Problem{file.string(), line, 0, "", "the rotation qx, qy, qz, qw is not a unit quaternion"});
    }
    v.side = side;
    v.world_from_camera = Rigid3d(q.normalized(), Eigen::Vector3d(x, y, z));
    out.push_back(v);
  });
  return out;
}

Image ReadTreeViewIds(const std::filesystem::path& run_dir, const TreeView& view, int width, int height) {
  const std::filesystem::path file = PathOf(run_dir, files::kTrueTreeViewIds, view.view);
  Image image = ReadPng(file);
  if (image.width != width || image.height != height || image.channels != 4 || image.bit_depth != 8) {
    throw InputError(
        Problem{file.string(), 0, 0, "",
                "expected " + std::to_string(width) + "×" + std::to_string(height) + " RGBA8, as camera/intrinsics.yaml says"});
  }
  return image;
}

}  // namespace grove::core
