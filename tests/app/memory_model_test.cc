// The memory model and its budget: sizes parsed, a scenario over the budget refused at its key
// before any work, and the estimate within a stated factor of what `grove run` then measures.
#include "app/memory_model.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "app/cli.h"
#include "app/scenario.h"
#include "core/error.h"
#include "core/memory.h"
#include "scenes/grove.h"
#include "support/test_support.h"

namespace grove::app {
namespace {

using testing::RunGrove;
using testing::ScratchDir;
const auto Write = testing::WriteText;

std::string UsageText(const std::string& text) {
  try {
    MemoryBudget::Parse(text);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(MemoryBudgetTest, SizesTakeUnitsAndShares) {
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("8G").bytes, 8e9);
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("8GB").bytes, 8e9);
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("512MiB").bytes, 512.0 * 1024 * 1024);
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("1.5t").bytes, 1.5e12);
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("1000T").bytes, 1e15);
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("2000000").bytes, 2e6);
  EXPECT_DOUBLE_EQ(MemoryBudget::Parse("50%").bytes, 0.5 * static_cast<double>(core::PhysicalMemoryBytes()));
  EXPECT_EQ(MemoryBudget::Parse("8G").source, "--memory-budget 8G");
  for (const char* bad :
       {"", "G", "8X", "-1G", "0", "0G", "1.2.3G", "150%", "0%", "100k", "8 G", "100000000000000000000000", "1001T"}) {
    EXPECT_EQ(
        UsageText(bad),
        std::string("--memory-budget needs a size from 1M to 1000T such as 8G, 512M or 60% (of this machine's memory), not '") +
            bad + "'")
        << bad;
  }
}

TEST(MemoryBudgetTest, TheDefaultIsEightyPercentOrTheEnvironments) {
  ::unsetenv("GROVE_MEMORY_BUDGET");
  const double physical = static_cast<double>(core::PhysicalMemoryBytes());
  ASSERT_GT(physical, 0.0);
  EXPECT_DOUBLE_EQ(MemoryBudget::Default().bytes, 0.8 * physical);
  ::setenv("GROVE_MEMORY_BUDGET", "3G", 1);
  EXPECT_DOUBLE_EQ(MemoryBudget::Default().bytes, 3e9);
  EXPECT_EQ(MemoryBudget::Default().source, "GROVE_MEMORY_BUDGET 3G");
  ::setenv("GROVE_MEMORY_BUDGET", "lots", 1);
  EXPECT_THROW(MemoryBudget::Default(), UsageError);
  ::unsetenv("GROVE_MEMORY_BUDGET");
}

// The grove's size from its layouts equals what BuildGrove builds: exactly for the shell when
// every tree is laid out (the Mesh arrays hold no growth slack), within 3 % for the shoots (their
// tubes a measured mean), and within a few per cent from a sample.
TEST(MemoryModelTest, TheGrovesSizeIsWhatBuildGroveBuilds) {
  for (const scenes::CrownStructure structure : {scenes::CrownStructure::kShell, scenes::CrownStructure::kShoots}) {
    SCOPED_TRACE(std::string(core::NameOf(structure)));
    scenes::GroveOptions o;
    o.rows = 2;
    o.trees_per_row = 5;
    o.missing_fraction = 0.2;
    o.canopy.structure = structure;
    o.fruit.per_tree = 200;  // every one placed (the estimate counts each fruit asked for)
    const scenes::Grove grove = scenes::BuildGrove(o, 4);
    double leaves = 0, vertices = 0, triangles = 0, bytes = 0;
    for (const scenes::TreeTruth& t : grove.trees) leaves += t.leaves;
    for (const scenes::Part& p : grove.parts) {
      if (p.tree == 0) continue;  // the ground and the occluders are not the trees'
      const scenes::Mesh& m = p.mesh;
      vertices += static_cast<double>(m.VertexCount());
      triangles += static_cast<double>(m.TriangleCount());
      bytes += static_cast<double>(m.positions.capacity() * 12 + m.normals.capacity() * 12 + m.uvs.capacity() * 8 +
                                   m.ids.capacity() * 4 + m.triangles.capacity() * 12);
    }
    const scenes::GroveSize exact = scenes::EstimateGroveSize(o, 4);
    EXPECT_EQ(exact.laid_out, 10);
    EXPECT_EQ(exact.trees, static_cast<double>(grove.trees.size()));
    EXPECT_EQ(exact.leaves, leaves);
    EXPECT_EQ(grove.fruit_placement_failures, 0);
    const double tolerance = structure == scenes::CrownStructure::kShell ? 0.0 : 0.03;
    EXPECT_NEAR(exact.vertices / vertices, 1.0, tolerance);
    EXPECT_NEAR(exact.triangles / triangles, 1.0, tolerance);
    EXPECT_NEAR(exact.mesh_bytes / bytes, 1.0, tolerance);
    const scenes::GroveSize sampled = scenes::EstimateGroveSize(o, 4, 5);
    EXPECT_EQ(sampled.laid_out, 5);
    EXPECT_NEAR(sampled.leaves / leaves, 1.0, 0.35);
  }
}

