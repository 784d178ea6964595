#include "app/scenario.h"
#include "app/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "algos/mosaic/sequence_mosaic.h"
#include "algos/recon/two_view_pipeline.h"
#include "algos/tracking/sequence_tracking.h"
#include "algos/volumetry/volumetry.h"
#include "app/pipeline.h"
#include "app/scan_pass.h"
#include "core/error.h"
#include "core/recording.h"
#include "support/test_support.h"
#include "scenes/grove.h"
#include "sensors/camera.h"
#include "sensors/gps.h"
#include "sensors/ladar.h"
#include "sim/simulate.h"

namespace grove::app {
namespace {

// The first problem `use` throws as "key: message", or "" when it accepts the options.
template <typename Use>
std::string FirstProblem(Use&& use) {
  try {
    use();
  } catch (const core::InputError& e) {
    return e.problems().front().ToString();
  }
  return "";
}

// Options built in code meet the same ranges as a scenario file's, where they are used: each entry
// point names the key under its place in a scenario.
TEST(ValidateTest, EveryEntryChecksTheOptionsItIsGiven) {
  scenes::GroveOptions grove;
  grove.rows = 0;
  EXPECT_EQ(FirstProblem([&] { scenes::BuildGrove(grove, 1); }), "grove.rows: value 0 is out of range [1, 64]");
  sensors::GpsOptions gps;
  gps.rate_hz = 0.0;
  EXPECT_EQ(FirstProblem([&] {
              sensors::SimulateGps(
                  gps, core::LocalFrame(core::Geodetic{}), [](double) { return Eigen::Vector3d::Zero(); }, 0.0, 1.0, 1);
            }),
            "sensors.gps.rate_hz: value 0 is out of range [0.01, 100]");
  sensors::LadarOptions ladar;
  ladar.beams = 0;
  EXPECT_EQ(FirstProblem([&] { ladar.Validate(); }), "sensors.ladar.beams: value 0 is out of range [1, 100000]");
  sensors::CameraOptions camera;
  camera.fps = 0.0;
  EXPECT_EQ(FirstProblem([&] { camera.Validate(); }), "sensors.camera.fps: value 0 is out of range [0.01, 1000]");
  sim::SimulationInputs simulation;
  simulation.platform.type = sim::PlatformType::kVehicle;
  simulation.platform.vehicle.speed_mps = 0.0;
  EXPECT_EQ(FirstProblem([&] { sim::Simulate(simulation, "unused"); }),
            "platform.vehicle.speed_mps: value 0 is out of range [0.01, 10]");
  ScanOptions scan;
  scan.speed_mps = 31.0;
  EXPECT_EQ(FirstProblem([&] { scan.Validate(); }), "scan.speed_mps: value 31 is out of range [0, 30]");

  const core::CameraRecording nothing;
  algos::ReconstructOptions recon;
  recon.features = static_cast<algos::FrontEnd>(8);  // past the enum's names
  EXPECT_EQ(FirstProblem([&] { algos::ReconstructPairs(nothing, recon, 1, {}, {}); }),
            "pipeline.reconstruct.features: '8' is not one of: per_method, guided, unguided, harris, sift, orb, akaze, truth");
  algos::TrackingOptions tracking;
  tracking.first_frame = -1;
  EXPECT_EQ(FirstProblem([&] { algos::TrackSequence(nothing, tracking, 1, {}); }),
            "pipeline.tracking.first_frame: value -1 is out of range [0, 1000000]");
  algos::MosaicOptions mosaic;
  mosaic.max_frames = -2;
  EXPECT_EQ(FirstProblem([&] { algos::MosaicSequence(nothing, mosaic, "", {}); }),
            "pipeline.mosaic.max_frames: value -2 is out of range [0, 1000000]");
  algos::VolumetryOptions volumetry;
  volumetry.raster_cell_m = 0.0;
  EXPECT_EQ(FirstProblem([&] { algos::RunVolumetry({}, volumetry); }),
            "pipeline.volumetry.raster_cell_m: value 0 is out of range [0.05, 100]");
  EXPECT_EQ(FirstProblem([&] { algos::VolumetryOptions().Validate(); }), "");  // the defaults are valid
}

TEST(ScenarioTest, DefaultsResolveAndReadBackIdentically) {
  const Scenario s = ParseScenario("name: t\nseed: 5\ngrove: {rows: 2}\n", "t.yaml");
  EXPECT_EQ(s.grove.rows, 2);
  EXPECT_EQ(s.grove.trees_per_row, 3);
  const std::string resolved = ResolvedScenarioYaml(s);
  EXPECT_NE(resolved.find("program_version: "), std::string::npos);
  EXPECT_NE(resolved.find("sun_azimuth_deg: 135"), std::string::npos);
  const Scenario again = ParseScenario(resolved, "resolved.yaml");
  EXPECT_EQ(ResolvedScenarioYaml(again), resolved);
}

// The crown structure sets the fruit's defaults: a mature orange's on shoots, the old shell's own
// (60 a tree, 35–45 mm) on the shell, so a shell scenario written before the shoots reads as it
// did; what the file gives still wins, and a resolved scenario reads back the same.
TEST(ScenarioTest, TheStructureSetsTheFruitsDefaults) {
  const Scenario shoots = ParseScenario("grove: {rows: 1}\n", "t.yaml");
  EXPECT_EQ(shoots.grove.canopy.structure, scenes::CrownStructure::kShoots);
  EXPECT_EQ(shoots.grove.fruit.per_tree, 435);
  EXPECT_EQ(shoots.grove.fruit.radius_m.min, 0.029);
  EXPECT_EQ(shoots.grove.fruit.radius_m.max, 0.037);
  const Scenario shell = ParseScenario("grove: {canopy: {structure: shell}}\n", "t.yaml");
  EXPECT_EQ(shell.grove.fruit.per_tree, 60);
  EXPECT_EQ(shell.grove.fruit.radius_m.min, 0.035);
  EXPECT_EQ(shell.grove.fruit.radius_m.max, 0.045);
  EXPECT_EQ(shell.grove.fruit.ripe_fraction, 0.7);
  const Scenario given = ParseScenario("grove: {canopy: {structure: shell}, fruit: {per_tree: 7}}\n", "t.yaml");
  EXPECT_EQ(given.grove.fruit.per_tree, 7);
  EXPECT_EQ(given.grove.fruit.radius_m.max, 0.045);
  const std::string resolved = ResolvedScenarioYaml(shell);
  EXPECT_EQ(ResolvedScenarioYaml(ParseScenario(resolved, "resolved.yaml")), resolved);
}

TEST(ScenarioTest, NameDefaultsToTheGivenName) {
  EXPECT_EQ(ParseScenario("seed: 1\n", "x.yaml", "from_stem").name, "from_stem");
  EXPECT_EQ(ParseScenario("name: own\n", "x.yaml", "from_stem").name, "own");
}

TEST(ScenarioTest, CrossFieldChecksNameTheirKey) {
  try {
    ParseScenario("grove:\n  canopy:\n    height_m: [1.0, 2.0]\n    skirt_height_m: [0.5, 0.9]\n", "c.yaml");
    FAIL();
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].line, 4);
    EXPECT_EQ(e.problems()[0].key, "grove.canopy.skirt_height_m");
  }
}

