#include "app/memory_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>

#include "app/cli.h"
#include "app/scenario.h"
#include "core/error.h"
#include "core/memory.h"
#include "sensors/ladar.h"
#include "sim/vehicle.h"

namespace grove::app {
namespace {

// Bytes per unit, measured on the development machine (Debian 12, x86-64) with
// bench/block_bench.cc (3 and 25 rows of block_1ha, each stage's peak) and quickstart; the
// grove's meshes are counted exactly (scenes::GroveSize::mesh_bytes).
constexpr double kProcessBytes = 100e6;          // the binary and its libraries (`grove validate`'s peak)
constexpr double kTreeBytes = 20e3;              // per tree: its truth, crown, names
constexpr double kEmbreeBytesPerTriangle = 150;  // Embree's vertex and index copies and its BVH, build peak
constexpr double kEmbreeBytesPerSphere = 64;
constexpr double kBeamInFlightBytes = 240;              // a beam traced: its record, ray, hit and time (sensors/ladar.cc)
constexpr double kPatternBytesPerBeam = 48;             // the scan pattern: direction, time, angles
constexpr double kStreamedTextBytes = 4e6;              // the LADAR CSVs as they stream (core::RowText)
constexpr double kGlBytesPerVertex = 40;                // the camera's vertex buffer (position, normal, uv, id) in Mesa
constexpr double kGlBytesPerTriangle = 12;              // its index buffer
constexpr double kGlFixedBytes = 120e6;                 // llvmpipe: its threads, compiled shaders, the context
constexpr double kFrameBytesPerPixel = 64;              // the renderer's colour, depth, ids and MSAA buffers, per pixel
constexpr double kPanoramaBytesPerPixel = 30;           // the vehicle's true panorama: its strips, images and readback
constexpr double kCameraStagesBytes = 130e6;            // the camera stages' matchers, trackers, images
constexpr double kTruthCacheBytes = 256.0 * (1 << 20);  // eval::CameraTruth's, of the depths (2 B a pixel) and ids (4 B)
constexpr double kVolumetryBytesPerBeam = 110;          // the beams read back, the cloud, its grouping and hulls
constexpr double kVolumetryFixedBytes = 20e6;           // its GIS layers (GDAL) and tables

constexpr double kDefaultShare = 0.8;

std::string Count(double n) {
  char text[32];
  if (n >= 1e6) {
    std::snprintf(text, sizeof(text), "%.2fM", n / 1e6);
  } else {
    std::snprintf(text, sizeof(text), "%.0f", n);
  }
  return text;
}

// The key that sets the grove's size: its longer side.
std::string GroveKey(const scenes::GroveOptions& g) {
  return g.rows >= g.trees_per_row ? "grove.rows" : "grove.trees_per_row";
}

// How long the platform records, s, and the key that sets it.
struct Drive {
  double seconds = 0.0;
  std::string key;
  double length_m = 0.0;
};

Drive VehicleDrive(const Scenario& s) {
  const sim::VehicleOptions& v = s.platform.vehicle;
  const std::vector<Eigen::Vector2d> path = sim::PlanVehiclePath(v, s.grove);
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  Drive d{length / v.speed_mps, v.path == sim::VehiclePath::kSerpentine ? "platform.vehicle.alleys" : "grove.trees_per_row",
          length};
  if (v.duration_s > 0.0 && v.duration_s < d.seconds)
    d = {v.duration_s, "platform.vehicle.duration_s", v.duration_s * v.speed_mps};
  return d;
}

}  // namespace

MemoryBudget MemoryBudget::Default() {
  if (const char* env = std::getenv("GROVE_MEMORY_BUDGET"); env && *env) return Parse(env, "GROVE_MEMORY_BUDGET");
  const double physical = static_cast<double>(core::PhysicalMemoryBytes());
  return {kDefaultShare * physical, "80 % of this machine's " + core::FormatBytes(physical)};
}

MemoryBudget MemoryBudget::Given(const std::optional<std::string>& option) {
  return option ? Parse(*option) : Default();
}

MemoryBudget MemoryBudget::Parse(std::string_view text, const std::string& what) {
  const std::string given(text);
  const auto bad = [&] {
    return UsageError(what + " needs a size such as 8G, 512M or 60% (of this machine's memory), not '" + core::Printable(given) +
                      "'");
  };
  size_t digits = 0;
  while (digits < text.size() && (std::isdigit(static_cast<unsigned char>(text[digits])) || text[digits] == '.')) ++digits;
  if (digits == 0 || std::count(text.begin(), text.begin() + static_cast<long>(digits), '.') > 1) throw bad();
  const double value = std::stod(std::string(text.substr(0, digits)));
  std::string unit(text.substr(digits));
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit == "%") {
    if (!(value > 0.0 && value <= 100.0)) throw bad();
    const double physical = static_cast<double>(core::PhysicalMemoryBytes());
    return {value / 100.0 * physical, given + " of this machine's " + core::FormatBytes(physical) + ", " + what};
  }
  if (!unit.empty() && unit.back() == 'b') unit.pop_back();
  const bool binary = !unit.empty() && unit.back() == 'i';
  if (binary) unit.pop_back();
  const double base = binary ? 1024.0 : 1000.0;
  double scale = 0.0;
  if (unit.empty() && !binary) scale = 1.0;
  if (unit == "k") scale = base;
  if (unit == "m") scale = base * base;
  if (unit == "g") scale = base * base * base;
  if (unit == "t") scale = base * base * base * base;
  if (scale == 0.0 || !(value > 0.0) || value * scale < 1e6) throw bad();
  return {value * scale, what + " " + given};
}

