// A vehicle's drive in shards (`grove run --shard K/N`) and `grove merge`: each shard a run
// folder of its own, and the merged one the unsharded run's, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/file_io.h"
#include "support/test_support.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;
using testing::RunGrove;
using testing::ScratchDir;
const auto Write = testing::WriteText;

// A block of 3 rows of 3 trees, the vehicle down all 4 alleys (the Slurm test's too).
std::string Block() {
  return core::ReadFile(fs::path(GROVE_SOURCE_DIR) / "tests/data/shard/block.yaml");
}

// Every file under `a` and `b`, compared; "" when they hold the same files with the same bytes.
std::string Difference(const fs::path& a, const fs::path& b) {
  size_t files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path relative = e.path().lexically_relative(a);
    if (!fs::exists(b / relative)) return relative.string() + " is missing";
    if (core::ReadFile(e.path()) != core::ReadFile(b / relative)) return relative.string() + " differs";
    ++files;
  }
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(b)) {
    if (e.is_regular_file() && !fs::exists(a / e.path().lexically_relative(b))) return e.path().string() + " is extra";
  }
  return files > 10 ? "" : "too few files: " + std::to_string(files);
}

TEST(ShardTest, ThreeShardsMergedAreTheWholeDriveByteForByte) {
  ScratchDir dir;
  Write(dir.path() / "block.yaml", Block());
  const auto whole = RunGrove("run block.yaml --out whole --quiet", dir.path());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  int scans = 0;
  for (int k = 0; k < 3; ++k) {
    const std::string name = "s" + std::to_string(k);
    const auto r = RunGrove("run block.yaml --shard " + std::to_string(k) + "/3 --out " + name + " --quiet", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("; shard " + std::to_string(k) + " of 3: scans " + std::to_string(scans) + " to "), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(dir.path() / name / "metrics.json")) << "a shard is a run folder of its own";
    const std::string shard = core::ReadFile(dir.path() / name / "shard.yaml");
    scans = std::stoi(shard.substr(shard.find("end_scan: ") + 10));
  }
  // Given in any order.
  const auto merged = RunGrove("merge s2 s0 s1 --out merged --quiet", dir.path());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(Difference(dir.path() / "whole", dir.path() / "merged"), "");
}

