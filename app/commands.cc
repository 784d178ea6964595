#include "app/commands.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/rng.h"
#include "core/version.h"
#include "scenes/grove.h"
#include "scenes/truth_writer.h"
#include "eval/recon_score.h"
#include "sim/simulate.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultScenario = "scenarios/quickstart.yaml";

// The quickstart in the working folder, else the one of the source tree this was built from.
fs::path DefaultScenario() {
  if (fs::exists(kDefaultScenario)) return kDefaultScenario;
  const fs::path built_from = fs::path(GROVE_SOURCE_DIR) / kDefaultScenario;
  return fs::exists(built_from) ? built_from : fs::path(kDefaultScenario);
}

constexpr const char* kMainHelp = R"(usage: grove [--help] [--version] COMMAND [ARGS]

Virtual Grove: a simulated citrus grove whose sensors feed real algorithms, scored
against the ground truth only a simulator knows.

commands:
  validate FILE          check a scenario; print every problem as FILE:LINE:COL: key: message
  run [FILE] [--out DIR] run every stage the scenario asks for into a new run folder
                         (default scenario: scenarios/quickstart.yaml)
  scan FILE [--out DIR]  the grove, then the LADAR and GPS carried along the scenario's
                         straight `scan:` pass
  render FILE --pose x,y,z,roll,pitch,yaw [--pose ...] [--out DIR]
                         camera stills of the scenario's grove

Run 'grove COMMAND --help' for a command's options.
exit codes: 0 ok, 2 bad input, 1 run-time failure
)";

constexpr const char* kValidateHelp = R"(usage: grove validate FILE

Checks a scenario file: syntax, keys (unknown ones get a "did you mean"), types and ranges.
Prints nothing and exits 0 when it is valid; prints every problem as
FILE:LINE:COL: key.path: message and exits 2 otherwise.
)";

constexpr const char* kRunHelp = R"(usage: grove run [FILE] [--out DIR]

Runs a scenario (default scenarios/quickstart.yaml) into a new run folder:
  scenario.yaml   the resolved scenario (every default, the seed, the program version)
  truth/          grove.glb, canopies.csv, fruits.csv, ids.yaml
  ladar/, gps/     when the scenario's scan: section is enabled (see 'grove scan --help')
The folder is results/<name>/<UTC time>-<hash>/ unless --out names one; an existing folder is
never reused. The run folder's path is the last line of standard output.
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

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool IsHelp(const std::string& arg) { return arg == "--help" || arg == "-h"; }

// Shows progress on stderr only when it is a terminal.
class Progress {
 public:
  Progress() : enabled_(::isatty(STDERR_FILENO) == 1) {}
  ~Progress() { Done(); }
  void Update(const std::string& what, int done, int total) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s %d/%d", what.c_str(), done, total);
    std::fflush(stderr);
    shown_ = true;
  }
  void Done() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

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
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(core::Fnv1a64(resolved)));
  const fs::path base = fs::path("results") / scenario.name / (UtcStamp() + "-" + std::string(hash, 8));
  fs::path path = base;
  for (int n = 2; fs::exists(path); ++n) path = base.string() + "-" + std::to_string(n);
  return path;
}

int Validate(const std::vector<std::string>& args) {
  if (args.size() == 1 && IsHelp(args[0])) {
    std::cout << kValidateHelp;
    return 0;
  }
  if (args.size() != 1) throw UsageError("validate takes exactly one FILE");
  LoadScenario(args[0]);
  return 0;
}

struct RunArgs {
  std::optional<std::string> file, out;
  std::vector<core::Rigid3d> poses;  // render: world_from_camera of each still
};

// "x,y,z,roll,pitch,yaw" in metres and degrees (see core::WorldFromCameraLooking).
core::Rigid3d ParsePose(const std::string& text) {
  std::vector<double> v;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string field = text.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !std::isfinite(x)) v.clear(), start = text.size() + 1;
    else v.push_back(x), start = comma + 1;
  }
  if (v.size() != 6) throw UsageError("--pose needs x,y,z,roll,pitch,yaw (metres, degrees), got '" + text + "'");
  const double deg = std::numbers::pi / 180.0;
  return core::WorldFromCameraLooking(Eigen::Vector3d(v[0], v[1], v[2]), v[3] * deg, v[4] * deg, v[5] * deg);
}

RunArgs ParseRunArgs(const std::string& command, const std::vector<std::string>& args) {
  RunArgs r;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw UsageError("--out needs a folder");
      r.out = args[++i];
    } else if (args[i] == "--pose" && command == "render") {
      if (i + 1 >= args.size()) throw UsageError("--pose needs x,y,z,roll,pitch,yaw");
      r.poses.push_back(ParsePose(args[++i]));
    } else if (args[i].rfind("--", 0) == 0) {
      throw UsageError("unknown option '" + args[i] + "' for " + command);
    } else if (!r.file) {
      r.file = args[i];
    } else {
      throw UsageError(command + " takes one FILE");
    }
  }
  return r;
}

