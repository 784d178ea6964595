// The `grove` command as a user meets it: exit codes, messages and what is left on disk.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/file_io.h"
#include "core/ids.h"
#include "core/png.h"
#include "core/recording.h"
#include "support/test_support.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;
using testing::RunGrove;
using testing::ScratchDir;

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// The one option parser every subcommand uses: aliases, repeats in order where an option may be
// repeated, a value that starts with '-', and each usage error's text.
TEST(ParsedArgsTest, OptionsPositionalsAndTheirErrors) {
  const std::vector<OptionSpec> options = {
      {"--out", "a folder"}, {"--jobs", "a number", "-j"}, {"--pose", "x,y,z", nullptr, /*repeatable=*/true}, {"--slurm"}};
  const ParsedArgs a("sweep", {"s.yaml", "-j", "3", "--out", "b/", "--pose", "-1,2,3", "--pose", "4,5,6", "--slurm"}, options);
  EXPECT_FALSE(a.help());
  EXPECT_EQ(a.positional(), std::vector<std::string>{"s.yaml"});
  EXPECT_EQ(a.Value("--out"), "b/");
  EXPECT_EQ(a.OutPath("--out"), fs::path("b"));
  EXPECT_EQ(a.Int("--jobs", 1, 8, "a number of processes", 1), 3);
  EXPECT_EQ(a.Values("--pose"), (std::vector<std::string>{"-1,2,3", "4,5,6"}));
  EXPECT_TRUE(a.Has("--slurm"));
  EXPECT_FALSE(ParsedArgs("sweep", {"s.yaml"}, options).Has("--slurm"));
  EXPECT_TRUE(ParsedArgs("sweep", {"--bogus", "--help"}, options).help());  // help before any check
  const auto error = [&](const std::vector<std::string>& args, auto use) {
    try {
      use(ParsedArgs("sweep", args, options));
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({"--fast"}, [](const ParsedArgs&) {}), "unknown option '--fast' for sweep");
  EXPECT_EQ(error({"--out"}, [](const ParsedArgs& p) { p.Value("--out"); }), "--out needs a folder");
  EXPECT_EQ(error({"-j", "0"}, [](const ParsedArgs& p) { p.Int("--jobs", 1, 8, "a number of processes", 1); }),
            "-j needs a number of processes from 1 to 8");
  EXPECT_EQ(error({"--jobs"}, [](const ParsedArgs& p) { p.Int("--jobs", 1, 8, "a number of processes", 1); }),
            "--jobs needs a number of processes from 1 to 8");
  EXPECT_EQ(error({"--out", "a", "--out", "b"}, [](const ParsedArgs&) {}),
            "--out given twice ('--out a', '--out b'): give it once");
  EXPECT_EQ(error({"-j", "1", "--jobs", "2", "-j", "3"}, [](const ParsedArgs&) {}),
            "--jobs given 3 times ('-j 1', '--jobs 2', '-j 3'): give it once");
  EXPECT_EQ(error({"--slurm", "--slurm"}, [](const ParsedArgs&) {}), "--slurm given twice ('--slurm', '--slurm'): give it once");
  EXPECT_EQ(error({"--out", "a\nb"}, [](const ParsedArgs& p) { p.OutPath("--out"); }),
            "--out 'a\\x0ab': holds a control character (\\x0a), which an output folder's path may not");
}

// Global options go before the command or among its arguments, once; a repeated option of any
// command is refused before any work, and so is an output path that cannot be one.
TEST(CliTest, GlobalOptionsAndRepeatedOrBadOutputPaths) {
  ScratchDir dir;
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  const auto quiet = RunGrove("--quiet run tiny.yaml --out q", dir.path());
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("building the grove"), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.out, "q\n");
  const auto slash = RunGrove("run tiny.yaml --out s/ --quiet", dir.path());
  EXPECT_EQ(slash.exit_code, 0) << slash.err;
  EXPECT_EQ(slash.out, "s\n");  // the run folder as made, without the slash
  EXPECT_TRUE(fs::exists(dir.path() / "s/scenario.yaml"));
  const std::string long_name(214, 'n');
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--quiet --quiet run tiny.yaml", "grove: --quiet given 2 times: give it once\n"},
           {"run tiny.yaml --out a --out b", "grove: --out given twice ('--out a', '--out b'): give it once\n"},
           {"sweep tiny.yaml -j 1 -j 2", "grove: --jobs given twice ('-j 1', '-j 2'): give it once\n"},
           {"run tiny.yaml --memory-budget 1e23",
            "grove: --memory-budget needs a size from 1M to 1000T such as 8G, 512M or 60% (of this machine's memory), not "
            "'1e23'\n"},
           {"run tiny.yaml --memory-budget 100000000000000000000000",
            "grove: --memory-budget needs a size from 1M to 1000T such as 8G, 512M or 60% (of this machine's memory), not "
            "'100000000000000000000000'\n"},
           {"run tiny.yaml --out 'a\nb'",
            "grove: --out 'a\\x0ab': holds a control character (\\x0a), which an output folder's path may not\n"},
           {"run tiny.yaml --out s/", "s: run folder exists already; choose another --out or remove it\n"},
           {"report s --out s", "s: run folder exists already; choose another --out or remove it\n"},
           {"run tiny.yaml --out " + long_name,
            "grove: --out '" + long_name +
                "': its last name is 214 bytes; at most 213 (its staging name adds 42 to the 255 a file system allows)\n"},
       }) {
    const auto r = RunGrove(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, expected) << args;
  }
  // Nothing was made by the refusals: the two runs' folders and the scenario alone.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"q", "s", "tiny.yaml"}));
}