double MemoryStage::bytes() const {
  double sum = 0.0;
  for (const MemoryPart& p : parts) sum += p.bytes;
  return sum;
}

const MemoryStage& MemoryEstimate::peak() const {
  return *std::max_element(stages.begin(), stages.end(),
                           [](const MemoryStage& a, const MemoryStage& b) { return a.bytes() < b.bytes(); });
}

const MemoryPart& MemoryEstimate::driver() const {
  const MemoryStage& p = peak();
  return *std::max_element(p.parts.begin(), p.parts.end(),
                           [](const MemoryPart& a, const MemoryPart& b) { return a.bytes < b.bytes; });
}

std::string MemoryEstimate::Describe() const {
  const MemoryStage& p = peak();
  std::vector<const MemoryPart*> parts;
  for (const MemoryPart& part : p.parts) parts.push_back(&part);
  std::stable_sort(parts.begin(), parts.end(), [](const MemoryPart* a, const MemoryPart* b) { return a->bytes > b->bytes; });
  std::string text = core::FormatBytes(p.bytes()) + " at " + p.name + ": ";
  for (size_t i = 0; i < parts.size(); ++i) {
    text += (i ? ", " : "") + parts[i]->what + " " + core::FormatBytes(parts[i]->bytes);
  }
  return text;
}

