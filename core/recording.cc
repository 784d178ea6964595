#include "core/recording.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/config.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"

namespace grove::core {
namespace {

namespace f = files;
constexpr std::array kFiles = {f::kScenario,
                               f::kImport,
                               f::kShard,
                               f::kCameraFrame,
                               f::kIntrinsics,
                               f::kCameraPoses,
                               f::kPoseUncertainty,
                               f::kLadarScans,
                               f::kGpsFixes,
                               f::kOdometry,
                               f::kArmShots,
                               f::kArmJoints,
                               f::kArmMjcf,
                               f::kTrueGrove,
                               f::kTrueCanopies,
                               f::kTrueFruits,
                               f::kTrueIds,
                               f::kTrueCameraPoses,
                               f::kTrueDepth,
                               f::kTrueIdImage,
                               f::kTrueOccluderPoses,
                               f::kTrueLadarClean,
                               f::kTrueLadarPoses,
                               f::kTrueArmCameraPath,
                               f::kTrueVehiclePath,
                               f::kTruePanorama,
                               f::kTruePanoramaIds,
                               f::kTruePanoramaView,
                               f::kTrueTreeViews,
                               f::kTrueTreeViewIds,
                               f::kMetrics,
                               f::kReconVertices,
                               f::kReconTiming,
                               f::kReconSurface,
                               f::kTrackingTiming,
                               f::kTrackingLifetimes,
                               f::kTrackingErrorByAge,
                               f::kDetections,
                               f::kMosaicImage,
                               f::kMosaicRegistered,
                               f::kMosaicTiles,
                               f::kMosaicPath,
                               f::kMosaicTiming,
                               f::kLadarPoints,
                               f::kVolumetryCanopies,
                               f::kVolumetryGeoJson,
                               f::kVolumetryVolumeGrid,
                               f::kVolumetryVariability,
                               f::kVolumetryHedgerow};

// The path with its placeholder (NNNNNN or <name>) replaced by `part`.
std::filesystem::path Filled(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view placeholder,
                             std::string_view part) {
  const size_t at = file.path.find(placeholder);
  if (at == std::string_view::npos) {
    throw RuntimeError("the Recording's " + std::string(file.path) + " has no " + std::string(placeholder) + " to fill");
  }
  std::string path(file.path);
  path.replace(at, placeholder.size(), part);
  return run_dir / path;
}

// The number a YAML node holds; InputError "missing or not a number" naming `key` otherwise.
double YamlNumber(const YAML::Node& v, const std::string& key, const std::string& file) {
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(Problem{file, v.IsDefined() ? v.Mark().line + 1 : 0, 0, key, "missing or not a number"});
  }
}

}  // namespace

std::span<const RecordingFile> RecordingFiles() {
  return kFiles;
}

std::string_view SideName(FileSide side) {
  switch (side) {
    case FileSide::kRun:
      return "run";
    case FileSide::kSensor:
      return "sensor";
    case FileSide::kTruth:
      return "truth";
    case FileSide::kStage:
      return "stage";
  }
  return "?";
}

std::filesystem::path PathOf(const std::filesystem::path& run_dir, const RecordingFile& file) {
  if (file.path.find("NNNNNN") != std::string_view::npos || file.path.find('<') != std::string_view::npos) {
    throw RuntimeError("the Recording's " + std::string(file.path) + " needs a frame number or a name");
  }
  return run_dir / file.path;
}

std::filesystem::path PathOf(const std::filesystem::path& run_dir, const RecordingFile& file, int frame) {
  char number[16];
  std::snprintf(number, sizeof(number), "%06d", frame);
  return Filled(run_dir, file, "NNNNNN", number);
}

std::filesystem::path PathOf(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view name) {
  return Filled(run_dir, file, "<name>", name);
}

bool Has(const std::filesystem::path& run_dir, const RecordingFile& file) {
  std::error_code ec;
  const bool per_frame = std::string_view(file.path).find("NNNNNN") != std::string_view::npos;
  return std::filesystem::exists(per_frame ? PathOf(run_dir, file, 0) : PathOf(run_dir, file), ec);
}

std::vector<std::string> MissingFiles(const std::filesystem::path& run_dir, std::span<const RecordingFile* const> files) {
  std::vector<std::string> missing;
  for (const RecordingFile* f : files) {
    if (!Has(run_dir, *f)) missing.emplace_back(f->path);
  }
  return missing;
}

void WriteRecordingFile(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view bytes) {
  WriteFileAtomic(PathOf(run_dir, file), bytes);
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

void WritePoseUncertainty(const std::filesystem::path& run_dir, const PoseUncertainty& sigma) {
  WriteRecordingFile(run_dir, files::kPoseUncertainty, PoseUncertaintyYaml(sigma));
}

std::optional<PoseUncertainty> ReadPoseUncertainty(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kPoseUncertainty);
  if (!std::filesystem::exists(file)) return std::nullopt;
  return ParsePoseUncertainty(ReadFile(file), file.string());
}

void WriteFrameImage(const std::filesystem::path& run_dir, const RecordingFile& file, int frame, const Image& image) {
  WriteFileAtomic(PathOf(run_dir, file, frame), EncodePng(image));
}

Image ReadFrameImage(const std::filesystem::path& run_dir, const RecordingFile& file, int frame) {
  return ReadPng(PathOf(run_dir, file, frame));
}

std::string TumText(std::string_view what, std::span<const StampedPose> poses) {
  std::string text = "# " + std::string(what) + ": t tx ty tz qx qy qz qw\n";
  for (const StampedPose& p : poses) text += TumLine(p.t_s, p.pose);
  return text;
}

void WritePoses(const std::filesystem::path& run_dir, const RecordingFile& file, std::string_view what,
                std::span<const StampedPose> poses) {
  WriteRecordingFile(run_dir, file, TumText(what, poses));
}

std::vector<StampedPose> ReadPoses(const std::filesystem::path& run_dir, const RecordingFile& file) {
  const std::filesystem::path path = PathOf(run_dir, file);
  return ParseTum(ReadFile(path), path.string());
}

void WriteIntrinsics(const std::filesystem::path& run_dir, const CameraModel& model) {
  WriteRecordingFile(run_dir, files::kIntrinsics, IntrinsicsYaml(model));
}

CameraModel ReadIntrinsics(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = PathOf(run_dir, files::kIntrinsics);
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
  if (!k || !k.IsSequence() || k.size() != 5) {  // a missing key: an invalid node, whose type throws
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
  r.intrinsics = ReadIntrinsics(run_dir);
  r.reported_poses = ReadPoses(run_dir, files::kCameraPoses);
  if (const auto sigma = ReadPoseUncertainty(run_dir)) r.pose_uncertainty = *sigma;
  for (size_t i = 0; i < r.reported_poses.size(); ++i) {
    const std::filesystem::path frame = PathOf(run_dir, files::kCameraFrame, static_cast<int>(i));
    if (!std::filesystem::exists(frame)) {
      throw InputError(Problem{frame.string(), 0, 0, "",
                               "missing: camera/poses.tum lists " + std::to_string(r.reported_poses.size()) + " frames"});
    }
    r.frames.push_back(frame);
  }
  const std::filesystem::path extra = PathOf(run_dir, files::kCameraFrame, static_cast<int>(r.frames.size()));
  std::error_code ec;
  if (std::filesystem::exists(extra, ec)) {
    throw InputError(
        Problem{extra.string(), 0, 0, "", "has no pose: camera/poses.tum lists " + std::to_string(r.frames.size()) + " frames"});
  }
  return r;
}

}  // namespace grove::core
