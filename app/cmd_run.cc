// `grove run`, `grove scan` and `grove render`: a scenario into a new run folder — the grove, the
// platform's Recording (or a real log's), then the pipeline on it.
#include "app/cli.h"

#include <malloc.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <memory>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "app/pipeline.h"
#include "app/progress.h"
#include "app/scan_pass.h"
#include "app/scenario.h"
#include "core/data_dir.h"
#include "core/error.h"
#include "core/recording.h"
#include "core/file_io.h"
#include "core/memory.h"
#include "core/rng.h"
#include "importers/sick_scans.h"
#include "importers/velodyne_import.h"
#include "scenes/grove.h"
#include "scenes/truth_writer.h"
#include "sim/simulate.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultScenario = "scenarios/quickstart.yaml";

// The quickstart in the working folder, else the one shipped with the program (core/data_dir.h).
fs::path DefaultScenario() {
  if (fs::exists(kDefaultScenario)) return kDefaultScenario;
  return core::DataFile(kDefaultScenario);
}

constexpr const char* kRunHelp = R"(usage: grove run [FILE] [--out DIR] [--memory-budget SIZE] [--disk-budget SIZE] [--shard K/N]
                 [--quiet]

Runs a scenario (default scenarios/quickstart.yaml) into a new run folder: the grove, the
platform's Recording (what its sensors logged), then every pipeline stage on that Recording,
scored against the truth. What lands there (docs/concepts.md, "What a run folder holds", has every column):
  scenario.yaml   the resolved scenario (every default, the seed, the program version)
  truth/          grove.glb (Y-up), canopies.csv, fruits.csv, ids.yaml; with a camera the true
                  poses, depth/ and ids/ per frame; with a LADAR its clean returns and poses;
                  the vehicle's true path
  camera/         NNNNNN.png frames, intrinsics.yaml, poses.tum as the robot reports them
  ladar/, gps/    scans.csv; fixes.nmea (when the platform carries them, or scan: is enabled)
  arm/            shots.csv, joints.csv and arm.xml (the arm's MJCF, trailer parked, camera
                  mounted, servos holding the "home" key) for an arm
  recon/, tracking/, detection/, mosaic/, volumetry/
                  each stage's own outputs (points, tracks, detections, mosaics, canopies, PLY
                  clouds, GIS layers)
  metrics.json    every stage's scores, when a stage ran
The folder is results/<name>/<UTC time>-<hash>/ unless --out names one; an existing folder is
never reused. The run folder's path is the last line of standard output. Progress goes to
standard error (a line redrawn on a terminal, a line per step otherwise); --quiet silences it,
leaving the one-line summary (with the run's peak memory) and any error. Before any work the run's
peak memory is estimated, as `grove validate` does; over the budget (--memory-budget 8G, 512M or
60%; else $GROVE_MEMORY_BUDGET; else 80 % of this machine's memory) the run is refused, exit 2;
and so is one whose estimated writes (frames, beams and truth, at their largest) do not fit the
space free where its folder will be made (--disk-budget 50G gives another bound).

--shard K/N runs shard K (from 0) of N of a vehicle's drive (camera off): of its alleys in driving
order the K-th of N even groups, the LADAR recording the scans taken nearest them (shard.yaml
says which) and the rest of the Recording in full; each shard is a run folder of its own, and
`grove merge` joins N shards into the run the whole drive makes, byte for byte.
)";

constexpr const char* kRenderHelp = R"(usage: grove render FILE --pose x,y,z,roll,pitch,yaw [--pose ...] [--out DIR]

Renders stills of the scenario's grove with its camera (sensors.camera). A pose is the camera's
position in metres (world ENU) and its roll, pitch and yaw in degrees: with zero angles it looks
east, level; pitch > 0 tilts it down; yaw turns it counter-clockwise. Writes, besides
scenario.yaml and truth/ of the grove:
  camera/intrinsics.yaml  width, height, fx, fy, cx, cy, skew, distortion [k1 k2 p1 p2 k3]
  camera/NNNNNN.png       frames as the camera delivers them (distorted, noisy)
  camera/poses.tum        poses as reported (here: exact)
  truth/depth/NNNNNN.png  16-bit depth along the optical axis, mm (0 = no surface)
  truth/ids/NNNNNN.png    RGBA8, the 32-bit id little-endian (R = low byte), 0 = sky
  truth/camera_poses.tum  true world_from_camera per frame
)";

constexpr const char* kScanHelp = R"(usage: grove scan FILE [--out DIR]