MemoryEstimate EstimateMemory(const Scenario& s, const scenes::GroveSize& g) {
  MemoryEstimate e;
  const std::string grove_key = GroveKey(s.grove);
  const MemoryPart process{"the program", "", kProcessBytes};
  if (s.platform.type == sim::PlatformType::kRecording) {
    // A real log: no grove; the importer and the volumetry hold its beams.
    e.stages.push_back({"the import", {process}});
    return e;
  }
  const MemoryPart grove{"the grove's meshes (" + Count(g.trees) + " trees, " + Count(g.leaves) + " leaves)", grove_key,
                         g.mesh_bytes + kTreeBytes * g.trees};
  e.stages.push_back({"building the grove", {process, grove}});

  const bool vehicle = s.platform.type == sim::PlatformType::kVehicle;
  const bool arm = s.platform.type == sim::PlatformType::kArm;
  const Drive drive = vehicle ? VehicleDrive(s) : Drive{};
  const double ladar_s = (vehicle ? drive.seconds : 0.0) + (s.scan.enabled ? s.scan.duration_s : 0.0);
  const sensors::LadarOptions& ladar = s.sensors.ladar;
  const double per_scan = ladar.BeamsPerScan();
  const double beams = std::floor(ladar_s * ladar.rate_hz) * per_scan;
  if (ladar_s > 0.0) {
    // Fruit are traced as spheres, the rest as triangles.
    const double triangles = g.triangles - g.fruit * 320.0;
    e.stages.push_back({"the LADAR",
                        {process,
                         grove,
                         {"Embree's copy of the grove and its BVH", grove_key,
                          kEmbreeBytesPerTriangle * triangles + kEmbreeBytesPerSphere * g.fruit},
                         {"the beams in flight",
                          ladar.pattern == sensors::ScanPattern::kLine2d ? "sensors.ladar.beams" : "sensors.ladar.azimuth_steps",
                          kBeamInFlightBytes * std::max(static_cast<double>(sensors::kBeamsPerBlock), per_scan) +
                              kPatternBytesPerBeam * per_scan + kStreamedTextBytes}}});
  }

  const sensors::CameraOptions& camera = s.sensors.camera;
  const double pixels = static_cast<double>(camera.intrinsics.width) * camera.intrinsics.height;
  double frames = 0.0;
  if (vehicle && s.platform.vehicle.camera) frames += std::floor(drive.seconds * camera.fps) + 1;
  if (arm) frames += s.platform.arm.path.shots * 2.0;  // extra shots where moves are long: at most about as many
  if (s.scan.enabled && s.scan.camera) frames += std::floor(s.scan.duration_s * camera.fps) + 1;
  if (frames > 0.0) {
    e.stages.push_back(
        {"the camera",
         {process,
          grove,
          {"the renderer's copy of the grove", grove_key,
           kGlBytesPerVertex * g.vertices + kGlBytesPerTriangle * g.triangles + kGlFixedBytes},
          {"its frame buffers", "sensors.camera.width", kFrameBytesPerPixel * pixels * (camera.motion_blur ? 2.0 : 1.0)}}});
    if (vehicle && s.platform.vehicle.camera) {
      // The true panorama of the canopy face along the drive: about fx pixels per metre of it (the
      // canopy a metre away), the frame's height high.
      e.stages.back().parts.push_back(
          {"the true panorama", drive.key,
           kPanoramaBytesPerPixel * drive.length_m * camera.intrinsics.fx * camera.intrinsics.height});
    }
  }

  // The pipeline reads the Recording back; the grove is gone by then.
  MemoryStage pipeline{"the pipeline", {process}};
  const PipelineOptions& p = s.pipeline;
  if (frames > 0.0 && (p.reconstruct.enabled || p.tracking.enabled || p.detection.enabled || p.mosaic.enabled)) {
    // Named after the first stage of the pipeline's order that runs.
    const char* stage = p.reconstruct.enabled ? "pipeline.reconstruct.enabled"
                        : p.tracking.enabled  ? "pipeline.tracking.enabled"
                        : p.detection.enabled ? "pipeline.detection.enabled"
                                              : "pipeline.mosaic.enabled";
    pipeline.parts.push_back({"the camera stages", stage, kCameraStagesBytes});
    const double bytes = std::min(2.0 * pixels * frames, kTruthCacheBytes) + std::min(4.0 * pixels * frames, kTruthCacheBytes);
    pipeline.parts.push_back({"the camera's truth (depth and ids of the last frames read, of " + Count(frames) + ")",
                              vehicle ? "sensors.camera.fps" : "platform.arm.path.shots", bytes});
  }
  if (p.volumetry.enabled && beams > 0.0) {
    pipeline.parts.push_back({"the volumetry's " + Count(beams) + " beams", vehicle ? drive.key : "scan.duration_s",
                              kVolumetryBytesPerBeam * beams + kVolumetryFixedBytes});
  }
  e.stages.push_back(std::move(pipeline));
  return e;
}

MemoryEstimate EstimateMemory(const Scenario& scenario, int sample_trees) {
  if (scenario.platform.type == sim::PlatformType::kRecording) return EstimateMemory(scenario, scenes::GroveSize{});
  return EstimateMemory(scenario, scenes::EstimateGroveSize(scenario.grove, scenario.seed, sample_trees));
}

void CheckMemoryBudget(const MemoryEstimate& e, const MemoryBudget& budget) {
  if (e.peak_bytes() <= budget.bytes) return;
  const MemoryPart& driver = e.driver();
  throw core::InputError(core::Problem{"", 0, 0, driver.key,
                                       "needs an estimated " + e.Describe() + "; more than the memory budget of " +
                                           core::FormatBytes(budget.bytes) + " (" + budget.source +
                                           "); make the grove or the recording smaller, or raise --memory-budget"});
}

}  // namespace grove::app
