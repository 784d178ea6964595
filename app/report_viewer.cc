#include "app/report_viewer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include "app/report_document.h"
#include "core/csv.h"
#include "core/data_dir.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/ids.h"
#include "core/statistics.h"
#include "core/recording.h"
#include "core/tum.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxPoints = 200000;                      // a layer's points at most: every k-th beyond
constexpr std::uintmax_t kMaxGlbBytes = 64u << 20;         // a larger glb is left out of the page
constexpr const char* kBundle = "viewer/grove-viewer.js";  // in the program's data (core/data_dir.h) and in the report

// Distinct colours away from the grove's own (leaf greens, fruit orange, soil browns).
constexpr const char* kPalette[] = {"#4363d8", "#e6194b", "#911eb4", "#42d4f4", "#f032e6",
                                    "#ffe119", "#000075", "#dcbeff", "#800000", "#469990"};
constexpr size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
// The reconstruction methods', the first (shown at first) yellow.
constexpr const char* kMethodPalette[] = {"#ffe119", "#f032e6", "#42d4f4", "#000075", "#dcbeff",
                                          "#800000", "#469990", "#e6194b", "#911eb4", "#4363d8"};

struct Group {
  std::string label, colour;
};

// One layer of the view, in the world frame (Z-up).
struct Layer {
  std::string id, label;
  bool path = false;  // a line through the points (else a cloud)
  bool visible = true;
  double size_m = 0.03;
  std::string colour;
  std::vector<double> xyz;
  std::vector<Group> groups;  // with `group`: a colour per point
  std::vector<int> group;
};

// What can be shown of a run, and whence.
struct Source {
  std::string what;  // in words
  core::RecordingFile file;
};

// A JavaScript string literal ("<" escaped, so that no text ends a script).
std::string JsString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\', out += c;
    } else if (c == '<' || static_cast<unsigned char>(c) < 0x20) {
      char code[8];
      std::snprintf(code, sizeof(code), "\\u%04x", static_cast<unsigned char>(c));
      out += code;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Millimetres, without trailing zeros: 1.3, -0.012, 0.
void AppendNumber(double x, std::string* out) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", x);
  std::string_view s(text);
  if (s.find('.') != std::string_view::npos) {
    while (s.back() == '0') s.remove_suffix(1);
    if (s.back() == '.') s.remove_suffix(1);
  }
  *out += s == "-0" ? "0" : s;
}

std::string Base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

double ParseNumber(std::string_view field, const fs::path& file, int line) {
  const std::string text(field);
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    throw core::InputError(core::Problem{file.string(), line, 0, "", "'" + text + "' is not a number"});
  }
  return x;
}

// Every k-th point where there are more than kMaxPoints; says so in the label.
void Thin(Layer* layer) {
  const size_t n = layer->xyz.size() / 3;
  if (n <= kMaxPoints) return;
  const size_t k = (n + kMaxPoints - 1) / kMaxPoints;
  std::vector<double> xyz;
  std::vector<int> group;
  for (size_t i = 0; i < n; i += k) {
    xyz.insert(xyz.end(), layer->xyz.begin() + static_cast<std::ptrdiff_t>(3 * i),
               layer->xyz.begin() + static_cast<std::ptrdiff_t>(3 * i + 3));
    if (!layer->group.empty()) group.push_back(layer->group[i]);
  }
  layer->xyz = std::move(xyz);
  layer->group = std::move(group);
  layer->label += ", one in " + std::to_string(k) + " shown";
}

std::string Count(size_t n, const char* what) {
  return std::to_string(n) + " " + what;
}