Builds the scenario's grove, then carries its LADAR (sensors.ladar) and GPS (sensors.gps) along
the straight pass of its scan: section (start_x_m, start_y_m, start_z_m, yaw_deg, speed_mps,
duration_s), as `grove run` does when scan.enabled is true. Writes, besides scenario.yaml and
truth/ of the grove:
  ladar/scans.csv         t_s, scan, beam, angle_rad, range_m (no return = max range)
  gps/fixes.nmea          GGA + RMC
  truth/ladar_clean.csv   t_s, scan, beam, range_m, id, ox_m, oy_m, oz_m, dx, dy, dz
  truth/ladar_poses.tum   world_from_ladar at each scan's start
  truth/vehicle_path.tum  the carrier's true path at 20 Hz
)";

std::string UtcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%SZ", &utc);
  return text;
}

fs::path DefaultRunPath(const Scenario& scenario, const std::string& resolved) {
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(core::Fnv1a64(resolved)));
  const fs::path base = fs::path("results") / scenario.name / (UtcStamp() + "-" + std::string(hash, 8));
  fs::path path = base;
  for (int n = 2; fs::exists(path); ++n) path = base.string() + "-" + std::to_string(n);
  return path;
}

struct RunArgs {
  std::optional<std::string> file, out;
  std::vector<core::Rigid3d> poses;     // render: world_from_camera of each still
  std::vector<std::string> pose_texts;  // as given, for messages
  sim::Shard shard;                     // run --shard K/N
};

// "K/N": shard K (from 0) of N (2 to 64).
sim::Shard ParseShard(const std::string& text) {
  const auto bad = [&] {
    return UsageError("--shard needs K/N, shard K (from 0) of N from 2 to 64, not '" + core::Printable(text) + "'");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) throw bad();
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return s.size() <= 2 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  };
  if (!digits(k) || !digits(n)) throw bad();
  const sim::Shard shard{std::stoi(k), std::stoi(n)};
  if (shard.count < 2 || shard.count > 64 || shard.index >= shard.count) throw bad();
  return shard;
}

// "x,y,z,roll,pitch,yaw" in metres and degrees (see core::WorldFromCameraLooking).
core::Rigid3d ParsePose(const std::string& text) {
  std::vector<double> v;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string field = text.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !std::isfinite(x))
      v.clear(), start = text.size() + 1;
    else
      v.push_back(x), start = comma + 1;
  }
  const bool in_range = v.size() == 6 && std::all_of(v.begin(), v.begin() + 3, [](double x) { return std::abs(x) <= 1e5; }) &&
                        std::all_of(v.begin() + 3, v.end(), [](double a) { return std::abs(a) <= 360.0; });
  if (!in_range) {
    throw UsageError("--pose needs x,y,z,roll,pitch,yaw (metres within ±100000, degrees within ±360), got '" + text + "'");
  }
  if (!(v[2] > 0.0)) throw UsageError("--pose '" + text + "': the camera is not above the ground (z must be over 0 m)");
  const double deg = core::kRadiansPerDegree;
  return core::WorldFromCameraLooking(Eigen::Vector3d(v[0], v[1], v[2]), v[3] * deg, v[4] * deg, v[5] * deg);
}

// A still from inside a trunk shows bark: refused, naming the pose and the tree, before the
// rendering (the grove is built by then: where each tree stands is known only from it).
void CheckPosesOutsideTrunks(const std::vector<std::string>& texts, const std::vector<core::Rigid3d>& poses,
                             const scenes::Grove& grove) {
  const double radius = grove.options.trunk.radius_m.max;
  for (size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector3d& at = poses[k].translation;
    for (const scenes::TreeTruth& t : grove.trees) {
      const double off_axis = (at.head<2>() - t.base.head<2>()).norm();
      if (off_axis >= radius || at.z() < t.base.z() || at.z() > t.crown->TopZ()) continue;
      char why[200];
      std::snprintf(why, sizeof(why),
                    "': the camera is inside tree %d's trunk (%.3f m from its axis; a trunk's radius is up to %g m)", t.tree,
                    off_axis, radius);
      throw UsageError("--pose '" + texts[k] + why);
    }
  }
}

RunArgs ParseRunArgs(const std::string& command, const ParsedArgs& a) {
  RunArgs r;
  if (a.positional().size() > 1) throw UsageError(command + " takes one FILE");
  if (!a.positional().empty()) r.file = a.positional()[0];
  if (const auto out = a.OutPath("--out")) r.out = out->string();
  if (command == "run") {
    if (const auto shard = a.Value("--shard")) r.shard = ParseShard(*shard);
  }
  if (command == "render") {
    for (const std::string& pose : a.Values("--pose")) r.poses.push_back(ParsePose(pose)), r.pose_texts.push_back(pose);
  }
  return r;
}