// Over a seed axis: each combination of the other parameters gets the mean, the 95 % t interval's
// half-width and n of every numeric metric; a missing point is left out; text metrics are not averaged.
// A point is done when its metrics.json holds a section of every stage that runs on its Recording:
// not `{}`, not the camera's conditions alone, not text that is not JSON.
TEST(SweepPointTest, DoneOnlyWithEveryStagesSection) {
  testing::ScratchDir dir;
  const std::filesystem::path point = dir.path() / "p";
  PipelineOptions pipeline;
  pipeline.reconstruct.enabled = pipeline.tracking.enabled = true;
  core::WriteRecordingFile(point, core::files::kCameraPoses, "0 0 0 0 0 0 0 1\n");
  const auto done_with = [&](const std::string& metrics) {
    core::WriteRecordingFile(point, core::files::kMetrics, metrics);
    return PointDone(point, pipeline);
  };
  EXPECT_FALSE(PointDone(point, pipeline)) << "no metrics.json";
  EXPECT_FALSE(done_with("{}"));
  EXPECT_FALSE(done_with("{\"camera\": {\"frames\": 2}}"));
  EXPECT_FALSE(done_with("{\"recon\": {}}")) << "tracking's section missing";
  EXPECT_FALSE(done_with("not json"));
  EXPECT_TRUE(done_with("{\"camera\": {}, \"recon\": {}, \"tracking\": {}}"));
  EXPECT_EQ(StageSections(pipeline, point), (std::vector<std::string>{"recon", "tracking"}));
  pipeline.volumetry.enabled = true;  // no LADAR in this Recording: volumetry does not run
  EXPECT_TRUE(PointDone(point, pipeline));
  pipeline = PipelineOptions{};
  EXPECT_FALSE(PointDone(point, pipeline)) << "a run that measures nothing writes no metrics.json";
}