// What `grove figures` cannot draw from is said in one line, never a traceback: a metrics.json
// of the right shape with a word for a number exits 2 naming the folder; a run with nothing to
// draw says so and exits 0. A run without sensors still has its grove to draw.
TEST(CliTest, FiguresSayWhatTheyCannotDrawInOneLine) {
  ScratchDir dir;
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  ASSERT_EQ(RunGrove("run tiny.yaml --out r --quiet", dir.path()).exit_code, 0);
  const auto grove = RunGrove("figures r", dir.path());
  EXPECT_EQ(grove.exit_code, 0) << grove.err;
  EXPECT_EQ(grove.err, "grove figures: 1 figure in r/figures\n");
  EXPECT_TRUE(fs::exists(dir.path() / "r/figures/grove_overview.png"));
  fs::remove_all(dir.path() / "r/figures");
  fs::remove(dir.path() / "r/truth/grove.glb");
  const auto nothing = RunGrove("figures r", dir.path());
  EXPECT_EQ(nothing.exit_code, 0) << nothing.err;
  EXPECT_EQ(nothing.err.rfind("grove figures: r: no figure to draw: ", 0), 0u) << nothing.err;
  Write(dir.path() / "r/metrics.json", R"({"recon": {"plucker": {"median_error_m": "x", "points": 3}}})");
  const auto word = RunGrove("figures r", dir.path());
  EXPECT_EQ(word.exit_code, 2);
  EXPECT_EQ(word.err.rfind("grove figures: r: cannot draw from its files: ", 0), 0u) << word.err;
  EXPECT_EQ(word.err.find("Traceback"), std::string::npos) << word.err;
  EXPECT_EQ(std::count(word.err.begin(), word.err.end(), '\n'), 1) << word.err;
}

// `grove figures` runs Debian's python3 whatever environment is active: a venv's python3 first in
// PATH (without matplotlib) and PYTHONHOME / PYTHONPATH pointing nowhere change nothing.
TEST(CliTest, FiguresIgnoreAnActivePythonEnvironment) {
  ScratchDir dir;
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  ASSERT_EQ(RunGrove("scan tiny.yaml --out r --quiet", dir.path()).exit_code, 0);  // a LADAR cloud to draw
  fs::create_directories(dir.path() / "venv/bin");
  fs::create_symlink("/usr/bin/python3", dir.path() / "venv/bin/python3");
  Write(dir.path() / "venv/pyvenv.cfg", "home = /usr/bin\ninclude-system-site-packages = false\n");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", ((dir.path() / "venv/bin").string() + ":" + path).c_str(), 1);
  ::setenv("VIRTUAL_ENV", (dir.path() / "venv").c_str(), 1);
  ::setenv("PYTHONHOME", "/nonexistent", 1);
  ::setenv("PYTHONPATH", "/nonexistent", 1);
  const auto r = RunGrove("figures r", dir.path());
  ::setenv("PATH", path.c_str(), 1);
  for (const char* name : {"VIRTUAL_ENV", "PYTHONHOME", "PYTHONPATH"}) ::unsetenv(name);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.path() / "r/figures/sensor_ladar_cloud.png")) << r.err << r.out;
}

struct BadScenario {
  const char* label;
  const char* yaml;      // nullptr: the file does not exist
  const char* expected;  // exact first line of stderr
  size_t size = 0;       // the file's bytes when `yaml` holds a NUL (0: up to the first)
};