// `grove run` of a real log (platform.type recording): the log imported into the run folder in
// place of a simulation (no grove, no truth/), then the pipeline on it.
int RunRecording(const Scenario& scenario, const std::string& resolved, core::RunFolder& run,
                 std::chrono::steady_clock::time_point start) {
  const RecordingSourceOptions& r = scenario.recording;
  core::WriteRecordingFile(run.dir(), core::files::kScenario, resolved);
  char text[512];
  if (r.format == RecordingFormat::kVelodynePcap) {
    importers::VelodyneImportOptions o;
    o.pcap = r.pcap, o.track = r.gnss;
    o.antenna_to_lidar_m = Eigen::Vector3d(r.offset_x_m, r.offset_y_m, r.offset_z_m);
    o.utm_zone = r.utm_zone, o.north = r.utm_north, o.max_gap_s = r.max_gap_s, o.gate.max_speed_m_s = r.max_speed_m_s;
    const importers::VelodyneImportSummary s = importers::ImportVelodynePcap(o, run.dir());
    std::snprintf(text, sizeof(text), "VLP-16 log: %ld returns in %d rotations over %.2f s, %d fixes%s%s", s.returns, s.scans,
                  s.duration_s, s.fixes, DroppedFixes(s, o.gate).c_str(), RepairedPackets(s).c_str());
  } else {
    const importers::SickImportSummary s = importers::ImportSickScans(r.csv, run.dir(), r.row_spacing_m);
    std::snprintf(text, sizeof(text), "LMS-200 log: %d scans of %d beams (%ld returns) over %.2f m", s.scans, s.beams_per_scan,
                  s.returns, s.row_length_m);
  }
  Progress progress("grove run: " + scenario.name);
  const std::string sensed = text + RunPipeline(scenario, run.dir(), &progress);
  run.Commit();
  progress.Done();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "grove run: %s: %s; %.2f s, peak memory %s\n", scenario.name.c_str(), sensed.c_str(), seconds,
               core::FormatBytes(static_cast<double>(core::PeakRssBytes())).c_str());
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace

