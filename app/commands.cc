#include "app/commands.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>
#include <string>
#include <vector>

#include "app/pipeline.h"
#include "app/progress.h"
#include "app/report.h"
#include "app/slurm.h"
#include "app/sweep.h"
#include "app/scenario.h"
#include "core/data_dir.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/rng.h"
#include "core/version.h"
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
  sweep FILE [-j N] [--out DIR] [--slurm [--submit] ...]
                         every point of the scenario's sweep: section, resumable, into
                         summary.csv; on this machine or as a Slurm job array
  figures DIR            matplotlib figures (PNG, SVG) of a run or sweep folder
  report DIR... [--out DIR]
                         one Markdown + HTML page of the headline numbers and figures of
                         every run and sweep folder at or under the DIRs
  import velodyne-pcap PCAP --gnss TRACK [--offset x,y,z] [--utm-zone 31N] [--out DIR]
                         a real VLP-16 capture and its survey track into a Recording
  import sick-scans CSV [--row-spacing M] [--out DIR]
                         real SICK LMS-200 scans along a row into a Recording

Run 'grove COMMAND --help' for a command's options. Any command takes --quiet: no progress
lines on standard error (the summary and errors stay).
exit codes: 0 ok, 2 bad input, 1 run-time failure
)";

constexpr const char* kValidateHelp = R"(usage: grove validate FILE

Checks a scenario file: syntax, keys (unknown ones get a "did you mean"), types and ranges.
Prints nothing and exits 0 when it is valid; prints every problem as
FILE:LINE:COL: key.path: message and exits 2 otherwise.
)";

constexpr const char* kRunHelp = R"(usage: grove run [FILE] [--out DIR] [--quiet]

Runs a scenario (default scenarios/quickstart.yaml) into a new run folder: the grove, the
platform's Recording (what its sensors logged), then every pipeline stage on that Recording,
scored against the truth. What lands there (README, "The run folder", has every column):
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
leaving the one-line summary and any error.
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

constexpr const char* kSweepHelp = R"(usage: grove sweep FILE [-j N] [--out DIR]
       grove sweep FILE --slurm [--submit] [--partition P] [--time T] [--array-max N]
                        [--max-running N] [--cpus-per-task N] [--out DIR]

Runs the cartesian product of the scenario's sweep: section (dotted keys to lists of values),
each point as 'grove run' would, in up to N parallel processes (default: the number of cores).
The sweep folder (default results/<name>/sweep) holds
  <id>/          one run folder per point, named by the hash of its resolved scenario
  summary.csv    point, status, the swept parameters and every metric, one row per point
  logs/<id>.log  each point's output
