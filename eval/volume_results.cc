#include "eval/volume_results.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <cmath>

#include "core/csv.h"
#include "core/error.h"
#include "core/config.h"
#include "eval/json_text.h"

namespace grove::eval {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void Refuse(const std::string& file, int line, const std::string& key, const std::string& why) {
  throw core::InputError(core::Problem{file, line, 0, key, why});
}

bool IsVolume(const std::string& name) {
  return name.size() > 3 && name.compare(name.size() - 3, 3, "_m3") == 0 && name.rfind("true_", 0) != 0;
}

// A tree's volume or height, within what a tree can be.
double Volume(double v, const std::string& file, int line, const std::string& key) {
  if (!(v >= 0 && v <= 1e6)) Refuse(file, line, key, "a tree's volume is from 0 to 1e6 m³, got " + core::FormatReal(v));
  return v;
}

double Height(double v, const std::string& file, int line, const std::string& key) {
  if (!(v >= 0 && v <= 1000)) Refuse(file, line, key, "a tree's height is from 0 to 1000 m, got " + core::FormatReal(v));
  return v;
}

int TreeNumber(double v, const std::string& file, int line, const std::string& key) {
  if (v != std::floor(v) || v < 0 || v > 1e9) Refuse(file, line, key, "needs a tree number (a whole number from 0)");
  return static_cast<int>(v);
}

TreeEstimates ParseCsvVolumes(const std::string& text, const std::string& file) {
  core::CsvTable table = core::ParseCsv(text, file);
  for (std::string& name : table.header) name = core::CsvName(name);
  core::RefuseRepeatedColumns(table, file);  // after matching them ignoring case
  const auto column = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (const auto c = table.Column(n)) return c;
    return std::optional<size_t>();
  };
  const auto x = column({"x_m", "x"}), y = column({"y_m", "y"}), tree = column({"tree"}), height = column({"height_m"});
  if (x.has_value() != y.has_value()) Refuse(file, 1, "", "the header names one of x_m and y_m: a position needs both");
  if (!x && !tree) Refuse(file, 1, "", "the header names neither x_m and y_m (the grove's ENU frame, m) nor tree");
  TreeEstimates out;
  std::vector<size_t> volumes;
  for (size_t c = 0; c < table.header.size(); ++c) {
    if (IsVolume(table.header[c])) volumes.push_back(c), out.columns.push_back(table.header[c]);
  }
  if (volumes.empty()) Refuse(file, 1, "", "the header names no volume column (a name ending _m3, as volume_m3)");
  const auto blank = [&](size_t r, size_t c) { return core::CsvTrimmed(table.rows[r][c]).empty(); };
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const int line = table.lines[r];
    TreeEstimate e;
    e.where = "line " + std::to_string(line);
    if (x && !(blank(r, *x) && blank(r, *y))) {
      e.xy = Eigen::Vector2d(core::CsvNumber(table, r, *x, file), core::CsvNumber(table, r, *y, file));
    } else if (tree && !blank(r, *tree)) {
      e.tree = TreeNumber(core::CsvNumber(table, r, *tree, file), file, line, "tree");
    } else {
      Refuse(file, line, "", "the row has neither a position (x_m, y_m) nor a tree");
    }
    for (size_t c : volumes) {
      if (!blank(r, c)) e.volume_m3[table.header[c]] = Volume(core::CsvNumber(table, r, c, file), file, line, table.header[c]);
    }
    if (e.volume_m3.empty()) Refuse(file, line, "", "the row estimates no volume");
    if (height && !blank(r, *height)) e.height_m = Height(core::CsvNumber(table, r, *height, file), file, line, "height_m");
    out.trees.push_back(std::move(e));
  }
  if (out.trees.empty()) Refuse(file, 0, "", "holds no estimate: a tree a row after the header");
  return out;
}

double Finite(const Json& v, const std::string& file, const std::string& path) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) Refuse(file, 0, path, "needs a finite number, got " + v.dump());
  return v.get<double>();
}

// A position's longitude and latitude at `path`: [lon, lat] or [lon, lat, alt].
Eigen::Vector2d LonLat(const Json& p, const std::string& file, const std::string& path) {
  if (!p.is_array() || p.size() < 2 || p.size() > 3) Refuse(file, 0, path, "needs a position [longitude, latitude]");
  const double lon = Finite(p[0], file, path + "[0]"), lat = Finite(p[1], file, path + "[1]");
  if (p.size() == 3) Finite(p[2], file, path + "[2]");  // an altitude, not used
  if (std::abs(lon) > 180) Refuse(file, 0, path + "[0]", "a longitude is from -180 to 180°");
  if (std::abs(lat) > 90) Refuse(file, 0, path + "[1]", "a latitude is from -90 to 90°");
  return {lon, lat};
}