// `grove run` and `grove scan`: every stage the scenario asks for, into one new run folder.
int RunCommand(const std::string& command, const std::vector<std::string>& args) {
  std::vector<OptionSpec> options = {{"--out", "a folder"}, {"--memory-budget", "a size"}, {"--disk-budget", "a size"}};
  if (command == "run") options.push_back({"--shard", "K/N"});
  if (command == "render") options.push_back({"--pose", "x,y,z,roll,pitch,yaw", nullptr, /*repeatable=*/true});
  const ParsedArgs a(command, args, options);
  if (a.help()) {
    std::cout << (command == "scan" ? kScanHelp : command == "render" ? kRenderHelp : kRunHelp);
    return 0;
  }
  const RunArgs parsed = ParseRunArgs(command, a);
  if (command != "run" && !parsed.file) throw UsageError(command + " takes a FILE");
  if (command == "render" && parsed.poses.empty()) throw UsageError("render needs at least one --pose");
  const auto start = std::chrono::steady_clock::now();
  core::WatchInterrupts();  // before any thread: Ctrl-C and SIGTERM remove the unfinished folder
  const DiskBudget disk = DiskBudget::For(parsed.out ? fs::path(*parsed.out) : fs::path("results"), a.Value("--disk-budget"));
  const ScenarioUse use = command == "scan" ? ScenarioUse::kScan : command == "render" ? ScenarioUse::kRender : ScenarioUse::kRun;
  Scenario scenario = LoadScenario(parsed.file ? fs::path(*parsed.file) : DefaultScenario(),
                                   MemoryBudget::Given(a.Value("--memory-budget")), &disk, use);
  if (parsed.shard.count > 1) {
    if (const std::string problem = ShardProblem(scenario, parsed.shard.count); !problem.empty()) {
      throw UsageError("--shard " + std::to_string(parsed.shard.index) + "/" + std::to_string(parsed.shard.count) + ": " +
                       problem);
    }
  }
  const std::string resolved = ResolvedScenarioYaml(scenario);
  core::RunFolder run(parsed.out ? fs::path(*parsed.out) : DefaultRunPath(scenario, resolved));

  if (command == "run" && scenario.platform.type == sim::PlatformType::kRecording)
    return RunRecording(scenario, resolved, run, start);
  Progress progress("grove " + command + ": " + scenario.name);
  progress.Step("building the grove");
  // Held until the sensors are done: the pipeline reads the Recording, not the grove.
  auto built = std::make_unique<const scenes::Grove>(scenes::BuildGrove(
      scenario.grove, scenario.seed, [&](const char* what, int done, int total) { progress.Update(what, done, total); }));
  const scenes::Grove& grove = *built;
  long leaves = 0;
  for (const auto& t : grove.trees) leaves += t.leaves;
  char built_text[200];
  std::snprintf(built_text, sizeof(built_text), "%zu trees, %ld leaves, %zu fruit (%d not placed), %zu triangles",
                grove.trees.size(), leaves, grove.fruits.size(), grove.fruit_placement_failures, grove.TriangleCount());
  progress.Step("writing the grove's truth (grove.glb, canopies, fruit)");
  core::WriteRecordingFile(run.dir(), core::files::kScenario, resolved);
  scenes::WriteGroveTruth(grove, run.dir());
  std::string sensed;
  if (scenario.scan.enabled) {
    progress.Step("the scan pass (LADAR, GPS)");
    const ScanSummary s = RunScanPass(scenario.scan, scenario.sensors, grove, scenario.seed, run.dir());
    char text[160];
    std::snprintf(text, sizeof(text), "; ladar %d scans, %ld of %ld beams returned; gps %d fixes", s.ladar.scans, s.ladar.returns,
                  s.ladar.beams, s.fixes);
    sensed = text;
    if (s.frames > 0) sensed += "; camera " + std::to_string(s.frames) + " frames";
  }
  if (command == "run" && scenario.platform.type != sim::PlatformType::kNone) {
    sim::SimulationInputs inputs = SimulationInputsOf(scenario, grove);
    const std::string platform(core::NameOf(scenario.platform.type));
    progress.Step("simulating the " + platform);
    inputs.progress = [&](const char* what, int done, int total) { progress.Update(what, done, total); };
    inputs.shard = parsed.shard;
    const sim::SimulationSummary s = sim::Simulate(inputs, run.dir());
    if (parsed.shard.count > 1) {
      core::WriteShard(run.dir(), {parsed.shard.index, parsed.shard.count, s.ladar_scans.first, s.ladar_scans.end, {}});
    }
    char text[256];
    std::snprintf(text, sizeof(text), "; %s %.1f s simulated: camera %d frames", platform.c_str(), s.simulated_s, s.frames);
    sensed += text;
    if (s.shots_planned > 0) {  // why there are more shots than asked for, and why some were not taken
      const double max_step_in = scenario.platform.arm.path.max_step_in;
      std::snprintf(text, sizeof(text), " (%d shots: %d on the zigzag", s.shots_planned, s.shots_planned - s.shots_added);
      sensed += text;
      if (s.shots_added > 0) {
        std::snprintf(text, sizeof(text), ", %d added so that no move exceeds max_step_in %s in", s.shots_added,
                      core::FormatReal(max_step_in).c_str());
        sensed += text;
      }
      std::snprintf(text, sizeof(text), "; %d unreachable: no joint angles put the camera there, arm/shots.csv)",
                    s.shots_unreachable);
      sensed += s.shots_unreachable > 0 ? std::string(text) : std::string("; every one reached)");
    }
    if (s.ladar.scans > 0) {
      std::snprintf(text, sizeof(text), ", ladar %d scans (%ld of %ld beams returned), gps %d fixes", s.ladar.scans,
                    s.ladar.returns, s.ladar.beams, s.fixes);
      sensed += text;
    }
    if (parsed.shard.count > 1) {
      sensed += "; shard " + std::to_string(parsed.shard.index) + " of " + std::to_string(parsed.shard.count) + ": scans " +
                std::to_string(s.ladar_scans.first) + " to " + std::to_string(s.ladar_scans.end - 1);
    }
  }
  if (command == "render") {
    CheckPosesOutsideTrunks(parsed.pose_texts, parsed.poses, grove);
    progress.Step("rendering the stills");
    RenderStills(scenario.sensors.camera, grove, scenario.seed, parsed.poses, run.dir());
    sensed += "; camera " + std::to_string(parsed.poses.size()) + " stills";
  } else {
    built.reset();
    ::malloc_trim(0);  // the grove's many small arrays return to the system, not to the heap's free lists
    sensed += RunPipeline(scenario, run.dir(), &progress);
  }
  progress.Step("moving the run folder into place");
  run.Commit();
  progress.Done();

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "grove %s: %s: %s%s; %.2f s, peak memory %s\n", command.c_str(), scenario.name.c_str(), built_text,
               sensed.c_str(), seconds, core::FormatBytes(static_cast<double>(core::PeakRssBytes())).c_str());
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace grove::app
