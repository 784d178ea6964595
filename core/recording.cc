#include "core/recording.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/config.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"

namespace grove::core {

std::vector<LadarBeam> LoadLadarScans(const std::filesystem::path& file) {
  return ParseLadarScans(ReadFile(file), file.string());
}

std::vector<LadarBeam> ParseLadarScans(const std::string& text, const std::string& file) {
  std::vector<LadarBeam> beams;
  size_t start = text.find('\n');
  const std::string header = text.substr(0, start);
  const bool with_elevation = header.find("elevation_rad") != std::string::npos;
  if (header.rfind("t_s,scan,beam,angle_rad,range_m", 0) != 0) {
    throw InputError(Problem{file, 1, 1, "", "expected the header t_s,scan,beam,angle_rad,range_m[,elevation_rad]"});
  }
  for (int line = 2; start != std::string::npos && start + 1 < text.size(); ++line) {
    const size_t end = text.find('\n', start + 1);
    const std::string row = text.substr(start + 1, end == std::string::npos ? std::string::npos : end - start - 1);
    start = end;
    if (row.empty()) continue;
    LadarBeam b;
    int used = 0;
    const int fields = std::sscanf(row.c_str(), "%lf,%d,%d,%lf,%lf%n", &b.t_s, &b.scan, &b.beam, &b.angle_rad, &b.range_m, &used);
    bool ok = fields == 5;
    if (ok && with_elevation) ok = std::sscanf(row.c_str() + used, ",%lf", &b.elevation_rad) == 1;
    ok = ok && std::isfinite(b.t_s) && std::isfinite(b.angle_rad) && std::isfinite(b.elevation_rad) && b.scan >= 0 &&
         b.beam >= 0 && std::isfinite(b.range_m) && b.range_m >= 0;
    if (!ok) {
      throw InputError(Problem{file, line, 1, "", "malformed row '" + row + "'"});
    }
    beams.push_back(b);
  }
  return beams;
}

std::string IntrinsicsYaml(const CameraModel& m) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << "pinhole with Bouguet (OpenCV) distortion";
  out << YAML::Key << "width" << YAML::Value << m.width << YAML::Key << "height" << YAML::Value << m.height;
  for (const auto& [key, value] : {std::pair{"fx", m.fx}, {"fy", m.fy}, {"cx", m.cx}, {"cy", m.cy}, {"skew", m.skew}}) {
    out << YAML::Key << key << YAML::Value << FormatReal(value);
  }
  out << YAML::Key << "distortion" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double k : m.distortion) out << FormatReal(k);
  out << YAML::EndSeq << YAML::Comment("k1 k2 p1 p2 k3");
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {

// The number a YAML node holds; InputError "missing or not a number" naming `key` otherwise.
double YamlNumber(const YAML::Node& v, const std::string& key, const std::string& file) {
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(Problem{file, v.IsDefined() ? v.Mark().line + 1 : 0, 0, key, "missing or not a number"});
  }
}

}  // namespace

std::string PoseUncertaintyYaml(const PoseUncertainty& sigma) {
  return "# sigma per axis of the per-frame error of camera/poses.tum, as the robot states it\n"
         "position_sigma_m: " +
         FormatReal(sigma.position_m) + "\nrotation_sigma_deg: " + FormatReal(sigma.rotation_deg) + "\n";
}

PoseUncertainty ParsePoseUncertainty(const std::string& text, const std::string& file) {
  const YAML::Node n = LoadYaml(text, file);
  if (!n.IsMap()) throw InputError(Problem{file, 1, 1, "", "expected a map of position_sigma_m, rotation_sigma_deg"});
  auto sigma = [&](const char* key, double most) {
    const double x = YamlNumber(n[key], key, file);
    if (!(x >= 0 && x <= most)) {
      throw InputError(Problem{file, n[key].Mark().line + 1, 0, key, "must be a finite number in [0, " + FormatReal(most) + "]"});
    }
    return x;
  };
  return PoseUncertainty{sigma("position_sigma_m", 1.0), sigma("rotation_sigma_deg", 90.0)};
}

CameraModel ReadIntrinsics(const std::filesystem::path& file) {
  return ParseIntrinsics(ReadFile(file), file.string());
}

CameraModel ParseIntrinsics(const std::string& text, const std::string& file) {
  const YAML::Node n = LoadYaml(text, file);
  if (!n.IsMap()) throw InputError(Problem{file, 1, 1, "", "expected a map of width, height, fx, fy, cx, cy, skew, distortion"});
  CameraModel m;
  auto finite = [&](const YAML::Node& v, const std::string& key) {
    const double x = YamlNumber(v, key, file);
    if (!std::isfinite(x)) throw InputError(Problem{file, v.Mark().line + 1, 0, key, "must be a finite number"});
    return x;
  };
  auto number = [&](const char* key) { return finite(n[key], key); };
  // Image sides in pixels, and focal lengths: positive, and small enough for an int image.
  auto side = [&](const char* key) {
    const double x = number(key);
    if (!(x >= 1 && x <= 100000) || x != std::floor(x)) {
      throw InputError(Problem{file, n[key].Mark().line + 1, 0, key, "must be a whole number of pixels in [1, 100000]"});
    }
    return static_cast<int>(x);
  };
  m.width = side("width");
  m.height = side("height");
  m.fx = number("fx");
  m.fy = number("fy");
  m.cx = number("cx");
  m.cy = number("cy");
  m.skew = number("skew");
  const YAML::Node k = n["distortion"];
  if (!k.IsSequence() || k.size() != 5) {
    throw InputError(Problem{file, 0, 0, "distortion", "expected a list of five: k1 k2 p1 p2 k3"});
  }
  for (int i = 0; i < 5; ++i) m.distortion[i] = finite(k[i], "distortion[" + std::to_string(i) + "]");
  if (!(m.fx > 0) || !(m.fy > 0)) {
    throw InputError(Problem{file, 0, 0, m.fx > 0 ? "fy" : "fx", "must be positive (pixels)"});
  }
  return m;
}

std::vector<Image> LoadFrames(const CameraRecording& recording, int first, int count) {
  std::vector<Image> frames;
  for (size_t k = static_cast<size_t>(std::max(first, 0));
       k < recording.frames.size() && (count == 0 || static_cast<int>(frames.size()) < count); ++k) {
    frames.push_back(ReadPng(recording.frames[k]));
  }
  return frames;
}

CameraRecording LoadCameraRecording(const std::filesystem::path& run_dir) {
  CameraRecording r;
  r.intrinsics = ReadIntrinsics(run_dir / "camera/intrinsics.yaml");
  const std::filesystem::path poses = run_dir / "camera/poses.tum";
  r.reported_poses = ParseTum(ReadFile(poses), poses.string());
  const std::filesystem::path sigma = run_dir / "camera/pose_uncertainty.yaml";
  if (std::filesystem::exists(sigma)) r.pose_uncertainty = ParsePoseUncertainty(ReadFile(sigma), sigma.string());
  for (size_t i = 0; i < r.reported_poses.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", static_cast<int>(i));
    const std::filesystem::path frame = run_dir / "camera" / name;
    if (!std::filesystem::exists(frame)) {
      throw InputError(Problem{frame.string(), 0, 0, "",
                               "missing: camera/poses.tum lists " + std::to_string(r.reported_poses.size()) + " frames"});
    }
    r.frames.push_back(frame);
  }
  return r;
}

}  // namespace grove::core