A point counts as done when its metrics.json exists; running the sweep again skips those and
redoes the rest, so an interrupted (even kill -9'd) sweep resumes where it stopped. Each point
runs under a claim (a lock in .claims/ held by the point's process): runners started on the
same folder share its points, and each waits for the others' before it writes summary.csv.
Exit 1 if a point failed.

On a Slurm cluster (the sweep folder on a file system the nodes share):
  --slurm           write slurm/array.sbatch, merge.sbatch and blocks.txt for the points not
                    done yet: array task K runs line K of blocks.txt with the same per-point
                    command and claims, one point at a time; merge.sbatch writes summary.csv
  --submit          also submit them (sbatch; the merge job after the whole array)
  --partition P     the partition (default: the cluster's default)
  --time T          the limit of one array task (default 1:00:00)
  --array-max N     at most N array tasks (default 1000): points are grouped into blocks
  --max-running N   at most N array tasks at once (sbatch --array=...%N)
  --cpus-per-task N cores per task for the renderer (default 1)
What the scripts run: --array-task K (one task's block, no summary) and --merge (the summary
alone; exit 1 if a point is missing).
)";

constexpr const char* kFiguresHelp = R"(usage: grove figures DIR

Draws the figures of a sweep folder (its summary.csv, and summary_by_seed.csv over a seed axis:
every headline metric against every swept parameter, each other axis as a series or a panel,
means with 95 % intervals over the seeds) or of a run folder (its metrics.json and stage files:
each method's errors, the reconstruction, the canopies and their GIS layers, tracking errors by
age, the mosaics, and what the sensors saw: frames beside their true depth and ids, the LADAR
cloud from above and from the side) into DIR/figures/ as PNG and SVG, with matplotlib
(/usr/bin/python3, Debian's python3-matplotlib). A figure that answers one of the dissertation's
is named after it (fig8-11_…, table9-1_…); figures/captions.json holds each one's caption (what
is shown, under which settings, n), which 'grove report' prints beneath it. They are made from
the folder's files alone: anyone with the folder can redraw them.
)";

constexpr const char* kReportHelp = R"(usage: grove report DIR... [--out DIR] [--claims FILE]

Finds the run folders (metrics.json or scenario.yaml) and sweep folders (summary.csv) at or under each DIR (four
levels down at most; a sweep's points count as the sweep) and writes, into --out (default
results/report),
  report.md     Markdown: per run, its scenario and a table of headline numbers per stage
                (reconstruction, volume, tracking, detection, mosaicing; a row per method);
                per sweep, a row per point with its parameters and each method's headline
  report.html   the same as one HTML page, with each run's grove in 3-D (three.js, offline):
                the glb, the LADAR returns, the reconstructed points and the paths, toggled
  viewer/       the 3-D view's script and each run's data (run-N.data.js)
  claims.md, claims.html
                with --claims FILE (or a DIR holding claims.yaml, as results/reference does):
                each dissertation claim, its quote, the published figure, what the testbed
                measured (mean ± 95 % over the seeds, n), the test and the verdict
                (reproduced, refuted, inconclusive, not measurable); report.* open with a
                one-line-a-claim summary
Each run's section says what drives its numbers (the camera's range and parallax, how many
trees were seen from enough sides, the truth control beside the real front end).
Each folder's figures/*.png (from 'grove figures') are linked, relative to the report. The
report is made from the folders alone, the same bytes each time.
)";

constexpr const char* kImportHelp = R"(usage: grove import velodyne-pcap PCAP --gnss TRACK [--offset x,y,z] [--utm-zone ZONE]
                                   [--max-gap S] [--out DIR]
       grove import sick-scans CSV [--row-spacing M] [--out DIR]

Makes a Recording of a real log, for the algorithms to read as they read a simulated one:
  ladar/scans.csv  every VLP-16 return (data packets on UDP port 2368; position packets skipped),
                   each firing with its own azimuth and time, on the track's clock (t = 0 at its
                   first fix), azimuth counter-clockwise from the sensor's forward axis
  gps/fixes.nmea   the track (text: UTC hhmmss.ss, local s, UTM easting, northing, altitude, s),
                   UTM → WGS84, moved from the antenna to the LiDAR, as GGA + RMC
  import.yaml      what was read and assumed: counts, the UTM zone, the offset, the origin and
                   the clock's UTC start (sensors.gps.utc_start_unix_s for a scenario)
Options:
  --offset x,y,z   antenna → LiDAR in metres, in the vehicle's frame (x along the travel, y left,
                   z up); default 0,0,0
  --utm-zone ZONE  the track's UTM zone and hemisphere, e.g. 31N (default) or 19S
  --max-gap S      the longest gap allowed between track fixes (default 2 s)
  --max-speed V    track fixes implying a faster move (m/s, 3D) are dropped, counted in
                   import.yaml; dropping more than 5 % refuses the track (default 10 m/s)
  --out DIR        the Recording's folder (default results/import/<pcap name>); never overwritten

