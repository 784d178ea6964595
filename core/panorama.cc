#include "core/panorama.h"

#include <yaml-cpp/yaml.h>

#include "core/file_io.h"

namespace grove::core {

void PanoramaView::Visit(FieldVisitor& v) {
  v.Choice("projection", projection);
  v.Real("px_per_m", px_per_m, 1e-3, 1e6);
  v.Real("depth_m", depth_m, 1e-3, 1e6);
  v.Real("x0_m", x0_m, -1e7, 1e7);
  v.Real("y0_m", y0_m, -1e7, 1e7);
  v.Integer("width", width, 1, 1 << 20);
  v.Integer("height", height, 1, 1 << 16);
  v.Section("world_from_view", [&](FieldVisitor& p) {
    Eigen::Vector3d& t = world_from_view.translation;
    Eigen::Quaterniond& q = world_from_view.rotation;
    p.Real("tx", t.x(), -1e7, 1e7);
    p.Real("ty", t.y(), -1e7, 1e7);
    p.Real("tz", t.z(), -1e7, 1e7);
    p.Real("qx", q.x(), -1.0, 1.0);
    p.Real("qy", q.y(), -1.0, 1.0);
    p.Real("qz", q.z(), -1.0, 1.0);
    p.Real("qw", q.w(), -1.0, 1.0);
    p.Require(!p.Reading() || q.norm() > 1e-6, "qw", "the rotation qx, qy, qz, qw is zero; allowed: a unit quaternion");
    if (p.Reading()) q.normalize();
  });
}

std::optional<Eigen::Vector2d> PanoramaView::Project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d p = world_from_view.Inverse() * world;
  if (pushbroom() && !(p.z() > 1e-9)) return std::nullopt;
  const double y = pushbroom() ? p.y() * depth_m / p.z() : p.y();
  return Eigen::Vector2d((p.x() - x0_m) * px_per_m - 0.5, (y - y0_m) * px_per_m - 0.5);
}

std::string PanoramaYaml(const PanoramaView& view) {
  PanoramaView copy = view;
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  YamlWriter writer(&out);
  copy.Visit(writer);
  out << YAML::EndMap;
  return "# The true panorama of the canopy face (core/panorama.h): view point (x, y, z) at pixel\n"
         "# u = (x - x0_m) px_per_m - 0.5, v = (y - y0_m) px_per_m - 0.5 (orthographic)\n"
         "# or v = (y depth_m / z - y0_m) px_per_m - 0.5 (pushbroom).\n" +
         std::string(out.c_str()) + "\n";
}

PanoramaView ParsePanoramaYaml(const std::string& text, const std::string& file) {
  const YAML::Node root = LoadYaml(text, file);
  if (!root.IsMap()) throw InputError(Problem{file, 1, 1, "", "expected a mapping of the panorama's fields"});
  std::vector<Problem> problems;
  PanoramaView view;
  YamlReader reader(root, file, "", &problems);
  view.Visit(reader);
  reader.ReportUnknownKeys();
  if (!problems.empty()) throw InputError(std::move(problems));
  return view;
}

}  // namespace grove::core