const BadScenario kBadScenarios[] = {
    {"syntax error", "name: x\ngrove: {rows: 2\n", "bad.yaml:3:1: YAML syntax error: end of map flow not found"},
    {"unknown key, near miss", "name: x\ngrove:\n  rowz: 2\n",
     "bad.yaml:3:3: grove.rowz: unknown key 'rowz' (did you mean 'rows'?)"},
    {"wrong type", "grove:\n  trees_per_row: many\n", "bad.yaml:2:18: grove.trees_per_row: expected an integer, got 'many'"},
    {"out of range", "grove:\n  fruit: {ripe_fraction: 1.5}\n",
     "bad.yaml:2:26: grove.fruit.ripe_fraction: value 1.5 is out of range [0, 1]"},
    // What the run would find only after its work, known from the options.
    {"a camera stage without frames", "pipeline:\n  tracking: {enabled: true}\n",
     "bad.yaml:2:23: pipeline.tracking.enabled: needs camera frames, and nothing here makes them (platform.type none, no "
     "scan: pass with camera: true): an arm, a vehicle with its camera or scan.camera would"},
    {"the volumetry without a LADAR", "pipeline:\n  volumetry: {enabled: true}\n",
     "bad.yaml:2:24: pipeline.volumetry.enabled: needs a LADAR, and nothing here carries one (platform.type none, "
     "scan.enabled false): a vehicle or the scan: pass would"},
    {"a LADAR that drops every beam",
     "platform: {type: vehicle}\nsensors:\n  ladar: {noise: {dropout_probability: 1}}\npipeline:\n  volumetry: {enabled: true}\n",
     "bad.yaml:3:40: sensors.ladar.noise.dropout_probability: 1 drops every beam: the volumetry would have no return to read"},
    {"a camera mounted under the ground", "platform:\n  type: vehicle\n  vehicle: {camera_mount: {z_m: -5}}\n",
     "bad.yaml:3:33: platform.vehicle.camera_mount.z_m: puts the camera 4.50 m under the ground at its lowest (axle_height_m "
     "0.5 + z_m -5 - vibration 0)"},
    {"a LADAR whose range stops short of the crowns",
     "grove: {trees_per_row: 1, row_spacing_m: 6}\nplatform: {type: vehicle}\nsensors:\n  ladar: {max_range_m: 0.5}\n",
     "bad.yaml:4:24: sensors.ladar.max_range_m: the LADAR reaches 0.5 m, and the nearest crown passes at least 1.20 m from it "
     "(half the 6 m row spacing less the 1.8 m largest crown radius): it would see no tree"},
    {"arm shots under the ground", "platform:\n  type: arm\n  arm: {path: {center_height_m: 0.5, height_m: 3}}\n",
     "bad.yaml:3:33: platform.arm.path.center_height_m: the lowest shots are 1.00 m under the ground (center_height_m 0.5 less "
     "half of height_m 3)"},
    {"a grove with every tree missing", "grove:\n  missing_fraction: 1\n",
     "bad.yaml:2:21: grove.missing_fraction: 1 removes every tree: the grove would be empty"},
    {"crowns holding their neighbours' trunks, scored tree by tree",
     "grove:\n  tree_spacing_m: 0.5\nplatform: {type: vehicle}\npipeline:\n  volumetry: {enabled: true}\n",
     "bad.yaml:2:19: grove.tree_spacing_m: 0.5 m puts each trunk inside its neighbour's crown (radius from 1 m): the canopies "
     "cannot be scored tree by tree; set pipeline.volumetry.structure: hedgerow to score the rows as hedgerows"},
    {"tracking from a frame past the last",
     "platform:\n  type: vehicle\n  vehicle: {path: alley, duration_s: 1}\nsensors:\n  camera: {fps: 10}\npipeline:\n"
     "  tracking: {enabled: true, first_frame: 30}\n",
     "bad.yaml:7:42: pipeline.tracking.first_frame: 30 is past the last of the 11 frames the run records (frame 10; set by "
     "sensors.camera.fps)"},
    {"a latitude past UTM's band (the GIS layers are UTM)", "grove:\n  origin: {lat_deg: 88}\n",
     "bad.yaml:2:21: grove.origin.lat_deg: value 88 is out of range [-80, 84]"},
    {"negative spacing", "grove:\n  tree_spacing_m: -4\n",
     "bad.yaml:2:19: grove.tree_spacing_m: value -4 is out of range [0.5, 50]"},
    {"unknown model", "grove:\n  canopy: {model: gausian_crown}\n",
     "bad.yaml:2:19: grove.canopy.model: 'gausian_crown' is not one of: gaussian_crown, height_field "
     "(did you mean 'gaussian_crown'?)"},
    {"bad ladar setting", "sensors:\n  ladar: {beams: 0}\n",
     "bad.yaml:2:18: sensors.ladar.beams: value 0 is out of range [1, 100000]"},
    {"bad gps preset", "sensors:\n  gps:\n    preset: rtkk\n",
     "bad.yaml:3:13: sensors.gps.preset: 'rtkk' is not one of: rtk, dgps, standalone, custom (did you mean 'rtk'?)"},
    {"bad ladar noise", "sensors: {ladar: {noise: {dropout_probability: -0.1}}}\n",
     "bad.yaml:1:48: sensors.ladar.noise.dropout_probability: value -0.1 is out of range [0, 1]"},
    {"camera fx not positive", "sensors:\n  camera: {fx: 0}\n",
     "bad.yaml:2:16: sensors.camera.fx: value 0 is out of range [1, 100000]"},
    {"principal point outside", "sensors:\n  camera:\n    cx: 700\n",
     "bad.yaml:3:9: sensors.camera.cx: the principal point must lie inside the image: cx in [0, width]"},
    {"camera width zero", "sensors: {camera: {preset: custom, width: 0}}\n",
     "bad.yaml:1:43: sensors.camera.width: value 0 is out of range [1, 8192]"},
    {"unknown platform", "platform: {type: tractor}\n",
     "bad.yaml:1:18: platform.type: 'tractor' is not one of: none, arm, vehicle, recording"},
    {"vehicle speed zero", "platform:\n  vehicle: {speed_mps: 0}\n",
     "bad.yaml:2:24: platform.vehicle.speed_mps: value 0 is out of range [0.01, 10]"},
    {"empty file", "", "bad.yaml:1:1: the scenario is empty; expected a mapping such as 'name: my_run'"},
    {"not a mapping", "- 1\n- 2\n", "bad.yaml:1:1: a scenario is a mapping of keys to values"},
    {"missing file", nullptr, "bad.yaml: cannot open: No such file or directory"},
    {"bad volumetry grouping", "pipeline:\n  volumetry: {grouping: kmeans}\n",
     "bad.yaml:2:25: pipeline.volumetry.grouping: 'kmeans' is not one of: cluster, planting_map"},
    {"alley step out of range", "platform:\n  vehicle: {alley_step: 3}\n",
     "bad.yaml:2:25: platform.vehicle.alley_step: value 3 is out of range [1, 2]"},
    {"managed points without harris", "pipeline:\n  reconstruct: {features: sift, manage_points: true}\n",
     "bad.yaml:2:48: pipeline.reconstruct.manage_points: needs features: harris (points tracked by Lucas–Kanade)"},
    {"unknown pose noise", "platform:\n  arm: {reported_pose_error: {noise: uniform}}\n",
     "bad.yaml:2:38: platform.arm.reported_pose_error.noise: 'uniform' is not one of: gaussian, bounded"},
    {"too few matches per pair", "pipeline:\n  reconstruct: {max_matches_per_pair: 5}\n",
     "bad.yaml:2:39: pipeline.reconstruct.max_matches_per_pair: must be 0 (all) or at least 8 (the 8-point algorithm's minimum)"},
    {"tracks without guided matches", "pipeline:\n  reconstruct: {features: truth, tracks: true}\n",
     "bad.yaml:2:42: pipeline.reconstruct.tracks: chains guided matches: needs features: per_method or guided"},
    {"unknown tracker", "pipeline:\n  tracking: {trackers: klt}\n",
     "bad.yaml:2:24: pipeline.tracking.trackers: 'klt' is not one of: all, lk, lk_nodes, active_mesh, active_tree (did you mean "
     "'all'?)"},
    {"occluder spacing too small", "grove:\n  occluders: {spacing_m: 0.05}\n",
     "bad.yaml:2:26: grove.occluders.spacing_m: spacing_m must be 0 (no occluders) or at least 0.1"},
    {"occluder below the ground", "grove:\n  occluders: {length_m: 2.5}\n",
     "bad.yaml:2:25: grove.occluders.length_m: length_m must be shorter than pivot_height_m (the tip stays above the ground)"},
    {"unknown mosaic method", "pipeline:\n  mosaic: {methods: panorama}\n",
     "bad.yaml:2:21: pipeline.mosaic.methods: 'panorama' is not one of: all, crop_edge, crop_edge_gps, homography_chain, "
     "opencv_scans"},
    {"a recording without its log", "platform: {type: recording}\n",
     "bad.yaml: recording.pcap: platform.type recording with format velodyne_pcap needs the capture's path"},
    {"a row spacing below zero", "recording: {format: sick_scans, row_spacing_m: -1}\n",
     "bad.yaml:1:48: recording.row_spacing_m: value -1 is out of range [0, 50]"},
    {"vehicle alley outside the grove", "grove: {rows: 2}\nplatform:\n  type: vehicle\n  vehicle: {first_alley: 3}\n",
     "bad.yaml:4:26: platform.vehicle.first_alley: the path's last alley 3 is outside the grove: its 2 rows have "
     "alleys 0 (before the first row) to 2 (after the last)"},
    {"serpentine past the last alley",
     "grove: {rows: 3}\nplatform:\n  type: vehicle\n  vehicle: {path: serpentine, first_alley: 1, alleys: 3}\n",
     "bad.yaml:4:44: platform.vehicle.first_alley: the path's last alley 5 is outside the grove: its 3 rows have "
     "alleys 0 (before the first row) to 3 (after the last)"},
    {"scan: not a boolean", "scan: {enabled: sometimes}\n",
     "bad.yaml:1:17: scan.enabled: expected true or false, got 'sometimes'"},
    {"scan: negative speed", "scan:\n  speed_mps: -1\n", "bad.yaml:2:14: scan.speed_mps: value -1 is out of range [0, 30]"},
    {"seed: negative", "seed: -3\n", "bad.yaml:1:7: seed: expected an integer in [0, 18446744073709551615], got '-3'"},
    {"name: a mapping", "name: {a: 1}\n", "bad.yaml:1:7: name: expected a name, got a mapping"},
    {"control byte in a key (shown escaped)", "grove:\n  r\x02ows: 2\n",
     "bad.yaml:2:4: a control byte (\\x02): YAML text may not hold one"},
    // What yaml-cpp takes that YAML forbids, or that would lose data.
    {"a key given twice", "grove:\n  trees_per_row: 1\n  trees_per_row: 2\n",
     "bad.yaml:3:3: grove.trees_per_row: given twice in one mapping (first on line 2); YAML allows a key once, and only the "
     "first would be read"},
    {"a section given twice", "grove: {rows: 1}\nseed: 2\ngrove: {rows: 2}\n",
     "bad.yaml:3:1: grove: given twice in one mapping (first on line 1); YAML allows a key once, and only the first would be "
     "read"},
    {"a second document", "name: a\n---\nname: b\n",
     "bad.yaml:2:1: a second YAML document (after '---' or '...'): a file holds one, and the rest would be ignored"},
    {"content after the document's end", "name: a\n...\nseed: 2\n",
     "bad.yaml:3:1: a second YAML document (after '---' or '...'): a file holds one, and the rest would be ignored"},
    {"a NUL byte", "name: a\0b\n", "bad.yaml:1:8: a NUL byte (\\x00): YAML text may not hold one", 10},
    {"bytes that are not UTF-8", "name: caf\xe9\n", "bad.yaml:1:10: byte \\xe9 is not UTF-8: save the file as UTF-8"},
    {"a cut UTF-8 sequence", "grove: {rows: \xe2\x82}\n", "bad.yaml:1:15: byte \\xe2 is not UTF-8: save the file as UTF-8"},
    {"nested past 64 levels",
     "a: "
     "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"
     "]]]]]]]]]]]]]]]]]\n",
     "bad.yaml:1:1: a: nested more than 64 levels deep (a scenario needs a handful)"},
    {"aliases that expand past a million values",
     "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
     "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
     "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n",
     "bad.yaml:6:1: f: the document expands to more than 1000000 values (each use of an alias counts again)"},
    {"a number in hex", "grove: {row_spacing_m: 0x10}\n", "bad.yaml:1:24: grove.row_spacing_m: expected a number, got '0x10'"},
    {"a number spelled as a word", "grove: {row_spacing_m: infinity}\n",
     "bad.yaml:1:24: grove.row_spacing_m: expected a number, got 'infinity'"},
    {"an integer past 2^63", "grove: {rows: 9223372036854775808}\n",
     "bad.yaml:1:15: grove.rows: value 9223372036854775808 is out of range [1, 64]"},
    {"an integer far past its range", "grove: {rows: -99999999999999999999}\n",
     "bad.yaml:1:15: grove.rows: value -99999999999999999999 is out of range [1, 64]"},
    // What `run` found only after work began: validate finds it too.
    {"more leaves than the id scheme allows",
     "grove:\n  trees_per_row: 1\n  leaves: {leaf_length_m: 0.01, area_density_m2_per_m3: 20, shell_depth_m: 2}\n"
     "  canopy: {structure: shell}\n",
     "bad.yaml:3:57: grove.leaves.area_density_m2_per_m3: tree 1 would need 32312771 leaves, more than the id scheme's 65535 "
     "per tree; lower the density or the shell depth, or raise leaf_length_m"},
    {"more leaves on shoots than the id scheme allows",
     "grove:\n  trees_per_row: 1\n  leaves: {area_density_m2_per_m3: 20, shell_depth_m: 2}\n",
     "bad.yaml:3:36: grove.leaves.area_density_m2_per_m3: tree 1 would need 265766 leaves, more than the id scheme's 65535 "
     "per tree; lower the density or the shell depth, or raise shoots.leaf_length_m"},
    {"sweep not a mapping", "sweep: [1, 2]\n", "bad.yaml:1:8: sweep: expected a mapping of dotted keys to lists of values"},
    {"sweep value not a list", "sweep:\n  seed: 3\n",
     "bad.yaml:2:9: sweep.seed: expected a non-empty list of values, e.g. [0, 1, 2]"},
};