sick-scans: SICK LMS-200 scans along a row (x mm from the scanner, y mm below it, z m along the
row; 8191 mm along a beam = no return) as a line_2d LADAR: ladar/scans.csv (t_s = the scan's
number: the log has no clock), odometry/positions.csv (the scanner's logged positions along +x,
instead of GPS) and import.yaml. --out as above (default results/import/<csv name>).
  --row-spacing M  the rows' spacing, the scanner driving the alley's centre: it stands at
                   y = -M/2 with the row's line at y = 0, and returns further than M from it (past
                   the far alley's centre: the next row, through gaps) are dropped as no return
)";

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool IsHelp(const std::string& arg) { return arg == "--help" || arg == "-h"; }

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
  if (!LoadScenario(args[0]).sweep.empty()) ExpandSweep(args[0]);  // every point a valid scenario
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

// "; N dropped (…)": the track fixes the gate dropped, the first lines named, or nothing.
std::string DroppedFixes(const importers::VelodyneImportSummary& s, const importers::TrackGate& gate) {
  if (s.dropped_lines.empty()) return "";
  std::string lines;
  for (size_t i = 0; i < s.dropped_lines.size() && i < 3; ++i) lines += (i ? ", " : "") + std::to_string(s.dropped_lines[i]);
  if (s.dropped_lines.size() > 3) lines += ", …";
  char text[160];
  std::snprintf(text, sizeof(text), " (%zu dropped: over %.1f m/s, track line%s %s)", s.dropped_lines.size(), gate.max_speed_m_s,
                s.dropped_lines.size() > 1 ? "s" : "", lines.c_str());
  return text;
}