// The clean LADAR returns in the world, coloured by the tree (or ground, occluder) they hit.
Layer LadarCleanLayer(const fs::path& run) {
  Layer layer{"ladar_clean", "", false, true, 0.05, "", {}, {}, {}};
  std::vector<std::uint32_t> ids;
  for (const core::CleanBeam& b : core::ReadCleanBeams(run)) {
    if (b.id == 0) continue;  // no return
    const Eigen::Vector3d hit = b.origin + b.range_m * b.direction;
    layer.xyz.insert(layer.xyz.end(), {hit.x(), hit.y(), hit.z()});
    ids.push_back(b.id);
  }
  // ground, then the trees by number, then the occluders
  std::map<std::pair<int, std::uint32_t>, int> groups;
  const auto key = [](std::uint32_t id) -> std::pair<int, std::uint32_t> {
    if (core::IsCanopyId(id)) return {1, core::TreeOfId(id)};
    if (core::ClassOfId(id) == core::IdClass::kGround) return {0, 0};
    return {2, 0};
  };
  for (std::uint32_t id : ids) groups.emplace(key(id), 0);
  size_t tree = 0;
  for (auto& [k, index] : groups) {
    index = static_cast<int>(layer.groups.size());
    if (k.first == 0) layer.groups.push_back({"ground", "#8a8a8a"});
    if (k.first == 1) layer.groups.push_back({"tree " + std::to_string(k.second), kPalette[tree++ % kPaletteSize]});
    if (k.first == 2) layer.groups.push_back({"occluder", "#202020"});
  }
  for (std::uint32_t id : ids) layer.group.push_back(groups[key(id)]);
  layer.label = "LADAR returns, by what they hit (" + Count(ids.size(), "returns") + ")";
  return layer;
}

// ladar/points.ply (binary little-endian: float x y z, …, int canopy): the measured cloud,
// coloured by the volumetry's canopy.
Layer LadarCloudLayer(const fs::path& file, bool visible) {
  const std::string bytes = core::ReadFile(file);
  const auto bad = [&](const std::string& message) { return core::InputError(core::Problem{file.string(), 0, 0, "", message}); };
  const size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos) throw bad("not a PLY file");
  if (bytes.find("format binary_little_endian 1.0\n") > end) throw bad("not a binary little-endian PLY");
  const std::map<std::string, size_t> sizes = {
      {"char", 1}, {"uchar", 1}, {"short", 2}, {"ushort", 2}, {"int", 4},   {"uint", 4},   {"float", 4},   {"double", 8},
      {"int8", 1}, {"uint8", 1}, {"int16", 2}, {"uint16", 2}, {"int32", 4}, {"uint32", 4}, {"float32", 4}, {"float64", 8}};
  size_t vertices = 0, stride = 0, x = 0, canopy = std::string::npos;
  std::map<std::string, std::pair<std::string, size_t>> properties;  // name -> type, offset
  core::LineCursor lines(std::string_view(bytes).substr(0, end));
  std::string_view line;
  bool in_vertex = false;
  int elements = 0;
  while (lines.Next(&line)) {
    const std::string l(line);
    char a[64] = {}, b[64] = {}, c[64] = {};
    const int n = std::sscanf(l.c_str(), "%63s %63s %63s", a, b, c);
    if (n >= 3 && std::strcmp(a, "element") == 0) {
      in_vertex = std::strcmp(b, "vertex") == 0;
      if (in_vertex != (elements++ == 0)) throw bad("its vertices are not its first element");
      if (in_vertex) vertices = std::strtoul(c, nullptr, 10);
    } else if (n >= 3 && std::strcmp(a, "property") == 0 && in_vertex) {
      const auto size = sizes.find(b);
      if (size == sizes.end()) throw bad(std::string("has a vertex property of type ") + b);
      properties[c] = {b, stride};
      stride += size->second;
    }
  }
  for (const char* axis : {"x", "y", "z"}) {
    const auto it = properties.find(axis);
    if (it == properties.end() || it->second.first.rfind("float", 0) != 0 || it->second.first == "float64") {
      throw bad(std::string("has no float vertex property ") + axis);
    }
  }
  x = properties["x"].second;
  if (properties["y"].second != x + 4 || properties["z"].second != x + 8) throw bad("x, y, z are not consecutive");
  if (const auto it = properties.find("canopy");
      it != properties.end() && it->second.first.find("int") != std::string::npos && sizes.at(it->second.first) == 4) {
    canopy = it->second.second;
  }
  const size_t data = end + std::strlen("end_header\n");
  if (bytes.size() < data + vertices * stride) throw bad("is shorter than its header says");
  Layer layer{"ladar_cloud", "", false, visible, 0.05, "#4363d8", {}, {}, {}};
  std::map<std::int32_t, int> groups;  // canopy -> group
  std::vector<std::int32_t> canopies;
  for (size_t v = 0; v < vertices; ++v) {
    const char* p = bytes.data() + data + v * stride;
    float xyz[3];
    std::memcpy(xyz, p + x, sizeof(xyz));
    layer.xyz.insert(layer.xyz.end(), {xyz[0], xyz[1], xyz[2]});
    if (canopy != std::string::npos) {
      std::int32_t c = 0;
      std::memcpy(&c, p + canopy, sizeof(c));
      canopies.push_back(c < 0 ? -1 : c);
      groups.emplace(canopies.back(), 0);
    }
  }
  for (auto& [c, index] : groups) {
    index = static_cast<int>(layer.groups.size());
    layer.groups.push_back(c < 0 ? Group{"no canopy", "#8a8a8a"}
                                 : Group{"canopy " + std::to_string(c), kPalette[static_cast<size_t>(c) % kPaletteSize]});
  }
  for (std::int32_t c : canopies) layer.group.push_back(groups[c]);
  layer.label = std::string("LADAR cloud as measured, by the volumetry's canopy (") + Count(vertices, "points") + ")";
  if (canopy == std::string::npos) layer.label = "LADAR cloud as measured (" + Count(vertices, "points") + ")";
  return layer;
}