void PrintTo(const BadScenario& c, std::ostream* os) {
  *os << c.label;
}

class BadScenarioTest : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarioTest, ValidateAndRunExit2WithTheMessageAndWriteNothing) {
  const BadScenario& c = GetParam();
  ScratchDir dir;
  if (c.yaml) Write(dir.path() / "bad.yaml", std::string(c.yaml, c.size ? c.size : std::strlen(c.yaml)));
  for (const std::string command : {"validate bad.yaml", "run bad.yaml", "run bad.yaml --out out"}) {
    const auto r = RunGrove(command, dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.label << ": " << command;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.expected) << c.label << ": " << command;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(dir.path() / "results")) << c.label;
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << c.label;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadScenarioTest, ::testing::ValuesIn(kBadScenarios), [](const auto& info) {
  std::string name = info.param.label;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
});

// A real log that is not there: named, with its path resolved from the scenario's folder, by
// validate as by run, and nothing written.
TEST(CliTest, ARecordingsMissingLogIsNamedWithItsResolvedPath) {
  ScratchDir dir;
  fs::create_directories(dir.path() / "s");
  Write(dir.path() / "s/real.yaml", "platform: {type: recording}\nrecording: {format: sick_scans, csv: ../logs/row.csv}\n");
  for (const std::string command : {"validate s/real.yaml", "run s/real.yaml --out out"}) {
    const auto r = RunGrove(command, dir.path());
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err, "s/real.yaml: recording.csv: no such file: " + (dir.path() / "logs/row.csv").string() + "\n") << command;
    EXPECT_FALSE(fs::exists(dir.path() / "out"));
  }
}