// `grove run` of a real log (platform.type recording): the log imported into the run folder in
// place of a simulation (no grove, no truth/), then the pipeline on it.
int RunRecording(const Scenario& scenario, const std::string& resolved, core::RunFolder& run,
                 std::chrono::steady_clock::time_point start) {
  const RecordingSourceOptions& r = scenario.recording;
  core::WriteFileAtomic(run.dir() / "scenario.yaml", resolved);
  char text[256];
  if (r.format == "velodyne_pcap") {
    importers::VelodyneImportOptions o;
    o.pcap = r.pcap, o.track = r.gnss;
    o.antenna_to_lidar_m = Eigen::Vector3d(r.offset_x_m, r.offset_y_m, r.offset_z_m);
    o.utm_zone = r.utm_zone, o.north = r.utm_north, o.max_gap_s = r.max_gap_s, o.gate.max_speed_m_s = r.max_speed_m_s;
    const importers::VelodyneImportSummary s = importers::ImportVelodynePcap(o, run.dir());
    std::snprintf(text, sizeof(text), "VLP-16 log: %ld returns in %d rotations over %.2f s, %d fixes%s", s.returns, s.scans,
                  s.duration_s, s.fixes, DroppedFixes(s, o.gate).c_str());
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
  std::fprintf(stderr, "grove run: %s: %s; %.2f s\n", scenario.name.c_str(), sensed.c_str(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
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

  if (command == "run" && scenario.platform.type == "recording") return RunRecording(scenario, resolved, run, start);
  Progress progress("grove " + command + ": " + scenario.name);
  progress.Step("building the grove");
  const scenes::Grove grove = scenes::BuildGrove(scenario.grove, scenario.seed, [&](int done, int total) {
    progress.Update("building trees", done, total);
  });
  progress.Step("writing the grove's truth (grove.glb, canopies, fruit)");
  core::WriteFileAtomic(run.dir() / "scenario.yaml", resolved);
  scenes::WriteGroveTruth(grove, run.dir());
  std::string sensed;
  if (scenario.scan.enabled) {
    progress.Step("the scan pass (LADAR, GPS)");
    const ScanSummary s = RunScanPass(scenario.scan, scenario.sensors, grove, scenario.seed, run.dir());
    char text[160];
    std::snprintf(text, sizeof(text), "; ladar %d scans, %ld of %ld beams returned; gps %d fixes", s.ladar.scans,
                  s.ladar.returns, s.ladar.beams, s.fixes);
    sensed = text;
    if (s.frames > 0) sensed += "; camera " + std::to_string(s.frames) + " frames";
  }
  if (command == "run" && scenario.platform.type != "none") {
    sim::SimulationInputs inputs = SimulationInputsOf(scenario, grove);
    progress.Step("simulating the " + scenario.platform.type);
    inputs.progress = [&](const char* what, int done, int total) { progress.Update(what, done, total); };
    const sim::SimulationSummary s = sim::Simulate(inputs, run.dir());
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
  if (command != "render") sensed += RunPipeline(scenario, run.dir(), &progress);
  if (command == "render") {
    progress.Step("rendering the stills");
    RenderStills(scenario.sensors.camera, grove, scenario.seed, parsed.poses, run.dir());
    sensed += "; camera " + std::to_string(parsed.poses.size()) + " stills";
  }
  progress.Step("moving the run folder into place");
  run.Commit();
  progress.Done();

  long leaves = 0;
  for (const auto& t : grove.trees) leaves += t.leaves;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "grove %s: %s: %zu trees, %ld leaves, %zu fruit (%d not placed), %zu triangles%s; %.2f s\n",
               command.c_str(), scenario.name.c_str(), grove.trees.size(), leaves, grove.fruits.size(),
               grove.fruit_placement_failures, grove.TriangleCount(), sensed.c_str(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

// The number an option's `text` gives, in (0, max]; else a UsageError naming the option and range.
double PositiveOption(const std::string& option, const std::string& text, const char* unit, double max) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(x > 0.0 && x <= max)) {
    char range[48];
    std::snprintf(range, sizeof(range), "%g", max);
    throw UsageError(option + " needs " + unit + " in (0, " + range + "], got '" + text + "'");
  }
  return x;
}

int ImportSick(const std::vector<std::string>& args) {
  std::optional<std::string> csv, out;
  double row_spacing_m = 0.0;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw UsageError("--out needs a folder");
      out = args[++i];
    } else if (args[i] == "--row-spacing") {
      if (i + 1 >= args.size()) throw UsageError("--row-spacing needs metres");
      row_spacing_m = PositiveOption("--row-spacing", args[++i], "metres", 50.0);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("unknown option '" + args[i] + "' for import sick-scans");
    } else if (!csv) {
      csv = args[i];
    } else {
      throw UsageError("import sick-scans takes one CSV");
    }
  }
  if (!csv) throw UsageError("import sick-scans needs a CSV file");
  core::RunFolder run(out ? fs::path(*out) : fs::path("results/import") / fs::path(*csv).stem());
  const importers::SickImportSummary s = importers::ImportSickScans(*csv, run.dir(), row_spacing_m);
  run.Commit();
  std::fprintf(stderr, "grove import: %s: %d scans of %d beams (%ld returns) over %.2f m of row\n",
               fs::path(*csv).filename().c_str(), s.scans, s.beams_per_scan, s.returns, s.row_length_m);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

int Import(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (IsHelp(a)) {
      std::cout << kImportHelp;
      return 0;
    }
  }
  if (!args.empty() && args[0] == "sick-scans") return ImportSick({args.begin() + 1, args.end()});
  if (args.empty() || args[0] != "velodyne-pcap") {
    throw UsageError("import knows two formats: velodyne-pcap and sick-scans; see 'grove import --help'");
  }
  importers::VelodyneImportOptions o;
  std::optional<std::string> pcap, out;
  for (size_t i = 1; i < args.size(); ++i) {
    const auto value = [&](const char* what) -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(args[i] + " needs " + what);
      return args[++i];
    };
    if (args[i] == "--gnss") {
      o.track = value("a track file");
    } else if (args[i] == "--out") {
      out = value("a folder");
    } else if (args[i] == "--offset") {
      const std::string text = value("x,y,z in metres");
      double x = 0, y = 0, z = 0;
      char extra = 0;
      if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &extra) != 3 || !std::isfinite(x + y + z) ||
          std::abs(x) > 100 || std::abs(y) > 100 || std::abs(z) > 100) {
        throw UsageError("--offset needs x,y,z in metres, each within ±100, got '" + text + "'");
      }
      o.antenna_to_lidar_m = Eigen::Vector3d(x, y, z);
    } else if (args[i] == "--utm-zone") {
      const std::string text = value("a zone such as 31N");
      int zone = 0;
      char hemisphere = 0, extra = 0;
      if (std::sscanf(text.c_str(), "%d%c%c", &zone, &hemisphere, &extra) != 2 || zone < 1 || zone > 60 ||
          (hemisphere != 'N' && hemisphere != 'S')) {
        throw UsageError("--utm-zone needs a zone 1…60 and N or S, e.g. 31N, got '" + text + "'");
      }
      o.utm_zone = zone;
      o.north = hemisphere == 'N';
    } else if (args[i] == "--max-gap") {
      o.max_gap_s = PositiveOption("--max-gap", value("seconds"), "seconds", 3600.0);
    } else if (args[i] == "--max-speed") {
      o.gate.max_speed_m_s = PositiveOption("--max-speed", value("metres per second"), "m/s", 1000.0);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("unknown option '" + args[i] + "' for import velodyne-pcap");
    } else if (!pcap) {
      pcap = args[i];
    } else {
      throw UsageError("import velodyne-pcap takes one PCAP");
    }
  }
  if (!pcap) throw UsageError("import velodyne-pcap needs a PCAP file");
  if (o.track.empty()) throw UsageError("import velodyne-pcap needs --gnss TRACK");
  o.pcap = *pcap;
  const auto start = std::chrono::steady_clock::now();
  core::RunFolder run(out ? fs::path(*out) : fs::path("results/import") / o.pcap.stem());
  const importers::VelodyneImportSummary s = importers::ImportVelodynePcap(o, run.dir());
  run.Commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "grove import: %s: %d data packets (%d position packets skipped), %ld returns of %ld firings in %d "
               "rotations over %.2f s (%ld outside the track); %d fixes%s; %.2f s\n",
               o.pcap.filename().c_str(), s.data_packets, s.position_packets, s.returns, s.firings, s.scans, s.duration_s,
               s.outside_track, s.fixes, DroppedFixes(s, o.gate).c_str(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

// The number after option `args[i]`, from `low` to `high`.
int IntOption(const std::vector<std::string>& args, size_t i, int low, int high, const std::string& what) {
  char* end = nullptr;
  const long n = i + 1 < args.size() ? std::strtol(args[i + 1].c_str(), &end, 10) : 0;
  if (i + 1 >= args.size() || args[i + 1].empty() || *end != '\0' || n < low || n > high) {
    throw UsageError(args[i] + " needs " + what + " from " + std::to_string(low) + " to " + std::to_string(high));
  }
  return static_cast<int>(n);
}

int Sweep(const std::vector<std::string>& args) {
  std::optional<std::string> file, out;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool slurm = false, submit = false, merge = false;
  std::optional<int> array_task;
  SlurmOptions so;
  const auto value = [&](size_t i) -> const std::string& {
    if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
    return args[i + 1];
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (IsHelp(a)) {
      std::cout << kSweepHelp;
      return 0;
    }
    if (a == "--out") {
      out = value(i), ++i;
    } else if (a == "-j" || a == "--jobs") {
      jobs = IntOption(args, i, 1, 256, "a number of processes"), ++i;
    } else if (a == "--slurm") {
      slurm = true;
    } else if (a == "--submit") {
      submit = true;
    } else if (a == "--partition") {
      so.partition = value(i), ++i;
    } else if (a == "--time") {
      so.time = value(i), ++i;
    } else if (a == "--array-max") {
      so.array_max = IntOption(args, i, 1, 100000, "a number of array tasks"), ++i;
    } else if (a == "--max-running") {
      so.max_running = IntOption(args, i, 0, 100000, "a number of tasks at once (0: no limit)"), ++i;
    } else if (a == "--cpus-per-task") {
      so.cpus_per_task = IntOption(args, i, 1, 256, "a number of cores"), ++i;
    } else if (a == "--array-task") {
      array_task = IntOption(args, i, 0, 99999, "the array task's index ($SLURM_ARRAY_TASK_ID)"), ++i;
    } else if (a == "--merge") {
      merge = true;
    } else if (a.rfind("-", 0) == 0) {
      throw UsageError("unknown option '" + a + "' for sweep");
    } else if (!file) {
      file = a;
    } else {
      throw UsageError("sweep takes one FILE");
    }
  }
  if (!file) throw UsageError("sweep takes a FILE");
  if (submit && !slurm) throw UsageError("--submit goes with --slurm");
  if (!slurm && (!so.partition.empty() || so.time != SlurmOptions().time || so.array_max != SlurmOptions().array_max ||
                 so.max_running != 0 || so.cpus_per_task != 1)) {
    throw UsageError("--partition, --time, --array-max, --max-running and --cpus-per-task go with --slurm");
  }
  if (static_cast<int>(slurm) + static_cast<int>(array_task.has_value()) + static_cast<int>(merge) > 1) {
    throw UsageError("--slurm, --array-task and --merge exclude each other");
  }
  if (const std::string problem = SlurmOptionsProblem(so); !problem.empty()) throw UsageError(problem);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SweepPoint> points = ExpandSweep(*file);
  const Scenario scenario = LoadScenario(*file);
  const fs::path dir = out ? fs::path(*out) : fs::path("results") / scenario.name / "sweep";
  const std::string program = fs::read_symlink("/proc/self/exe").string();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  if (slurm) {
    const SlurmScripts s = WriteSlurmScripts(points, scenario.name, *file, dir, program, so);
    if (s.pending == 0) {
      WriteSweepSummary(points, dir);
      std::fprintf(stderr, "grove sweep: %s: all %zu points are done; nothing to submit\n", scenario.name.c_str(),
                   points.size());
      std::cout << (dir / "summary.csv").string() << std::endl;
      return 0;
    }
    std::fprintf(stderr, "grove sweep: %s: %d of %zu points not done: %d array task%s of up to %d point%s\n",
                 scenario.name.c_str(), s.pending, points.size(), s.tasks, s.tasks == 1 ? "" : "s", s.block,
                 s.block == 1 ? "" : "s");
    if (!submit) {
      std::cout << s.array.string() << "\n" << s.merge.string() << std::endl;
      return 0;
    }
    const SlurmJobs jobs = SubmitSlurm(s);
    std::fprintf(stderr, "grove sweep: submitted array job %s and merge job %s (after the array)\n",
                 jobs.array_job.c_str(), jobs.merge_job.c_str());
    std::cout << (dir / "summary.csv").string() << std::endl;
    return 0;
  }
  if (merge) {
    WriteSweepSummary(points, dir);
    int missing = 0;
    for (const SweepPoint& p : points) missing += PointDone(dir / p.id) ? 0 : 1;
    std::fprintf(stderr, "grove sweep: %s: summary of %zu points, %d missing\n", scenario.name.c_str(), points.size(),
                 missing);
    std::cout << (dir / "summary.csv").string() << std::endl;
    return missing > 0 ? 1 : 0;
  }
  const std::vector<SweepPoint> mine = array_task ? ArrayTaskPoints(points, dir, *array_task) : points;
  const SweepReport r = RunSweep(mine, dir, jobs, program, /*write_summary=*/!array_task);
  for (const std::string& f : r.failures) std::fprintf(stderr, "grove sweep: point %s\n", f.c_str());
  const std::string what = array_task ? scenario.name + " array task " + std::to_string(*array_task) : scenario.name;
  const std::string others = r.by_others > 0 ? ", " + std::to_string(r.by_others) + " by another runner" : "";
  std::fprintf(stderr, "grove sweep: %s: %d points: %d already done, %d run%s, %d failed; %d at a time; %.2f s\n",
               what.c_str(), r.points, r.already_done, r.ran, others.c_str(), r.failed, jobs, seconds());
  if (!array_task) std::cout << (dir / "summary.csv").string() << std::endl;
  return r.failed > 0 ? 1 : 0;
}

int Report(const std::vector<std::string>& args) {
  std::vector<fs::path> dirs;
  fs::path out = fs::path("results") / "report";
  std::optional<fs::path> claims;
  for (size_t i = 0; i < args.size(); ++i) {
    if (IsHelp(args[i])) {
      std::cout << kReportHelp;
      return 0;
    }
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw UsageError("--out needs a folder");
      out = args[++i];
    } else if (args[i] == "--claims") {
      if (i + 1 >= args.size()) throw UsageError("--claims needs a claims.yaml");
      claims = args[++i];
      if (!fs::is_regular_file(*claims)) throw UsageError("--claims: no file " + claims->string());
    } else if (args[i].rfind("-", 0) == 0) {
      throw UsageError("unknown option '" + args[i] + "' for report");
    } else {
      dirs.push_back(args[i]);
    }
  }
  if (dirs.empty()) throw UsageError("report takes one or more DIRs");
  for (const fs::path& d : dirs) {  // a folder of reference sweeps brings its claims
    if (!claims && fs::is_regular_file(d / "claims.yaml")) claims = d / "claims.yaml";
  }
  const ReportFiles r = WriteReport(FindResultFolders(dirs), out, claims);
  std::fprintf(stderr, "grove report: %d runs, %d sweeps%s\n", r.runs, r.sweeps,
               claims ? (", " + std::to_string(r.claims) + " dissertation claims").c_str() : "");
  std::cout << r.markdown.string() << "\n" << r.html.string() << std::endl;
  return 0;
}