// Each method's reconstructed points, and their true positions (one layer for all methods); the
// method with the lowest median error is the one shown at first.
std::vector<Layer> ReconLayers(const fs::path& file) {
  std::vector<Layer> layers;
  std::map<std::string, size_t> by_method;
  std::vector<std::vector<double>> errors;  // by layer
  Layer truth{"recon_truth", "", false, false, 0.02, "#ffffff", {}, {}, {}};
  std::set<std::string> seen;  // the true points, once each
  std::string key;
  const core::CsvTable table = core::ReadCsv(file);
  std::vector<size_t> at;  // the columns below, by the header's names
  for (const char* name : {"method", "x_m", "y_m", "z_m", "true_x_m", "true_y_m", "true_z_m", "error_m"}) {
    const std::optional<size_t> c = table.Column(name);
    if (!c) throw core::InputError(core::Problem{file.string(), 1, 0, "", std::string("has no column ") + name});
    at.push_back(*c);
  }
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto f = [&](size_t k) -> const std::string& { return table.rows[r][at[k]]; };
    const auto number = [&](size_t k) { return ParseNumber(f(k), file, table.lines[r]); };
    auto it = by_method.find(f(0));
    if (it == by_method.end()) {
      const size_t n = layers.size();
      it = by_method.emplace(f(0), n).first;
      layers.push_back(Layer{"recon_" + f(0), f(0), false, false, 0.02, kMethodPalette[n % kPaletteSize], {}, {}, {}});
      errors.emplace_back();
    }
    errors[it->second].push_back(number(7));
    for (size_t k = 1; k <= 3; ++k) layers[it->second].xyz.push_back(number(k));
    key.assign(f(4)).append(",").append(f(5)).append(",").append(f(6));
    if (seen.insert(key).second) {
      for (size_t k = 4; k <= 6; ++k) truth.xyz.push_back(number(k));
    }
  }
  size_t best = 0;
  for (size_t i = 1; i < layers.size(); ++i) {
    if (core::Median(errors[i]) < core::Median(errors[best])) best = i;
  }
  if (!layers.empty()) layers[best].visible = true;
  for (Layer& l : layers) {
    l.label = "reconstructed: " + l.label + " (" + Count(l.xyz.size() / 3, "points") + ")";
    Thin(&l);
  }
  if (!layers.empty()) {
    truth.label = "true positions of the reconstructed points (" + Count(truth.xyz.size() / 3, "points") + ")";
    Thin(&truth);
    layers.push_back(std::move(truth));
  }
  return layers;
}