// A sweep value that no point could run: 'validate' and 'sweep' name the value, and the sweep
// writes nothing. ('run' runs the scenario itself and leaves sweep: to 'grove sweep'.)
TEST(CliTest, BadSweepValuesAreNamedWhereTheyStand) {
  const std::pair<const char*, const char*> cases[] = {
      {"sweep:\n  pipeline.reconstruct.pixel_noise_px: [0, 100]\n",
       "bad.yaml:2:44: sweep.pipeline.reconstruct.pixel_noise_px: value 100 is out of range [0, 50]\n"},
      {"sweep:\n  grove.rowz: [1]\n", "bad.yaml:2:16: sweep.grove.rowz: unknown key 'rowz' (did you mean 'rows'?)\n"},
      {"sweep:\n  seed.x: [1]\n", "bad.yaml:2:12: sweep.seed.x: seed: expected an integer, got a mapping\n"},
      {"sweep:\n  grove.rows: [1, 99]\n  seed: [1, 2]\n",
       "bad.yaml:2:19: sweep.grove.rows: value 99 is out of range [1, 64] (at the point grove.rows=99, seed=1)\n"},
      {"sweep:\n  seed: [1, 1]\n",
       "bad.yaml:2:13: sweep.seed: value 1 makes the same scenario as 1 (the point would run twice); list each value once\n"},
      {"sweep:\n  grove.tree_spacing_m: [4, 4.0]\n  seed: [1, 2]\n",
       "bad.yaml:2:29: sweep.grove.tree_spacing_m: value 4.0 makes the same scenario as 4 (the point would run twice); list "
       "each value once\n"},
      {"sweep:\n  pipeline.tracking.features: [10, 20]\n",
       "bad.yaml:2:3: sweep.pipeline.tracking.features: no point's run reads pipeline.tracking.features "
       "(pipeline.tracking.enabled is false): every point would be the same run; enable what reads it or drop the key\n"},
      {"sweep:\n  platform.arm.path.shots: [4, 8]\n",
       "bad.yaml:2:3: sweep.platform.arm.path.shots: no point's run reads platform.arm.path.shots (platform.type is none): "
       "every point would be the same run; enable what reads it or drop the key\n"},
      {"grove:\n  trees_per_row: 1\n  canopy: {structure: shell}\nsweep:\n  grove.leaves.leaf_length_m: [0.07, 0.01]\n",
       "bad.yaml:5:38: sweep.grove.leaves.leaf_length_m: grove.leaves.area_density_m2_per_m3: tree 1 would need 969383 "
       "leaves, more than the id scheme's 65535 per tree; lower the density or the shell depth, or raise leaf_length_m\n"},
      {"grove:\n  trees_per_row: 1\nsweep:\n  grove.shoots.leaf_length_m: [0.1, 0.01]\n",
       "bad.yaml:4:37: sweep.grove.shoots.leaf_length_m: grove.leaves.area_density_m2_per_m3: tree 1 would need 969383 "
       "leaves, more than the id scheme's 65535 per tree; lower the density or the shell depth, or raise "
       "shoots.leaf_length_m\n"},
      {"sweep:\n  grove.leaves.angle_distribution: [spherical, planophile]\n",
       "bad.yaml:2:3: sweep.grove.leaves.angle_distribution: no point's run reads grove.leaves.angle_distribution "
       "(grove.canopy.structure is shoots: a shoot's leaves face as its phyllotaxis turns them): every point would be "
       "the same run; enable what reads it or drop the key\n"},
      {"grove:\n  canopy: {structure: shell}\nsweep:\n  grove.shoots.scaffolds: [2, 3]\n",
       "bad.yaml:4:3: sweep.grove.shoots.scaffolds: no point's run reads grove.shoots.scaffolds (grove.canopy.structure "
       "is shell): every point would be the same run; enable what reads it or drop the key\n"},
  };
  for (const auto& [yaml, expected] : cases) {
    ScratchDir dir;
    Write(dir.path() / "bad.yaml", yaml);
    for (const std::string command : {"validate bad.yaml", "sweep bad.yaml --out out", "sweep bad.yaml"}) {
      const auto r = RunGrove(command, dir.path());
      EXPECT_EQ(r.exit_code, 2) << command;
      EXPECT_EQ(r.err, expected) << command;
      EXPECT_FALSE(fs::exists(dir.path() / "out"));
      EXPECT_FALSE(fs::exists(dir.path() / "results"));
    }
  }
  ScratchDir dir;
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"sweep", "grove: sweep takes a FILE\n"},
           {"sweep s.yaml -j 0", "grove: -j needs a number of processes from 1 to 256\n"},
           {"sweep s.yaml -j", "grove: -j needs a number of processes from 1 to 256\n"},
           {"sweep s.yaml --fast", "grove: unknown option '--fast' for sweep\n"},
           {"figures", "grove: figures takes exactly one DIR\n"},
           {"figures nowhere",
            "nowhere: neither a sweep folder (summary.csv) nor a run folder (metrics.json, scenario.yaml)\n"}}) {
    const auto r = RunGrove(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, expected) << args;
  }
}