TreeEstimates ParseGeoJsonVolumes(const std::string& text, const std::string& file, const core::LocalFrame& frame) {
  const Json root = ParseJson(text, file, "a GeoJSON FeatureCollection of points has 5");
  if (!root.is_object() || root.value("type", Json()) != "FeatureCollection" || !root.contains("features") ||
      !root["features"].is_array()) {
    Refuse(file, 0, "", "not a GeoJSON FeatureCollection (an object with type \"FeatureCollection\" and features)");
  }
  const auto to_grove = [&](const Eigen::Vector2d& lon_lat) {
    const Eigen::Vector3d p = frame.ToEnu(core::Geodetic{lon_lat.y(), lon_lat.x(), frame.origin().alt_m});
    return Eigen::Vector2d(p.x(), p.y());
  };
  TreeEstimates out;
  const Json& features = root["features"];
  for (size_t i = 0; i < features.size(); ++i) {
    const std::string at = "features[" + std::to_string(i) + "]";
    const Json& f = features[i];
    if (!f.is_object() || f.value("type", Json()) != "Feature") Refuse(file, 0, at, "needs a GeoJSON Feature");
    TreeEstimate e;
    e.where = at;
    std::map<std::string, const Json*> properties;
    if (f.contains("properties") && f["properties"].is_object()) {
      for (const auto& [key, value] : f["properties"].items()) {
        if (!properties.emplace(core::CsvName(key), &value).second)
          Refuse(file, 0, at + ".properties", "names '" + core::CsvName(key) + "' twice (names are matched ignoring case)");
      }
    }
    const Json& g = f.contains("geometry") ? f["geometry"] : Json();
    if (g.is_object()) {
      const Json& t = g.contains("type") ? g["type"] : Json();
      if (!t.is_string()) Refuse(file, 0, at + ".geometry.type", "needs a geometry type, as \"Point\", got " + t.dump());
      const std::string type = t.get<std::string>();
      const std::string path = at + ".geometry.coordinates";
      const Json& c = g.contains("coordinates") ? g["coordinates"] : Json();
      if (type == "Point") {
        e.xy = to_grove(LonLat(c, file, path));
      } else if (type == "Polygon") {
        if (!c.is_array() || c.empty() || !c[0].is_array() || c[0].size() < 4) {
          Refuse(file, 0, path, "a Polygon needs an outer ring of four positions or more");
        }
        if (c[0].front() != c[0].back()) Refuse(file, 0, path + "[0]", "a Polygon's ring closes on its first position");
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        const size_t n = c[0].size() - 1;  // the closing position is the first again
        for (size_t k = 0; k < n; ++k) sum += to_grove(LonLat(c[0][k], file, path + "[0][" + std::to_string(k) + "]"));
        e.xy = sum / static_cast<double>(n);
      } else {
        Refuse(file, 0, at + ".geometry.type", "places a tree by a Point or a Polygon, not '" + type + "'");
      }
    } else if (const auto t = properties.find("tree"); t != properties.end() && !t->second->is_null()) {
      e.tree = TreeNumber(Finite(*t->second, file, at + ".properties.tree"), file, 0, at + ".properties.tree");
    } else {
      Refuse(file, 0, at, "has neither a geometry nor a tree property");
    }
    for (const auto& [key, value] : properties) {
      const std::string path = at + ".properties." + key;
      if (IsVolume(key) && !value->is_null()) {
        e.volume_m3[key] = Volume(Finite(*value, file, path), file, 0, path);
        if (std::find(out.columns.begin(), out.columns.end(), key) == out.columns.end()) out.columns.push_back(key);
      } else if (key == "height_m" && !value->is_null()) {
        e.height_m = Height(Finite(*value, file, path), file, 0, path);
      }
    }
    if (e.volume_m3.empty()) Refuse(file, 0, at + ".properties", "estimates no volume (a number named ending _m3)");
    out.trees.push_back(std::move(e));
  }
  if (out.trees.empty()) Refuse(file, 0, "features", "holds no estimate: a tree a feature");
  return out;
}

}  // namespace

TreeEstimates ParseTreeVolumes(const std::string& text, const std::string& file, const core::LocalFrame& frame) {
  std::string ext = std::filesystem::path(file).extension().string();
  ext = core::CsvName(ext);
  if (ext == ".csv") return ParseCsvVolumes(text, file);
  if (ext == ".geojson" || ext == ".json") return ParseGeoJsonVolumes(text, file, frame);
  Refuse(file, 0, "", "tree volumes are read from .csv or .geojson, not '" + ext + "'");
}

}  // namespace grove::eval