Layer PathLayer(const fs::path& run, const core::RecordingFile& file, const std::string& id, const std::string& what,
                const char* colour) {
  Layer layer{id, "", true, true, 0.05, colour, {}, {}, {}};
  const std::vector<core::StampedPose> poses = core::ReadPoses(run, file);
  for (const core::StampedPose& p : poses) {
    for (int k = 0; k < 3; ++k) layer.xyz.push_back(p.pose.translation[k]);
  }
  layer.label = what + " (" + Count(poses.size(), "poses") + ")";
  Thin(&layer);
  return layer;
}

void AppendLayer(const Layer& l, std::string* js) {
  *js += "{id:" + JsString(l.id) + ",label:" + JsString(l.label) + ",kind:" + (l.path ? "\"path\"" : "\"points\"") +
         ",visible:" + (l.visible ? "true" : "false") + ",size:";
  AppendNumber(l.size_m, js);
  if (!l.colour.empty()) *js += ",colour:" + JsString(l.colour);
  if (!l.groups.empty()) {
    *js += ",\ngroups:[";
    for (size_t g = 0; g < l.groups.size(); ++g) {
      *js +=
          (g ? "," : "") + std::string("{label:") + JsString(l.groups[g].label) + ",colour:" + JsString(l.groups[g].colour) + "}";
    }
    *js += "],\ngroup:[";
    for (size_t i = 0; i < l.group.size(); ++i) {
      if (i) *js += i % 64 == 0 ? ",\n" : ",";
      *js += std::to_string(l.group[i]);
    }
    *js += "]";
  }
  *js += ",\npositions:[";
  for (size_t i = 0; i < l.xyz.size(); ++i) {
    if (i) *js += i % 24 == 0 ? ",\n" : ",";
    AppendNumber(l.xyz[i], js);
  }
  *js += "]}";
}