// `grove run` and `grove scan`: every stage the scenario asks for, into one new run folder.
int Run(const std::string& command, const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (IsHelp(a)) {
      std::cout << (command == "scan" ? kScanHelp : command == "render" ? kRenderHelp : kRunHelp);
      return 0;
    }
  }
  const RunArgs parsed = ParseRunArgs(command, args);
  if (command != "run" && !parsed.file) throw UsageError(command + " takes a FILE");
  if (command == "render" && parsed.poses.empty()) throw UsageError("render needs at least one --pose");
  const auto start = std::chrono::steady_clock::now();
  Scenario scenario = LoadScenario(parsed.file ? fs::path(*parsed.file) : DefaultScenario());
  if (command == "scan") scenario.scan.enabled = true;
  if (command == "render") scenario.scan.enabled = false;  // stills only
  const std::string resolved = ResolvedScenarioYaml(scenario);
  core::RunFolder run(parsed.out ? fs::path(*parsed.out) : DefaultRunPath(scenario, resolved));

  Progress progress;
  const scenes::Grove grove = scenes::BuildGrove(scenario.grove, scenario.seed, [&](int done, int total) {
    progress.Update("building trees", done, total);
  });
  progress.Done();
  core::WriteFileAtomic(run.dir() / "scenario.yaml", resolved);
  scenes::WriteGroveTruth(grove, run.dir());
  std::string sensed;
  if (scenario.scan.enabled) {
    const ScanSummary s = RunScanPass(scenario.scan, scenario.sensors, grove, scenario.seed, run.dir());
    char text[160];
    std::snprintf(text, sizeof(text), "; ladar %d scans, %ld of %ld beams returned; gps %d fixes", s.ladar.scans,
                  s.ladar.returns, s.ladar.beams, s.fixes);
    sensed = text;
    if (s.frames > 0) sensed += "; camera " + std::to_string(s.frames) + " frames";
  }
  if (command == "run" && scenario.platform.type != "none") {
    sim::SimulationInputs inputs = SimulationInputsOf(scenario, grove);
    inputs.progress = [&](const char* what, int done, int total) { progress.Update(what, done, total); };
    const sim::SimulationSummary s = sim::Simulate(inputs, run.dir());
    progress.Done();
    char text[256];
    std::snprintf(text, sizeof(text), "; %s %.1f s simulated: camera %d frames", scenario.platform.type.c_str(),
                  s.simulated_s, s.frames);
    sensed += text;
    if (s.shots_planned > 0) {
      std::snprintf(text, sizeof(text), " (%d of %d shots unreachable)", s.shots_unreachable, s.shots_planned);
      sensed += text;
    }
    if (s.ladar.scans > 0) {
      std::snprintf(text, sizeof(text), ", ladar %d scans (%ld of %ld beams returned), gps %d fixes", s.ladar.scans,
                    s.ladar.returns, s.ladar.beams, s.fixes);
      sensed += text;
    }
  }
  if (scenario.pipeline.reconstruct.enabled && std::filesystem::exists(run.dir() / "camera/poses.tum")) {
    // The algorithms see the robot's log only; scoring alone reads truth/.
    const core::CameraRecording recording = core::LoadCameraRecording(run.dir());
    const auto results = algos::ReconstructPairs(recording, scenario.pipeline.reconstruct, scenario.seed);
    const auto scores = eval::ScoreReconstruction(results, run.dir());
    eval::WriteReconMetrics(scores, run.dir() / "metrics.json");
    const auto plucker = scores.find("plucker");
    if (plucker != scores.end()) {
      char text[160];
      std::snprintf(text, sizeof(text), "; recon plucker %.4f m rms over %d points (8-point %.4f m)",
                    plucker->second.rms_error_m, plucker->second.points, scores.at("eight_point_ransac").rms_error_m);
      sensed += text;
    }
  }
  if (command == "render") {
    RenderStills(scenario.sensors.camera, grove, scenario.seed, parsed.poses, run.dir());
    sensed += "; camera " + std::to_string(parsed.poses.size()) + " stills";
  }
  run.Commit();

  long leaves = 0;
  for (const auto& t : grove.trees) leaves += t.leaves;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "grove %s: %s: %zu trees, %ld leaves, %zu fruit (%d not placed), %zu triangles%s; %.2f s\n",
               command.c_str(), scenario.name.c_str(), grove.trees.size(), leaves, grove.fruits.size(),
               grove.fruit_placement_failures, grove.TriangleCount(), sensed.c_str(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || IsHelp(args[0])) {
      std::cout << kMainHelp;
      return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
      std::cout << "grove " << core::kVersion << "\n";
      return 0;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "validate") return Validate(rest);
    if (command == "run" || command == "scan" || command == "render") return Run(command, rest);
    throw UsageError("unknown command '" + command + "'; see 'grove --help'");
  } catch (const UsageError& e) {
    std::cerr << "grove: " << e.what() << "\n";
    return 2;
  } catch (const core::InputError& e) {
    for (const core::Problem& p : e.problems()) std::cerr << p.ToString() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grove: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace grove::app