// The figure script shipped with the program (core/data_dir.h).
fs::path FiguresScript() { return core::DataFile("scripts/grove_figures.py"); }

int Figures(const std::vector<std::string>& args) {
  if (args.size() == 1 && IsHelp(args[0])) {
    std::cout << kFiguresHelp;
    return 0;
  }
  if (args.size() != 1) throw UsageError("figures takes exactly one DIR");
  const fs::path dir = args[0];
  if (!fs::exists(dir / "summary.csv") && !fs::exists(dir / "metrics.json") && !fs::exists(dir / "scenario.yaml")) {
    throw core::InputError(core::Problem{dir.string(), 0, 0, "",
                                         "neither a sweep folder (summary.csv) nor a run folder (metrics.json, scenario.yaml)"});
  }
  const std::string script = FiguresScript().string(), python = "/usr/bin/python3";
  const pid_t pid = ::fork();
  if (pid < 0) throw core::RuntimeError("grove figures: cannot start " + python);
  if (pid == 0) {
    ::execl(python.c_str(), "python3", script.c_str(), dir.c_str(), static_cast<char*>(nullptr));
    std::fprintf(stderr, "grove figures: cannot run %s (install python3 and python3-matplotlib)\n", python.c_str());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}

}  // namespace

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const auto quiet = std::find(args.begin(), args.end(), "--quiet");
  if (quiet != args.end() && quiet != args.begin()) {  // any command's option: no progress lines
    Progress::SetQuiet(true);
    args.erase(quiet);
  }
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
    if (command == "sweep") return Sweep(rest);
    if (command == "figures") return Figures(rest);
    if (command == "report") return Report(rest);
    if (command == "import") return Import(rest);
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