TEST(CliTest, ValidatePrintsEveryProblem) {
  ScratchDir dir;
  Write(dir.path() / "s.yaml", "grove:\n  rows: 0\n  row_spacing_m: x\n  leaves: {leaf_lenght_m: 1}\n");
  const auto r = RunGrove("validate s.yaml", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "s.yaml:2:9: grove.rows: value 0 is out of range [1, 64]\n"
            "s.yaml:3:18: grove.row_spacing_m: expected a number, got 'x'\n"
            "s.yaml:4:12: grove.leaves.leaf_lenght_m: unknown key 'leaf_lenght_m' (did you mean "
            "'leaf_length_m'?)\n");
}

// Each in a scratch folder of its own: RunGrove leaves .stdout and .stderr where it runs, and
// tests run in parallel.
TEST(CliTest, ValidScenarioValidatesSilently) {
  ScratchDir dir;
  const auto r = RunGrove("validate '" GROVE_SOURCE_DIR "/scenarios/quickstart.yaml'", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
}

// Every scenario the repository ships validates, sweeps and real logs (data/real) included.
TEST(CliTest, EveryShippedScenarioValidates) {
  ScratchDir dir;
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(GROVE_SOURCE_DIR "/scenarios")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".yaml") continue;
    const auto r = RunGrove("validate '" + entry.path().string() + "'", dir.path());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    ++checked;
  }
  EXPECT_GE(checked, 16);
}