// One run's view: writes its data script and returns its HTML (without the viewer's script).
std::string RunView(const fs::path& run, const fs::path& out_dir, int number, bool viewer_built) {
  const std::string heading = "<h3>The grove in 3-D</h3>\n";
  if (!viewer_built) {
    return heading +
           "<p>The 3-D view needs three.js: run <code>scripts/install-deps.sh</code>, build grove again "
           "(<code>cmake --build build</code>) and make the report again.</p>\n";
  }
  std::vector<Layer> layers;
  std::vector<std::string> shown, absent;
  std::string glb;
  const auto note = [](const Source& s, const std::string& why) {
    return HtmlText(s.what) + " (<code>" + HtmlText(std::string(s.file.path)) + "</code>" +
           (why.empty() ? "" : ": " + HtmlText(why)) + ")";
  };
  // Reads one layer's file; a file that is not there or not readable is a layer absent.
  const auto add = [&](const Source& s, const std::function<void(const fs::path&)>& read) {
    const fs::path file = core::PathOf(run, s.file);
    if (!fs::exists(file)) {
      absent.push_back(note(s, ""));
      return;
    }
    try {
      read(file);
      shown.push_back(note(s, ""));
    } catch (const std::exception& e) {
      absent.push_back(note(s, e.what()));
    }
  };
  namespace files = core::files;
  add({"the grove", files::kTrueGrove}, [&](const fs::path& file) {
    const std::uintmax_t size = fs::file_size(file);
    if (size > kMaxGlbBytes) {
      throw std::runtime_error(std::to_string(size >> 20) + " MB, more than the " + std::to_string(kMaxGlbBytes >> 20) +
                               " MB the page holds");
    }
    glb = Base64(core::ReadFile(file));
  });
  add({"the LADAR returns by what they hit", files::kTrueLadarClean},
      [&](const fs::path&) { layers.push_back(LadarCleanLayer(run)); });
  const bool clean = !layers.empty();
  add({"the LADAR cloud as measured, by canopy", files::kLadarPoints},
      [&](const fs::path& file) { layers.push_back(LadarCloudLayer(file, !clean)); });
  add({"the reconstructed points", files::kReconVertices}, [&](const fs::path& file) {
    for (Layer& l : ReconLayers(file)) layers.push_back(std::move(l));
  });
  struct PathSource {
    Source source;
    const char *id, *label, *colour;
  };
  const PathSource paths[] = {
      {{"the camera path", files::kTrueCameraPoses}, "camera_path", "camera path", "#e6194b"},
      {{"the arm camera's path", files::kTrueArmCameraPath}, "arm_camera_path", "arm camera's path", "#f032e6"},
      {{"the vehicle path", files::kTrueVehiclePath}, "vehicle_path", "vehicle path", "#202020"},
      {{"the LADAR's path", files::kTrueLadarPoses}, "ladar_path", "LADAR's path", "#4363d8"},
  };
  for (const PathSource& p : paths) {
    add(p.source, [&](const fs::path&) { layers.push_back(PathLayer(run, p.source.file, p.id, p.label, p.colour)); });
  }
  const auto list = [](const std::vector<std::string>& items) {
    std::string text;
    for (size_t i = 0; i < items.size(); ++i) text += (i ? "; " : "") + items[i];
    return text;
  };
  if (glb.empty() && layers.empty())
    return heading + "<p>No 3-D view: this folder holds none of its layers: " + list(absent) + ".</p>\n";

  const std::string key = "run-" + std::to_string(number), data = "viewer/" + key + ".data.js";
  std::string js = "// The 3-D view's data of " + run.string() +
                   ", made by grove report (app/report_viewer.cc):\n"
                   "// world frame (x east, y north, z up), metres; read by viewer/grove-viewer.js.\n"
                   "(window.groveViewerData = window.groveViewerData || {})[" +
                   JsString(key) + "] = {\ntitle:" + JsString(run.string()) + ",\nlayers:[";
  for (size_t i = 0; i < layers.size(); ++i) {
    js += i ? ",\n" : "\n";
    AppendLayer(layers[i], &js);
  }
  js += "],\nglb:" + (glb.empty() ? std::string("null") : "\"" + glb + "\"") + "};\n";
  core::WriteFileAtomic(out_dir / data, js);

  // The still `grove figures` draws of the grove: what a screenshot or a print shows before (or
  // without) the live view.
  std::string poster;
  if (const fs::path still = run / "figures" / "grove_overview.png"; fs::is_regular_file(still)) {
    poster = "<img class=\"gv-poster\" style=\"display: block; max-width: 100%\" src=\"" +
             HtmlText(fs::relative(fs::absolute(still), out_dir).generic_string()) +
             "\" alt=\"the grove and the sensors' paths, from above at an angle (figures/grove_overview.png)\">";
  }
  std::string html = heading + "<div class=\"grove-viewer\" data-key=\"" + key + "\" data-src=\"" + data + "\">" + poster +
                     "<p class=\"gv-status\">The 3-D view needs JavaScript.</p></div>\n<p>Layers: " + list(shown) + ".";
  if (!absent.empty()) html += " Not in this folder: " + list(absent) + ".";
  return html + " The grove is the run's glTF as it is; the rest is in the world's frame (x east, y north, z up).</p>\n";
}

}  // namespace

std::vector<std::string> WriteRunViewers(const std::vector<fs::path>& folders, const fs::path& out_dir) {
  const fs::path bundle = core::DataDir() / kBundle;
  const bool built = fs::exists(bundle);
  std::vector<std::string> html(folders.size());
  int runs = 0;
  size_t last = folders.size();
  for (size_t i = 0; i < folders.size(); ++i) {
    if (fs::exists(folders[i] / "summary.csv")) continue;  // a sweep
    html[i] = RunView(folders[i], out_dir, ++runs, built);
    if (html[i].find("class=\"grove-viewer\"") != std::string::npos) last = i;
  }
  if (last < folders.size()) {  // at least one view: the viewer after the last
    core::WriteFileAtomic(out_dir / kBundle, core::ReadFile(bundle));
    html[last] += std::string("<script src=\"") + kBundle + "\"></script>\n";
  }
  return html;
}

}  // namespace grove::app