// 64 × 63 trees (what the ranges allow) would need ~60 GB: refused at grove.rows, with the
// estimate and the budget, before any tree is laid out in full.
TEST(MemoryModelTest, AScenarioOverTheBudgetIsRefusedAtItsKey) {
  ScratchDir dir;
  Write(dir.path() / "big.yaml", "name: big\ngrove:\n  rows: 64\n  trees_per_row: 63\n");
  const auto r = RunGrove("validate big.yaml --memory-budget 8G", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::regex_match(r.err, std::regex("big\\.yaml:3:9: grove\\.rows: needs an estimated [0-9.]+ GB at building the "
                                                 "grove: the grove's meshes \\(4032 trees, [0-9.]+M leaves\\) [0-9.]+ GB, the "
                                                 "program [0-9]+ MB; more than the memory budget of 8\\.00 GB \\(--memory-budget "
                                                 "8G\\); make the grove or the recording smaller, or raise --memory-budget\n")))
      << r.err;
  // The same from `grove run`, and nothing made.
  const auto run = RunGrove("run big.yaml --out o --memory-budget 8G", dir.path());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, r.err);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));
  // A LADAR that records for hours: the volumetry's beams, at the key that sets the drive.
  Write(dir.path() / "long.yaml",
        "grove: {rows: 2, trees_per_row: 2, leaves: {area_density_m2_per_m3: 0.5}}\n"
        "platform: {type: vehicle, vehicle: {path: serpentine, alleys: 3, alley_step: 1, speed_mps: 0.01, camera: false}}\n"
        "sensors: {ladar: {pattern: spinning_3d, channels: 128, azimuth_steps: 4000, rate_hz: 20}}\n"
        "pipeline: {volumetry: {enabled: true}}\n");
  const auto ladar = RunGrove("validate long.yaml --memory-budget 8G", dir.path());
  EXPECT_EQ(ladar.exit_code, 2);
  EXPECT_NE(ladar.err.find("long.yaml:2:63: platform.vehicle.alleys: needs an estimated "), std::string::npos) << ladar.err;
  EXPECT_NE(ladar.err.find("at the pipeline: the volumetry's "), std::string::npos) << ladar.err;
  // Within the budget: valid.
  EXPECT_EQ(RunGrove("validate long.yaml --memory-budget 100T --disk-budget 1000T", dir.path()).exit_code, 0);
  EXPECT_EQ(
      RunGrove("validate big.yaml --memory-budget ten", dir.path()).err,
      "grove: --memory-budget needs a size from 1M to 1000T such as 8G, 512M or 60% (of this machine's memory), not 'ten'\n");
}