TEST(ShardTest, WhatIsNoDrivesShardIsRefusedByName) {
  ScratchDir dir;
  Write(dir.path() / "block.yaml", Block());
  const std::pair<std::string, std::string> bad[] = {
      {"run block.yaml --shard 3/3", "grove: --shard needs K/N, shard K (from 0) of N from 2 to 64, not '3/3'\n"},
      {"run block.yaml --shard 1", "grove: --shard needs K/N, shard K (from 0) of N from 2 to 64, not '1'\n"},
      {"run block.yaml --shard 0/1", "grove: --shard needs K/N, shard K (from 0) of N from 2 to 64, not '0/1'\n"},
      {"run block.yaml --shard 0/5", "grove: --shard 0/5: the drive has 4 alleys, so at most 4 shards\n"},
      {"merge --out m", "grove: merge takes the shards' run folders\n"},
      {"merge block.yaml", "grove: merge needs --out DIR\n"},
  };
  for (const auto& [args, expected] : bad) {
    const auto r = RunGrove(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, expected) << args;
  }
  Write(dir.path() / "camera.yaml", "platform: {type: vehicle, vehicle: {path: serpentine, alleys: 2, alley_step: 1}}\n");
  EXPECT_EQ(RunGrove("run camera.yaml --shard 0/2", dir.path()).err,
            "grove: --shard 0/2: the camera is not sharded; set platform.vehicle.camera: false\n");
  Write(dir.path() / "arm.yaml", "platform: {type: arm}\n");
  EXPECT_EQ(RunGrove("run arm.yaml --shard 0/2", dir.path()).err,
            "grove: --shard 0/2: shards are of a vehicle's drive (platform.type: vehicle)\n");

  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(RunGrove("run block.yaml --shard " + std::to_string(k) + "/2 --out s" + std::to_string(k) + " --quiet", dir.path())
                  .exit_code,
              0);
  }
  ASSERT_EQ(RunGrove("run block.yaml --out whole --quiet", dir.path()).exit_code, 0);
  const std::pair<std::string, std::string> refused[] = {
      {"merge s0 --out m", "s0: missing: shard 1 (each of the 2 shards once)\n"},
      {"merge s0 s0 s1 --out m", "s0: given twice (each of the 2 shards once)\n"},
      {"merge s0 whole --out m", "whole: holds no shard.yaml: not a shard (grove run --shard K/N)\n"},
  };
  for (const auto& [args, expected] : refused) {
    const auto r = RunGrove(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, expected) << args;
    EXPECT_FALSE(fs::exists(dir.path() / "m")) << args;
  }
  // A shard whose truth or GPS is not shard 0's: changed, missing, or one more file.
  const std::string fruits = core::ReadFile(dir.path() / "s1/truth/fruits.csv");
  core::WriteFileAtomic(dir.path() / "s1/truth/fruits.csv", fruits + "0\n");
  EXPECT_EQ(RunGrove("merge s0 s1 --out m", dir.path()).err,
            "s1/truth/fruits.csv: differs from s0/truth/fruits.csv: every shard records the same GPS and truth of the whole "
            "drive\n");
  fs::rename(dir.path() / "s1/truth/fruits.csv", dir.path() / "fruits.csv");
  EXPECT_EQ(RunGrove("merge s0 s1 --out m", dir.path()).err, "s1/truth/fruits.csv: is missing, which s0 records\n");
  core::WriteFileAtomic(dir.path() / "s1/truth/fruits.csv", fruits);
  fs::create_directories(dir.path() / "s1/camera");
  core::WriteFileAtomic(dir.path() / "s1/camera/000000.png", "");
  EXPECT_EQ(RunGrove("merge s0 s1 --out m", dir.path()).err,
            "s1/camera/000000.png: is not in s0: the shards recorded different files\n");
  fs::remove_all(dir.path() / "s1/camera");
  EXPECT_FALSE(fs::exists(dir.path() / "m"));
  // A shard that lost half its scans: its shard.yaml holds the size and digest its run wrote.
  const std::string scans = core::ReadFile(dir.path() / "s1/ladar/scans.csv");
  core::WriteFileAtomic(dir.path() / "s1/ladar/scans.csv", scans.substr(0, scans.find('\n', scans.size() / 2) + 1));
  const auto cut = RunGrove("merge s0 s1 --out m", dir.path());
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_EQ(cut.err.rfind("s1/ladar/scans.csv: holds ", 0), 0u) << cut.err;
  EXPECT_NE(cut.err.find(" bytes (FNV-1a "), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("), s1/shard.yaml records " + std::to_string(scans.size()) + " ("), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("): changed or cut short since the shard ran; run it again\n"), std::string::npos) << cut.err;
  core::WriteFileAtomic(dir.path() / "s1/ladar/scans.csv", scans);
  const std::string shard_yaml = core::ReadFile(dir.path() / "s1/shard.yaml");
  core::WriteFileAtomic(dir.path() / "s1/shard.yaml", shard_yaml.substr(0, shard_yaml.find("\nfiles:") + 1));
  EXPECT_EQ(RunGrove("merge s0 s1 --out m", dir.path()).err,
            "s1/shard.yaml: files: missing: the size and digest of each joined file (a shard of an older grove: run it again)\n");
  core::WriteFileAtomic(dir.path() / "s1/shard.yaml", shard_yaml);
  fs::rename(dir.path() / "s1/truth/ladar_poses.tum", dir.path() / "poses.tum");
  EXPECT_EQ(RunGrove("merge s0 s1 --out m", dir.path()).err,
            "s1/truth/ladar_poses.tum: is missing, which s1/shard.yaml records: the shard lost it since its run\n");
  fs::rename(dir.path() / "poses.tum", dir.path() / "s1/truth/ladar_poses.tum");
  EXPECT_FALSE(fs::exists(dir.path() / "m"));
  // A shard of another scenario (its scenario.yaml differs).
  core::WriteFileAtomic(dir.path() / "s1/scenario.yaml", core::ReadFile(dir.path() / "s1/scenario.yaml") + "# edited\n");
  EXPECT_EQ(RunGrove("merge s0 s1 --out m", dir.path()).err, "s1: a shard of another scenario than s0\n");
}

}  // namespace
}  // namespace grove::app