TEST(CliTest, RunRefusesAnExistingFolderAndLeavesItAlone) {
  ScratchDir dir;
  Write(dir.path() / "s.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  fs::create_directories(dir.path() / "taken");
  Write(dir.path() / "taken/keep.txt", "mine");
  const auto r = RunGrove("run s.yaml --out taken", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "taken: run folder exists already; choose another --out or remove it\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path() / "taken"), fs::directory_iterator()), 1);
}

TEST(CliTest, RunWritesANewFolderEachTimeUnderResults) {
  ScratchDir dir;
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  const auto first = RunGrove("run tiny.yaml", dir.path());
  const auto second = RunGrove("run tiny.yaml", dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const std::string a = first.out.substr(0, first.out.size() - 1);  // last line, no newline
  const std::string b = second.out.substr(0, second.out.size() - 1);
  EXPECT_EQ(a.rfind("results/tiny/", 0), 0u) << a;  // the file's stem names the scenario
  EXPECT_NE(a, b);
  EXPECT_TRUE(fs::exists(dir.path() / a / "truth/grove.glb"));
  EXPECT_TRUE(fs::exists(dir.path() / b / "scenario.yaml"));
  EXPECT_NE(first.err.find("grove run: tiny: 1 trees"), std::string::npos) << first.err;
}

// Progress on stderr, a line per step when stderr is not a terminal; --quiet leaves the summary.
TEST(CliTest, RunShowsEachStepUnlessQuiet) {
  ScratchDir dir;
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 2, leaves: {area_density_m2_per_m3: 0.2}}\n");
  const auto r = RunGrove("run tiny.yaml --out a", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "grove run: tiny: building the grove");
  for (const char* line : {"\ngrove run: tiny: building trees 0/2 (0 %)\n", "\ngrove run: tiny: building trees 1/2 (50 %)",
                           "\ngrove run: tiny: writing the grove's truth (grove.glb, canopies, fruit)\n",
                           "\ngrove run: tiny: moving the run folder into place\ngrove run: tiny: 2 trees"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << line << " in\n" << r.err;
  }
  const auto quiet = RunGrove("run tiny.yaml --out b --quiet", dir.path());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.rfind("grove run: tiny: 2 trees", 0), 0u) << quiet.err;
  EXPECT_EQ(std::count(quiet.err.begin(), quiet.err.end(), '\n'), 1) << quiet.err;
}

// Without a FILE, `grove run` takes the quickstart (found beside the program, not in the working
// folder): a disk budget too small for it refuses it by its own path and numbers, before any work
// (QuickstartTest runs the same scenario to the end).
TEST(CliTest, RunWithoutAFileTakesTheQuickstart) {
  ScratchDir dir;  // no scenarios/ here: the program's own quickstart is found
  const auto r = RunGrove("run --out q --disk-budget 1M", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("scenarios/quickstart.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the camera's 61 frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "q"));
}

TEST(CliTest, ScanOutputDoesNotDependOnTheThreadCount) {
  ScratchDir dir;
  const std::string grove =
      "grove: {trees_per_row: 2, leaves: {area_density_m2_per_m3: 0.5}}\n"
      "scan: {duration_s: 4, speed_mps: 1.0}\n";
  Write(dir.path() / "one.yaml", "name: s\n" + grove + "sensors: {ladar: {threads: 1, noise: {dropout_probability: 0.1}}}\n");
  Write(dir.path() / "two.yaml", "name: s\n" + grove + "sensors: {ladar: {threads: 2, noise: {dropout_probability: 0.1}}}\n");
  const auto a = RunGrove("scan one.yaml --out a", dir.path());
  const auto b = RunGrove("scan two.yaml --out b", dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.err.find("ladar 20 scans"), std::string::npos) << a.err;
  for (const char* f :
       {"ladar/scans.csv", "gps/fixes.nmea", "truth/ladar_clean.csv", "truth/ladar_poses.tum", "truth/vehicle_path.tum"}) {
    std::ifstream fa(dir.path() / "a" / f), fb(dir.path() / "b" / f);
    const std::string ta((std::istreambuf_iterator<char>(fa)), {}), tb((std::istreambuf_iterator<char>(fb)), {});
    EXPECT_FALSE(ta.empty()) << f;
    EXPECT_EQ(ta, tb) << f;
  }
  EXPECT_EQ(RunGrove("scan", dir.path()).err, "grove: scan takes a FILE\n");
}

TEST(CliTest, RenderWritesStillsWithTheirTruth) {
  ScratchDir dir;
  Write(dir.path() / "r.yaml",
        "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 1}}\n"
        "sensors: {camera: {preset: dissertation_table_7_1}}\n");
  const auto r = RunGrove("render r.yaml --pose 0,-3,1.2,0,10,90 --pose 1,-3,1.2,0,0,100 --out s", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("camera 2 stills"), std::string::npos) << r.err;
  for (const char* f : {"camera/000000.png", "camera/000001.png", "camera/intrinsics.yaml", "camera/poses.tum",
                        "truth/depth/000001.png", "truth/ids/000001.png", "truth/camera_poses.tum"}) {
    EXPECT_TRUE(fs::exists(dir.path() / "s" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "s/ladar"));
  const auto bad = RunGrove("render r.yaml --pose 1,2,3 --out t", dir.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "grove: --pose needs x,y,z,roll,pitch,yaw (metres within ±100000, degrees within ±360), got '1,2,3'\n");
  EXPECT_FALSE(fs::exists(dir.path() / "t"));
  EXPECT_EQ(RunGrove("render r.yaml --out t", dir.path()).err, "grove: render needs at least one --pose\n");
}

// A tree of the shoots structure: its branches are their own id class (core/ids.h's kBranch) in
// the camera's ids and in the LADAR's truth, beside its leaves, fruit and trunk.
TEST(CliTest, BranchesHaveTheirOwnIdClassInTheCameraAndTheLadar) {
  ScratchDir dir;
  Write(dir.path() / "b.yaml",
        "grove: {trees_per_row: 1, canopy: {structure: shoots, height_m: [2.5, 2.5], radius_m: [1.2, 1.2]},\n"
        "        leaves: {area_density_m2_per_m3: 1.5}}\n"
        "scan: {duration_s: 4, speed_mps: 0.5, start_x_m: -1}\n"
        "sensors: {camera: {preset: dissertation_table_7_1}, ladar: {beams: 361}}\n");
  const auto r = RunGrove("render b.yaml --pose 0,-2.6,1.0,0,10,90 --out s", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const core::Image ids = core::ReadPng(dir.path() / "s/truth/ids/000000.png");
  std::map<core::IdClass, int> pixels;
  for (size_t i = 0; i + 3 < ids.data.size(); i += 4) ++pixels[core::ClassOfId(core::IdFromRgba(ids.data.data() + i))];
  EXPECT_GT(pixels[core::IdClass::kBranch], 0);
  EXPECT_GT(pixels[core::IdClass::kLeaf], pixels[core::IdClass::kBranch]);
  EXPECT_GT(pixels[core::IdClass::kFruit], 0);
  const auto scan = RunGrove("scan b.yaml --out l", dir.path());
  ASSERT_EQ(scan.exit_code, 0) << scan.err;
  std::map<core::IdClass, int> beams;
  for (const core::CleanBeam& b : core::ReadCleanBeams(dir.path() / "l")) {
    ++beams[core::ClassOfId(b.id)];
    if (core::ClassOfId(b.id) == core::IdClass::kBranch) {
      EXPECT_EQ(core::TreeOfId(b.id), 1u);
    }
  }
  EXPECT_GT(beams[core::IdClass::kBranch], 0);
  EXPECT_GT(beams[core::IdClass::kLeaf], beams[core::IdClass::kBranch]);
  EXPECT_NE(core::ReadFile(dir.path() / "l/truth/ids.yaml").find("branch: 6"), std::string::npos);
}

TEST(CliTest, AnArmScanOfATreeThatIsNotThereStopsTheRunAndLeavesNothing) {
  ScratchDir dir;  // the grove decides which trees exist, so this is found when the run builds it
  Write(dir.path() / "a.yaml", "grove: {trees_per_row: 1}\nplatform: {type: arm, arm: {path: {tree: 5}}}\n");
  const auto r = RunGrove("run a.yaml --out out --quiet", dir.path());  // the error alone
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "platform.arm.path.tree: tree 5 is not in the grove\n");
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename(), "a.yaml");
}

// The Recording's and the command line's references cannot drift either: each page is what its
// command prints, and the files page lists every file of core/recording.h.
TEST(CliTest, TheFilesAndHelpReferencesAreTheCodes) {
  ScratchDir dir;
  for (const auto& [command, page] :
       {std::pair<const char*, const char*>{"files --markdown", "recording.md"}, {"help --markdown", "cli.md"}}) {
    const auto r = RunGrove(command, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, core::ReadFile(std::string(GROVE_SOURCE_DIR "/docs/reference/") + page))
        << "regenerate it: build/app/grove " << command << " > docs/reference/" << page;
  }
  const std::string files = core::ReadFile(GROVE_SOURCE_DIR "/docs/reference/recording.md");
  for (const core::RecordingFile& f : core::RecordingFiles())
    EXPECT_NE(files.find("| `" + std::string(f.path) + "` | "), std::string::npos) << f.path;
  const auto score = RunGrove("help score", dir.path());
  EXPECT_EQ(score.exit_code, 0);
  EXPECT_EQ(score.out, RunGrove("score --help", dir.path()).out);
  EXPECT_EQ(RunGrove("help", dir.path()).out, RunGrove("--help", dir.path()).out);
  const auto unknown = RunGrove("help scour", dir.path());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "grove: unknown command 'scour'; see 'grove --help'\n");
  EXPECT_EQ(RunGrove("help score --markdown", dir.path()).err,
            "grove: --markdown prints every command: give no COMMAND with it\n");
  EXPECT_EQ(RunGrove("files x", dir.path()).err, "grove: files takes no argument but --markdown\n");
}

// The scenario reference cannot drift: docs/reference/scenario.md is what `grove keys --markdown`
// prints, and every key `grove keys` lists, each set to its default in one file, is a scenario
// `grove validate` takes (the reader knows every key the reference names, at the type it says).
TEST(CliTest, TheKeyReferenceIsTheCodesAndEveryKeyReadsBack) {
  ScratchDir dir;
  const auto markdown = RunGrove("keys --markdown", dir.path());
  ASSERT_EQ(markdown.exit_code, 0) << markdown.err;
  EXPECT_EQ(markdown.out, core::ReadFile(GROVE_SOURCE_DIR "/docs/reference/scenario.md"))
      << "regenerate it: build/app/grove keys --markdown > docs/reference/scenario.md";
  // Every key of a tree's shoots, leaves, fruit and trunk says what its default rests on: a
  // published citrus measurement, or "assumption".
  std::istringstream page(markdown.out);
  int sourced = 0;
  for (std::string row; std::getline(page, row);) {
    for (const char* part : {"| `grove.shoots.", "| `grove.fruit.per_tree`", "| `grove.fruit.radius_m`",
                             "| `grove.trunk.radius_m`", "| `grove.leaves.leaf_length_m`", "| `grove.leaves.area_density"}) {
      if (row.rfind(part, 0) != 0) continue;
      ++sourced;
      EXPECT_GT(row.size() - row.rfind("| ", row.size() - 3), 4u) << row;  // a source cell that is not empty
    }
  }
  EXPECT_EQ(sourced, 17);
  const auto plain = RunGrove("keys", dir.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  std::istringstream lines(plain.out.substr(0, plain.out.find("\n\nchecked across keys:")));
  std::string yaml, line;
  std::vector<std::string> previous;
  int keys = 0;
  while (std::getline(lines, line)) {
    const size_t type = line.find("  "), value = line.find("  default "), allowed = line.find("  allowed ");
    ASSERT_TRUE(type != std::string::npos && value != std::string::npos && allowed != std::string::npos) << line;
    const std::string path = line.substr(0, type), given = line.substr(value + 10, allowed - value - 10);
    std::vector<std::string> parts;
    for (size_t start = 0; start <= path.size();) {
      const size_t dot = std::min(path.find('.', start), path.size());
      parts.push_back(path.substr(start, dot - start));
      start = dot + 1;
    }
    size_t common = 0;
    while (common + 1 < parts.size() && common + 1 < previous.size() && parts[common] == previous[common]) ++common;
    for (size_t i = common; i + 1 < parts.size(); ++i) yaml += std::string(2 * i, ' ') + parts[i] + ":\n";
    if (given != "(none)") yaml += std::string(2 * (parts.size() - 1), ' ') + parts.back() + ": " + given + "\n";
    previous = parts;
    ++keys;
  }
  EXPECT_GT(keys, 250);
  int rows = 0;  // the page's table rows: one a key
  for (size_t at = markdown.out.find("\n| `"); at != std::string::npos; at = markdown.out.find("\n| `", at + 1)) ++rows;
  EXPECT_EQ(rows, keys);
  Write(dir.path() / "every.yaml", yaml);
  const auto every = RunGrove("validate every.yaml", dir.path());
  EXPECT_EQ(every.exit_code, 0) << every.err << "\n" << yaml;
  // The ranges a user looks for, said.
  EXPECT_NE(markdown.out.find("| `grove.fruit.per_tree` | integer | `435` | 0 … 2000 |  |"), std::string::npos);
  EXPECT_NE(markdown.out.find("| `grove.leaves.area_density_m2_per_m3` | number | `4` | 0 … 20 | m²/m³ |"), std::string::npos);
  EXPECT_NE(markdown.out.find("65535, the id scheme's 16 instance bits"), std::string::npos);
}

TEST(CliTest, HelpVersionAndUsageErrors) {
  ScratchDir dir;
  const fs::path here = dir.path();
  EXPECT_EQ(RunGrove("--version", here).out, "grove 0.1.0\n");
  const auto help = RunGrove("--help", here);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("validate FILE"), std::string::npos);
  EXPECT_NE(RunGrove("run --help", here).out.find("usage: grove run"), std::string::npos);
  EXPECT_NE(RunGrove("validate --help", here).out.find("usage: grove validate"), std::string::npos);
  const auto unknown = RunGrove("frobnicate", here);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "grove: unknown command 'frobnicate'; see 'grove --help'\n");
  EXPECT_EQ(RunGrove("run --bogus", here).err, "grove: unknown option '--bogus' for run\n");
  EXPECT_EQ(RunGrove("", here).exit_code, 2);
}

}  // namespace
}  // namespace grove::app