// What a run would write is held to the space free where its folder goes, or to --disk-budget:
// a scan of a 256-channel, 100-Hz LADAR for an hour (about 9 × 10^12 beams, petabytes) is refused
// before any work at the key that drives it, as is a small drive under a 12-MB budget.
TEST(MemoryModelTest, WhatARunWouldWriteIsHeldToTheFreeSpaceOrTheDiskBudget) {
  ScratchDir dir;
  Write(dir.path() / "huge.yaml",
        "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\nscan: {enabled: true, duration_s: 3600}\n"
        "sensors:\n  ladar: {pattern: spinning_3d, channels: 256, azimuth_steps: 100000, rate_hz: 100}\n");
  const auto huge = RunGrove("validate huge.yaml", dir.path());
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_TRUE(std::regex_match(huge.err, std::regex("huge\\.yaml:2:35: scan\\.duration_s: would write an estimated [0-9.]+ GB: "
                                                    "the LADAR's 9216000\\.00M beams [0-9.]+ GB, .* in about [0-9.e+]+ days; "
                                                    "more than the disk budget of [0-9.]+ [GTM]B \\(the space free at .*\\); "
                                                    "make the run smaller, or give --disk-budget\n")))
      << huge.err;
  Write(dir.path() / "block.yaml", core::ReadFile(std::filesystem::path(GROVE_SOURCE_DIR) / "tests/data/shard/block.yaml"));
  const auto small = RunGrove("run block.yaml --out o --disk-budget 12M", dir.path());
  EXPECT_EQ(small.exit_code, 2);
  // the shoots' grove truth (1.33M triangles, 64 MB) is the larger part, so grove.rows is named
  EXPECT_NE(small.err.find("block.yaml:6:9: grove.rows: would write an estimated "), std::string::npos) << small.err;
  EXPECT_NE(small.err.find("more than the disk budget of 12 MB (--disk-budget 12M)"), std::string::npos) << small.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));
  const auto memory = RunGrove("validate block.yaml --memory", dir.path());
  EXPECT_EQ(memory.exit_code, 0) << memory.err;
  EXPECT_NE(memory.out.find("estimated writes: "), std::string::npos) << memory.out;
  EXPECT_NE(memory.out.find("the LADAR's 87061 beams: 16 MB (platform.vehicle.alleys)"), std::string::npos) << memory.out;
  EXPECT_NE(memory.out.find("estimated time: about "), std::string::npos) << memory.out;
  EXPECT_EQ(RunGrove("validate block.yaml --disk-budget 50%", dir.path()).err,
            "grove: --disk-budget needs a size from 1M to 1000T such as 50G or 2T, not '50%'\n");
}

// A sweep point over the budget is refused at its sweep value (the 60 of [1, 60]).
TEST(MemoryModelTest, ASweepPointOverTheBudgetIsRefusedAtItsValue) {
  ScratchDir dir;
  Write(dir.path() / "s.yaml", "grove: {trees_per_row: 40}\nsweep:\n  grove.rows: [1, 60]\n");
  const auto r = RunGrove("validate s.yaml --memory-budget 2G", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:3:19: sweep.grove.rows: needs an estimated 13."), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than the memory budget of 2.00 GB"), std::string::npos) << r.err;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
constexpr bool kAddressSanitizer = false;
#endif

// The bytes "1.23 GB" / "456 MB" of a line's "peak memory …".
double PeakOf(const std::string& err) {
  std::smatch m;
  if (!std::regex_search(err, m, std::regex("peak memory ([0-9.]+) (GB|MB|kB)"))) return 0.0;
  const double scale = m[2] == "GB" ? 1e9 : m[2] == "MB" ? 1e6 : 1e3;
  return std::stod(m[1]) * scale;
}

// The estimate is within 1.33× of the peak `grove run` measures (its VmHWM), either way, for a
// LADAR block and a camera scenario. The model's units were measured on larger groves
// (bench/block_bench.cc); these small ones keep the test short.
TEST(MemoryModelTest, TheEstimateIsWithinAFactorOfTheMeasuredPeak) {
  if (kAddressSanitizer) {
    GTEST_SKIP() << "the model is of the plain build; AddressSanitizer's shadow memory and quarantine are not in it";
  }
  ScratchDir dir;
  const std::pair<const char*, const char*> scenarios[] = {
      {"ladar.yaml",
       "grove: {rows: 2, trees_per_row: 8, tree_spacing_m: 4.0, row_spacing_m: 6.0}\n"
       "platform: {type: vehicle, vehicle: {path: serpentine, alleys: 3, alley_step: 1, speed_mps: 1.0, camera: false}}\n"
       "sensors: {ladar: {beams: 361}}\n"
       "pipeline: {volumetry: {enabled: true}}\n"},
      {"camera.yaml",
       "grove: {rows: 1, trees_per_row: 6}\n"
       "platform: {type: vehicle, vehicle: {first_alley: 1, duration_s: 4}}\n"
       "sensors: {camera: {fps: 2}}\n"},
  };
  for (const auto& [name, yaml] : scenarios) {
    Write(dir.path() / name, yaml);
    const auto r = RunGrove(std::string("run ") + name + " --out " + name + ".run --quiet", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double measured = PeakOf(r.err);
    ASSERT_GT(measured, 0.0) << r.err;
    const double estimated = EstimateMemory(LoadScenario(dir.path() / name), 0).peak_bytes();
    EXPECT_GT(measured / estimated, 1.0 / 1.33) << name << ": measured " << measured << ", estimated " << estimated;
    EXPECT_LT(measured / estimated, 1.33) << name << ": measured " << measured << ", estimated " << estimated;
  }
}

}  // namespace
}  // namespace grove::app
