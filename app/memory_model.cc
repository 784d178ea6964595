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

RunCounts CountRun(const Scenario& s) {
  RunCounts c;
  c.vehicle = s.platform.type == sim::PlatformType::kVehicle;
  c.arm = s.platform.type == sim::PlatformType::kArm;
  if (c.vehicle) c.drive = VehicleDrive(s);
  c.ladar_s = (c.vehicle ? c.drive.seconds : 0.0) + (s.scan.enabled ? s.scan.duration_s : 0.0);
  const sensors::LadarOptions& ladar = s.sensors.ladar;
  c.per_scan = ladar.BeamsPerScan();
  c.beams = std::floor(c.ladar_s * ladar.rate_hz) * c.per_scan;
  c.beams_key = c.vehicle ? c.drive.key : "scan.duration_s";
  const sensors::CameraOptions& camera = s.sensors.camera;
  c.pixels = static_cast<double>(camera.intrinsics.width) * camera.intrinsics.height;
  if (c.vehicle && s.platform.vehicle.camera) c.frames += std::floor(c.drive.seconds * camera.fps) + 1;
  if (c.arm) c.frames += s.platform.arm.path.shots * 2.0;  // extra shots where moves are long: at most about as many
  if (s.scan.enabled && s.scan.camera) c.frames += std::floor(s.scan.duration_s * camera.fps) + 1;
  c.frames_key = c.arm                                    ? "platform.arm.path.shots"
                 : c.vehicle && s.platform.vehicle.camera ? "sensors.camera.fps"
                                                          : "scan.duration_s";
  return c;
}

MemoryBudget MemoryBudget::Default() {
  if (const char* env = std::getenv("GROVE_MEMORY_BUDGET"); env && *env) return Parse(env, "GROVE_MEMORY_BUDGET");
  const double physical = static_cast<double>(core::PhysicalMemoryBytes());
  return {kDefaultShare * physical, "80 % of this machine's " + core::FormatBytes(physical)};
}

MemoryBudget MemoryBudget::Given(const std::optional<std::string>& option) {
  return option ? Parse(*option) : Default();
}

namespace {

// A size with a unit (k, M, G, T: powers of 1000, "B" optional, "i" for powers of 1024) from 1M
// to 1000T, or a share ("60%", `*share` set, in (0, 100]); nullopt when `text` is neither.
std::optional<double> SizeOrShare(std::string_view text, bool* share) {
  size_t digits = 0;
  while (digits < text.size() && (std::isdigit(static_cast<unsigned char>(text[digits])) || text[digits] == '.')) ++digits;
  if (digits == 0 || std::count(text.begin(), text.begin() + static_cast<long>(digits), '.') > 1) return std::nullopt;
  const double value = std::stod(std::string(text.substr(0, digits)));
  std::string unit(text.substr(digits));
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  *share = unit == "%";
  if (*share) return value > 0.0 && value <= 100.0 ? std::optional<double>(value) : std::nullopt;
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
  if (scale == 0.0 || !(value > 0.0) || value * scale < 1e6 || value * scale > 1e15) return std::nullopt;
  return value * scale;
}

}  // namespace

MemoryBudget MemoryBudget::Parse(std::string_view text, const std::string& what) {
  const std::string given(text);
  bool share = false;
  const std::optional<double> value = SizeOrShare(text, &share);
  if (!value) {
    throw UsageError(what + " needs a size from 1M to 1000T such as 8G, 512M or 60% (of this machine's memory), not '" +
                     core::Printable(given) + "'");
  }
  if (share) {
    const double physical = static_cast<double>(core::PhysicalMemoryBytes());
    return {*value / 100.0 * physical, given + " of this machine's " + core::FormatBytes(physical) + ", " + what};
  }
  return {*value, what + " " + given};
}

DiskBudget DiskBudget::For(const std::filesystem::path& out, const std::optional<std::string>& option) {
  if (option) {
    bool share = false;
    const std::optional<double> value = SizeOrShare(*option, &share);
    if (!value || share) {
      throw UsageError("--disk-budget needs a size from 1M to 1000T such as 50G or 2T, not '" + core::Printable(*option) + "'");
    }
    return {*value, "--disk-budget " + *option};
  }
  // The space free where the run folder will be made: its nearest existing parent's file system.
  std::error_code ec;
  std::filesystem::path at = std::filesystem::absolute(out, ec);
  while (!at.empty() && !std::filesystem::exists(at, ec) && at != at.root_path()) at = at.parent_path();
  const std::filesystem::space_info space = std::filesystem::space(at, ec);
  if (ec) return {1e15, "no free space known at " + at.string()};
  return {static_cast<double>(space.available), "the space free at " + at.string()};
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

  const RunCounts c = CountRun(s);
  const bool vehicle = c.vehicle;
  const Drive& drive = c.drive;
  const sensors::LadarOptions& ladar = s.sensors.ladar;
  const double per_scan = c.per_scan, beams = c.beams;
  if (c.ladar_s > 0.0) {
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
  const double pixels = c.pixels, frames = c.frames;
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
    pipeline.parts.push_back(
        {"the volumetry's " + Count(beams) + " beams", c.beams_key, kVolumetryBytesPerBeam * beams + kVolumetryFixedBytes});
  }
  e.stages.push_back(std::move(pipeline));
  return e;
}