TEST(SweepSummaryTest, SeedsAggregateToMeanAndInterval) {
  const auto point = [](const char* seed, const char* noise) {
    return SweepPoint{{{"seed", seed}, {"pipeline.reconstruct.pixel_noise_px", noise}}, "", "", {}};
  };
  const std::vector<SweepPoint> points = {point("1", "0"), point("2", "0"), point("3", "0"), point("1", "2"), point("2", "2")};
  const std::vector<std::map<std::string, std::string>> rows = {{{"a", "1"}, {"b", "guided"}},
                                                                {{"a", "2"}, {"b", "guided"}},
                                                                {{"a", "3"}, {"b", "guided"}},
                                                                {{"a", "5"}, {"b", "guided"}},
                                                                {}};
  const std::string csv = SeedSummaryCsv(points, rows, {"a", "b"});
  char expected_ci[64];
  std::snprintf(expected_ci, sizeof(expected_ci), "%.17g",
                4.303 * std::sqrt(2.0 / 2.0 / 3.0));  // t(2) · √(Σ(x − x̄)² / (n − 1) / n)
  EXPECT_EQ(csv, std::string("pipeline.reconstruct.pixel_noise_px,seeds,a.mean,a.ci95,a.n\n") + "0,3,2," + expected_ci + ",3\n" +
                     "2,1,5,,1\n");
  // A null (not measured) is left out of n, and does not make the metric text.
  const std::vector<std::map<std::string, std::string>> with_null = {
      {{"a", "1"}}, {{"a", "null"}}, {{"a", "3"}}, {{"a", "5"}}, {{"a", "null"}}};
  char null_ci[64];
  std::snprintf(null_ci, sizeof(null_ci), "%.17g", 12.706 * std::sqrt(2.0 / 1.0 / 2.0));  // {1, 3}: t(1) · √(2 / 1 / 2)
  EXPECT_EQ(
      SeedSummaryCsv(points, with_null, {"a"}),
      std::string("pipeline.reconstruct.pixel_noise_px,seeds,a.mean,a.ci95,a.n\n") + "0,3,2," + null_ci + ",2\n" + "2,2,5,,1\n");
  // A combination none of whose points is done yet is one row with nothing measured.
  EXPECT_EQ(SeedSummaryCsv({point("1", "4"), point("2", "4")}, {{}, {}}, {"a"}),
            "pipeline.reconstruct.pixel_noise_px,seeds\n4,0\n");
  // No seed axis: nothing to aggregate.
  EXPECT_EQ(SeedSummaryCsv({SweepPoint{{{"grove.rows", "1"}}, "", "", {}}}, {{{"a", "1"}}}, {"a"}), "");
}

}  // namespace
}  // namespace grove::app
