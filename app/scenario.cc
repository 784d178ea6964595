#include "app/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "core/error.h"
#include "core/file_io.h"
#include "core/version.h"

namespace grove::app {

void PipelineOptions::Visit(core::FieldVisitor& v) {
  v.Section("reconstruct", [&](core::FieldVisitor& s) { reconstruct.Visit(s); });
  v.Section("volumetry", [&](core::FieldVisitor& s) { volumetry.Visit(s); });
  v.Section("tracking", [&](core::FieldVisitor& s) { tracking.Visit(s); });
  v.Section("detection", [&](core::FieldVisitor& s) { detection.Visit(s); });
  v.Section("mosaic", [&](core::FieldVisitor& s) { mosaic.Visit(s); });
}

void RecordingSourceOptions::Visit(core::FieldVisitor& v) {
  v.Choice("format", format);
  v.Path("pcap", pcap);
  v.Path("gnss", gnss);
  v.Path("csv", csv);
  v.Real("offset_x_m", offset_x_m, -100.0, 100.0);
  v.Real("offset_y_m", offset_y_m, -100.0, 100.0);
  v.Real("offset_z_m", offset_z_m, -100.0, 100.0);
  v.Integer("utm_zone", utm_zone, 1, 60);
  v.Boolean("utm_north", utm_north);
  v.Real("max_gap_s", max_gap_s, 0.001, 3600.0);
  v.Real("max_speed_m_s", max_speed_m_s, 0.1, 1000.0);
  v.Real("row_spacing_m", row_spacing_m, 0.0, 50.0);
  v.Require(row_spacing_m == 0.0 || row_spacing_m >= 0.5, "row_spacing_m",
            "must be 0 (not known) or at least 0.5 m (an alley the scanner drives)");
}

void Scenario::Visit(core::FieldVisitor& v) {
  std::string program_version = core::kVersion;  // written for the record; ignored on reading
  v.Name("program_version", program_version);
  v.Name("name", name);
  v.Seed("seed", seed);
  v.Section("grove", [&](core::FieldVisitor& s) { grove.Visit(s); });
  v.Section("platform", [&](core::FieldVisitor& s) {
    platform.Visit(s);
    if (platform.type != sim::PlatformType::kVehicle) return;
    // The alleys are numbered 0 (before the first row) to rows (after the last).
    const sim::VehicleOptions& o = platform.vehicle;
    const int last = o.first_alley + (o.path == sim::VehiclePath::kSerpentine ? o.alley_step * (o.alleys - 1) : 0);
    s.Require(last <= grove.rows, "vehicle.first_alley",
              "the path's last alley " + std::to_string(last) + " is outside the grove: its " + std::to_string(grove.rows) +
                  " rows have alleys 0 (before the first row) to " + std::to_string(grove.rows) + " (after the last)");
  });
  v.Section("sensors", [&](core::FieldVisitor& s) { sensors.Visit(s); });
  v.Section("scan", [&](core::FieldVisitor& s) { scan.Visit(s); });
  v.Section("pipeline", [&](core::FieldVisitor& s) { pipeline.Visit(s); });
  v.Section("recording", [&](core::FieldVisitor& s) {
    recording.Visit(s);
    if (platform.type != sim::PlatformType::kRecording) return;
    const bool pcap = recording.format == RecordingFormat::kVelodynePcap;
    s.Require(!pcap || !recording.pcap.empty(), "pcap",
              "platform.type recording with format velodyne_pcap needs the capture's path");
    s.Require(!pcap || !recording.gnss.empty(), "gnss",
              "platform.type recording with format velodyne_pcap needs the track's path");
    s.Require(pcap || !recording.csv.empty(), "csv", "platform.type recording with format sick_scans needs the scans' path");
  });
}

namespace {

core::Problem ProblemAt(const std::string& file, const YAML::Node& node, const std::string& key, const std::string& message) {
  return core::Problem{file, node.Mark().line + 1, node.Mark().column + 1, key, message};
}

// The sweep: section's shape: a mapping of dotted keys to non-empty lists. Whether each value
// suits its key is checked when the points are made (ExpandSweep).
std::vector<SweepAxis> ReadSweepAxes(const YAML::Node& sweep, const std::string& file, std::vector<core::Problem>* problems) {
  std::vector<SweepAxis> axes;
  if (!sweep.IsMap()) {
    problems->push_back(ProblemAt(file, sweep, "sweep", "expected a mapping of dotted keys to lists of values"));
    return axes;
  }
  for (const auto& entry : sweep) {
    SweepAxis axis;
    axis.key = entry.first.Scalar();
    axis.line = entry.first.Mark().line + 1;
    axis.column = entry.first.Mark().column + 1;
    const std::string where = "sweep." + axis.key;
    if (axis.key.empty() || axis.key == "sweep" || axis.key.rfind("sweep.", 0) == 0) {
      problems->push_back(ProblemAt(file, entry.first, where, "not a key a sweep can vary"));
      continue;
    }
    if (!entry.second.IsSequence() || entry.second.size() == 0) {
      problems->push_back(ProblemAt(file, entry.second, where, "expected a non-empty list of values, e.g. [0, 1, 2]"));
      continue;
    }
    for (const auto& value : entry.second) {
      YAML::Emitter out;
      out << YAML::Flow << value;
      axis.values.push_back(out.c_str());
      axis.value_marks.emplace_back(value.Mark().line + 1, value.Mark().column + 1);
    }
    for (const SweepAxis& other : axes) {
      if (other.key == axis.key) problems->push_back(ProblemAt(file, entry.first, where, "listed twice"));
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& file, const std::string& default_name) {
  YAML::Node root = core::LoadYaml(text, file);
  if (!root.IsDefined() || root.IsNull()) {
    throw core::InputError(core::Problem{file, 1, 1, "", "the scenario is empty; expected a mapping such as 'name: my_run'"});
  }
  if (!root.IsMap()) {
    throw core::InputError(
        core::Problem{file, root.Mark().line + 1, root.Mark().column + 1, "", "a scenario is a mapping of keys to values"});
  }
  Scenario scenario;
  if (!default_name.empty()) scenario.name = default_name;
  std::vector<core::Problem> problems;
  if (root["sweep"]) {
    scenario.sweep = ReadSweepAxes(root["sweep"], file, &problems);
    root = YAML::Clone(root);
    root.remove("sweep");
  }
  core::YamlReader reader(root, file, "", &problems);
  scenario.Visit(reader);
  reader.ReportUnknownKeys();
  if (!problems.empty()) throw core::InputError(std::move(problems));
  return scenario;
}

namespace {

// What feeds the stages of `grove run` (after LoadScenario has set scan.enabled for the command).
struct StageInputs {
  bool frames = false;  // camera frames: an arm, a vehicle with its camera, the scan pass with its camera
  bool ladar = false;   // LADAR scans: a vehicle, the scan pass, a real log
};

StageInputs InputsOf(const Scenario& s) {
  const sim::PlatformType type = s.platform.type;
  const bool vehicle = type == sim::PlatformType::kVehicle;
  return {type == sim::PlatformType::kArm || (vehicle && s.platform.vehicle.camera) || (s.scan.enabled && s.scan.camera),
          vehicle || s.scan.enabled || type == sim::PlatformType::kRecording};
}

}  // namespace

std::vector<core::Problem> FindingProblems(const Scenario& s, ScenarioUse use) {
  std::vector<core::Problem> out;
  const auto refuse = [&](const std::string& key, const std::string& why) { out.push_back(core::Problem{"", 0, 0, key, why}); };
  const sim::PlatformOptions& platform = s.platform;
  const bool vehicle = platform.type == sim::PlatformType::kVehicle, arm = platform.type == sim::PlatformType::kArm;
  const bool recording = platform.type == sim::PlatformType::kRecording;
  const StageInputs inputs = InputsOf(s);
  const bool frames = use != ScenarioUse::kRender && inputs.frames, ladar = inputs.ladar;
  const std::string type(core::NameOf(platform.type));
  if (use != ScenarioUse::kRender) {
    const PipelineOptions& p = s.pipeline;
    for (const auto& [enabled, stage] :
         {std::pair{p.reconstruct.enabled, "reconstruct"}, std::pair{p.tracking.enabled, "tracking"},
          std::pair{p.detection.enabled, "detection"}, std::pair{p.mosaic.enabled, "mosaic"}}) {
      if (!enabled || frames) continue;
      refuse(std::string("pipeline.") + stage + ".enabled",
             recording ? "needs camera frames, and a real log has none"
                       : "needs camera frames, and nothing here makes them (platform.type " + type +
                             (vehicle ? " with camera: false" : "") +
                             ", no scan: pass with camera: true): an arm, a vehicle with its camera or scan.camera would");
    }
    // A vehicle's and the scan pass's frames are as many as their duration and rate give.
    const RunCounts counts = CountRun(s);
    for (const auto& [enabled, first, stage] : {std::tuple{p.tracking.enabled, p.tracking.first_frame, "tracking"},
                                                std::tuple{p.mosaic.enabled, p.mosaic.first_frame, "mosaic"}}) {
      if (!enabled || !frames || arm || first < counts.frames) continue;
      refuse(std::string("pipeline.") + stage + ".first_frame",
             std::to_string(first) + " is past the last of the " + core::FormatReal(counts.frames) +
                 " frames the run records (frame " + core::FormatReal(counts.frames - 1) + "; set by " + counts.frames_key + ")");
    }
    if (p.volumetry.enabled && !ladar) {
      refuse("pipeline.volumetry.enabled", "needs a LADAR, and nothing here carries one (platform.type " + type +
                                               ", scan.enabled false): a vehicle or the scan: pass would");
    }
    if (p.volumetry.enabled && !recording && s.sensors.ladar.noise.dropout_probability >= 1.0) {
      refuse("sensors.ladar.noise.dropout_probability", "1 drops every beam: the volumetry would have no return to read");
    }
  }
  const scenes::GroveOptions& g = s.grove;
  if (!recording && g.missing_fraction >= 1.0) refuse("grove.missing_fraction", "1 removes every tree: the grove would be empty");
  if (vehicle && use != ScenarioUse::kRender) {  // render: the poses given, not the platform
    const sim::VehicleOptions& v = platform.vehicle;
    for (const auto& [used, mount, key, what] :
         {std::tuple{true, &v.ladar_mount, "platform.vehicle.ladar_mount.z_m", "LADAR"},
          std::tuple{v.camera, &v.camera_mount, "platform.vehicle.camera_mount.z_m", "camera"}}) {
      const double height = v.axle_height_m + mount->z_m - v.vibration.amplitude_m;
      if (!used || height > 0.0) continue;
      char why[200];
      std::snprintf(why, sizeof(why),
                    "puts the %s %.2f m under the ground at its lowest (axle_height_m %g + z_m %g - vibration %g)", what, -height,
                    v.axle_height_m, mount->z_m, v.vibration.amplitude_m);
      refuse(key, why);
    }
    // The nearest crown passes at least half the row spacing less the largest crown radius from
    // the alley's centre, less the LADAR's own offset across the travel.
    const double nearest = g.row_spacing_m / 2.0 - g.canopy.radius_m.max - std::abs(v.ladar_mount.y_m);
    if (s.sensors.ladar.max_range_m < nearest) {
      char why[240];
      std::snprintf(why, sizeof(why),
                    "the LADAR reaches %g m, and the nearest crown passes at least %.2f m from it (half the %g m row spacing "
                    "less the %g m largest crown radius): it would see no tree",
                    s.sensors.ladar.max_range_m, nearest, g.row_spacing_m, g.canopy.radius_m.max);
      refuse("sensors.ladar.max_range_m", why);
    }
  }
  if (arm && use != ScenarioUse::kRender) {
    const sim::ZigzagOptions& z = platform.arm.path;
    if (z.center_height_m > 0.0 && z.center_height_m - z.height_m / 2.0 < 0.0) {
      char why[200];
      std::snprintf(why, sizeof(why),
                    "the lowest shots are %.2f m under the ground (center_height_m %g less half of height_m %g)",
                    z.height_m / 2.0 - z.center_height_m, z.center_height_m, z.height_m);
      refuse("platform.arm.path.center_height_m", why);
    }
  }
  const bool by_tree = s.pipeline.volumetry.enabled && s.pipeline.volumetry.structure != algos::CanopyStructure::kHedgerow;
  if (by_tree && ladar && !recording && g.rows * g.trees_per_row > 1 && g.tree_spacing_m < g.canopy.radius_m.min) {
    char why[260];
    std::snprintf(why, sizeof(why),
                  "%g m puts each trunk inside its neighbour's crown (radius from %g m): the canopies cannot be scored tree by "
                  "tree; set pipeline.volumetry.structure: hedgerow to score the rows as hedgerows",
                  g.tree_spacing_m, g.canopy.radius_m.min);
    refuse("grove.tree_spacing_m", why);
  }
  return out;
}

std::string UnreadBecause(const Scenario& s, const std::string& key) {
  const auto under = [&](const char* prefix) { return key.rfind(prefix, 0) == 0; };
  const sim::PlatformType type = s.platform.type;
  const bool vehicle = type == sim::PlatformType::kVehicle, arm = type == sim::PlatformType::kArm;
  const StageInputs inputs = InputsOf(s);
  const bool frames = inputs.frames, ladar = vehicle || s.scan.enabled;  // a real log reads no sensors.ladar key
  const std::string platform = "platform.type is " + std::string(core::NameOf(type));
  const PipelineOptions& p = s.pipeline;
  for (const auto& [enabled, stage, input, has] : {std::tuple{p.reconstruct.enabled, "reconstruct", "camera frames", frames},
                                                   std::tuple{p.tracking.enabled, "tracking", "camera frames", frames},
                                                   std::tuple{p.detection.enabled, "detection", "camera frames", frames},
                                                   std::tuple{p.mosaic.enabled, "mosaic", "camera frames", frames},
                                                   std::tuple{p.volumetry.enabled, "volumetry", "a LADAR", inputs.ladar}}) {
    const std::string section = std::string("pipeline.") + stage + ".";
    if (!under(section.c_str()) || key == section + "enabled") continue;
    if (!enabled) return section + "enabled is false";
    if (!has) return std::string("the ") + stage + " stage has no " + input + ": " + platform;
  }
  if (under("platform.arm.") && !arm) return platform;
  if (under("platform.vehicle.") && !vehicle) return platform;
  if (under("recording.") && type != sim::PlatformType::kRecording) return platform;
  if ((under("sensors.ladar.") || under("sensors.gps.")) && !ladar) return platform + " and scan.enabled is false";
  if (under("sensors.camera.") && !frames) return "nothing makes camera frames: " + platform;
  if (under("scan.") && key != "scan.enabled" && !s.scan.enabled) return "scan.enabled is false";
  const bool shoots = s.grove.canopy.structure == scenes::CrownStructure::kShoots;
  if (under("grove.shoots.") && !shoots) return "grove.canopy.structure is shell";
  if ((key == "grove.leaves.angle_distribution" || key == "grove.leaves.outward_tilt_sigma_deg") && shoots) {
    return "grove.canopy.structure is shoots: a shoot's leaves face as its phyllotaxis turns them";
  }
  if (key == "grove.leaves.leaf_length_m" && shoots && s.grove.occluders.spacing_m <= 0.0) {
    return "grove.canopy.structure is shoots (its leaves are grove.shoots.leaf_length_m long) and grove.occluders.spacing_m is 0";
  }
  return "";
}

MemoryEstimate CheckRunnable(const Scenario& scenario, const std::string& text, const std::string& file,
                             const MemoryBudget& budget, scenes::GroveSize* size, bool layout, const DiskBudget* disk,
                             ScenarioUse use) {
  try {
    if (std::vector<core::Problem> found = FindingProblems(scenario, use); !found.empty()) {
      throw core::InputError(std::move(found));
    }
    // First: a grove too large to lay out in a second is refused from a sample of its trees.
    scenes::GroveSize sampled;
    if (!size) size = &sampled;
    if (size->laid_out == 0 && scenario.platform.type != sim::PlatformType::kRecording) {
      *size = scenes::EstimateGroveSize(scenario.grove, scenario.seed, kSampledTrees);
    }
    MemoryEstimate estimate = EstimateMemory(scenario, *size);
    CheckMemoryBudget(estimate, budget);
    if (disk) CheckDiskBudget(EstimateDisk(scenario, *size), *disk);
    if (layout) scenes::CheckGroveLayout(scenario.grove, scenario.seed);
    return estimate;
  } catch (const core::InputError& e) {
    // Where the file sets the key (or the nearest section that holds it), else the file alone.
    const YAML::Node root = core::LoadYaml(text, file);
    std::vector<core::Problem> located = e.problems();
    for (core::Problem& p : located) {
      p.file = file;
      YAML::Node node = root;
      for (size_t start = 0; start <= p.key.size() && node.IsMap();) {
        const size_t dot = std::min(p.key.find('.', start), p.key.size());
        const YAML::Node child = node[p.key.substr(start, dot - start)];
        if (!child) break;
        node.reset(child);
        p.line = node.Mark().line + 1, p.column = node.Mark().column + 1;
        start = dot + 1;
      }
    }
    throw core::InputError(std::move(located));
  }
}

Scenario ReadScenarioText(const std::string& text, const std::string& file, const std::filesystem::path& base_dir,
                          const std::string& default_name) {
  Scenario scenario = ParseScenario(text, file, default_name);
  // A real log's paths are the scenario file's; the files it needs must be there.
  RecordingSourceOptions& r = scenario.recording;
  std::vector<core::Problem> missing;
  const bool pcap = r.format == RecordingFormat::kVelodynePcap;
  for (auto [key, path, needed] :
       {std::tuple{"pcap", &r.pcap, pcap}, std::tuple{"gnss", &r.gnss, pcap}, std::tuple{"csv", &r.csv, !pcap}}) {
    if (path->empty()) continue;
    if (std::filesystem::path(*path).is_relative()) {
      *path = std::filesystem::absolute(base_dir / *path).lexically_normal().string();
    }
    if (!needed || scenario.platform.type != sim::PlatformType::kRecording) continue;
    std::error_code ec;
    const std::string problem = core::InputFileProblem(*path, core::kMaxLogBytes);
    if (!std::filesystem::exists(std::filesystem::symlink_status(*path, ec))) {
      missing.push_back(core::Problem{file, 0, 0, std::string("recording.") + key, "no such file: " + *path});
    } else if (!problem.empty()) {
      missing.push_back(core::Problem{file, 0, 0, std::string("recording.") + key, *path + ": " + problem});
    }
  }
  if (!missing.empty()) throw core::InputError(std::move(missing));
  return scenario;
}

std::string ScenarioStem(const std::filesystem::path& file) {
  std::string stem = file.stem().string();
  std::vector<core::Problem> bad_stem;
  core::Validator(&bad_stem).Name("name", stem);
  return bad_stem.empty() ? stem : "";
}

Scenario LoadScenario(const std::filesystem::path& file, const MemoryBudget& budget, const DiskBudget* disk, ScenarioUse use) {
  const std::string text = core::ReadFile(file, core::kMaxYamlBytes);
  Scenario scenario = ReadScenarioText(text, file.string(), file.parent_path(), ScenarioStem(file));
  if (use == ScenarioUse::kScan) scenario.scan.enabled = true;
  if (use == ScenarioUse::kRender) scenario.scan.enabled = false;  // stills only
  CheckRunnable(scenario, text, file.string(), budget, nullptr, true, disk, use);
  return scenario;
}

std::string ShardProblem(const Scenario& s, int shards) {
  if (s.platform.type != sim::PlatformType::kVehicle) return "shards are of a vehicle's drive (platform.type: vehicle)";
  if (s.platform.vehicle.camera) return "the camera is not sharded; set platform.vehicle.camera: false";
  if (s.scan.enabled) return "the scan: pass is not sharded; set scan.enabled: false";
  const int alleys = s.platform.vehicle.path == sim::VehiclePath::kAlley ? 1 : s.platform.vehicle.alleys;
  if (shards > alleys) {
    return "the drive has " + std::to_string(alleys) + " alleys, so at most " + std::to_string(alleys) + " shards";
  }
  return "";
}

sim::SimulationInputs SimulationInputsOf(const Scenario& scenario, const scenes::Grove& grove) {
  sim::SimulationInputs inputs;
  inputs.grove = &grove;
  inputs.platform = scenario.platform;
  inputs.sensors = scenario.sensors;
  inputs.seed = scenario.seed;
  return inputs;
}

std::string ResolvedScenarioYaml(const Scenario& scenario) {
  Scenario copy = scenario;
  YAML::Emitter out;
  out << YAML::BeginMap;
  core::YamlWriter writer(&out);
  copy.Visit(writer);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace grove::app