namespace {

// The grove's size from `sample_trees` trees' layouts; none for a real log.
scenes::GroveSize SampledGroveSize(const Scenario& scenario, int sample_trees) {
  if (scenario.platform.type == sim::PlatformType::kRecording) return scenes::GroveSize{};
  return scenes::EstimateGroveSize(scenario.grove, scenario.seed, sample_trees);
}

}  // namespace

MemoryEstimate EstimateMemory(const Scenario& scenario, int sample_trees) {
  return EstimateMemory(scenario, SampledGroveSize(scenario, sample_trees));
}

void CheckMemoryBudget(const MemoryEstimate& e, const MemoryBudget& budget) {
  if (e.peak_bytes() <= budget.bytes) return;
  const MemoryPart& driver = e.driver();
  throw core::InputError(core::Problem{"", 0, 0, driver.key,
                                       "needs an estimated " + e.Describe() + "; more than the memory budget of " +
                                           core::FormatBytes(budget.bytes) + " (" + budget.source +
                                           "); make the grove or the recording smaller, or raise --memory-budget"});
}

namespace {

// Bytes a run writes per unit, at their largest (measured on shard_block and 640 × 480 stills:
// 39 and 94 bytes a beam in ladar/scans.csv and truth/ladar_clean.csv, 3.3 bytes a pixel in a
// frame's three PNGs, 42 bytes a triangle in grove.glb).
constexpr double kDiskBytesPerBeam = 45 + 100 + 40;  // scans.csv, truth/ladar_clean.csv, the cloud's points.ply
constexpr double kDiskBytesPerPixel = 3 + 2 + 4;     // a frame's RGB, true depth (16 bit) and ids (32 bit), unpacked
constexpr double kDiskBytesPerTriangle = 48;         // truth/grove.glb
constexpr double kDiskFixedBytes = 10e6;             // the tables, the GIS layers, metrics.json
// Seconds per unit on the development machine (2 cores): block_1ha's 12.7M beams in 150 s with its
// volumetry; the camera at 8 frames/s of 640 × 480 and its stages about as much again.
constexpr double kSecondsPerBeam = 1.2e-5;
constexpr double kSecondsPerPixel = 0.25 / (640.0 * 480.0);
constexpr double kSecondsPerTriangle = 2e-6;

}  // namespace

double DiskEstimate::bytes() const {
  double sum = 0.0;
  for (const MemoryPart& p : parts) sum += p.bytes;
  return sum;
}

const MemoryPart& DiskEstimate::driver() const {
  return *std::max_element(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.bytes < b.bytes; });
}

std::string DiskEstimate::Describe() const {
  std::vector<const MemoryPart*> sorted;
  for (const MemoryPart& p : parts) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->bytes > b->bytes; });
  std::string text = core::FormatBytes(bytes()) + ": ";
  for (size_t i = 0; i < sorted.size(); ++i)
    text += (i ? ", " : "") + sorted[i]->what + " " + core::FormatBytes(sorted[i]->bytes);
  return text;
}

std::string DiskEstimate::Duration() const {
  char text[64];
  if (seconds < 120.0) {
    std::snprintf(text, sizeof(text), "%.0f s", std::ceil(seconds));
  } else if (seconds < 7200.0) {
    std::snprintf(text, sizeof(text), "%.0f min", std::ceil(seconds / 60.0));
  } else if (seconds < 3 * 86400.0) {
    std::snprintf(text, sizeof(text), "%.1f h", seconds / 3600.0);
  } else {
    std::snprintf(text, sizeof(text), "%.3g days", seconds / 86400.0);
  }
  return text;
}

DiskEstimate EstimateDisk(const Scenario& s, const scenes::GroveSize& g) {
  DiskEstimate e;
  e.parts.push_back({"the tables and layers", "", kDiskFixedBytes});
  if (s.platform.type == sim::PlatformType::kRecording) return e;  // the log's own size, read back: not known here
  e.parts.push_back(
      {"the grove's truth (" + Count(g.triangles) + " triangles)", GroveKey(s.grove), kDiskBytesPerTriangle * g.triangles});
  e.seconds += kSecondsPerTriangle * g.triangles;
  const RunCounts c = CountRun(s);
  if (c.beams > 0.0) {
    e.parts.push_back({"the LADAR's " + Count(c.beams) + " beams", c.beams_key, kDiskBytesPerBeam * c.beams});
    e.seconds += kSecondsPerBeam * c.beams;
  }
  if (c.frames > 0.0) {
    e.parts.push_back(
        {"the camera's " + Count(c.frames) + " frames and their truth", c.frames_key, kDiskBytesPerPixel * c.pixels * c.frames});
    e.seconds += kSecondsPerPixel * c.pixels * c.frames;
  }
  return e;
}

DiskEstimate EstimateDisk(const Scenario& scenario, int sample_trees) {
  return EstimateDisk(scenario, SampledGroveSize(scenario, sample_trees));
}

void CheckDiskBudget(const DiskEstimate& e, const DiskBudget& budget) {
  if (e.bytes() <= budget.bytes) return;
  throw core::InputError(core::Problem{"", 0, 0, e.driver().key,
                                       "would write an estimated " + e.Describe() + " in about " + e.Duration() +
                                           "; more than the disk budget of " + core::FormatBytes(budget.bytes) + " (" +
                                           budget.source + "); make the run smaller, or give --disk-budget"});
}

}  // namespace grove::app
