// What `grove run` and `grove sweep` leave in their folders when something else is there or when
// they are stopped: a sweep folder holds one sweep, an interrupted run removes its staging folder,
// and the staging folders of killed runs are removed by the next.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "support/test_support.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;
using testing::RunGrove;
using testing::ScratchDir;
const auto Write = testing::WriteText;

// A sweep folder holds one sweep: another scenario's, other keys', or one without a value it had
// is refused before any point runs (naming what differs); a sweep may grow.
TEST(RunFolderTest, ASweepFolderHoldsOneSweep) {
  ScratchDir dir;
  const std::string tiny = "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n";
  Write(dir.path() / "s.yaml", tiny + "sweep:\n  seed: [1, 2]\n");
  const auto first = RunGrove("sweep s.yaml --out sw --quiet", dir.path());
  ASSERT_TRUE(fs::exists(dir.path() / "sw/.inputs/axes.yaml")) << first.err;
  const std::pair<std::string, std::string> refused[] = {
      {tiny + "sweep:\n  grove.rows: [1, 2]\n", "sw: holds another sweep (it varies seed; this one varies grove.rows)"},
      {"grove: {trees_per_row: 2, leaves: {area_density_m2_per_m3: 0.2}}\nsweep:\n  seed: [1, 2]\n",
       "sw: holds a sweep of another scenario (grove.trees_per_row is 1 there, 2 here)"},
      {tiny + "sweep:\n  seed: [1]\n", "sw: holds another sweep (its seed takes 2, which this one does not)"},
  };
  for (const auto& [yaml, expected] : refused) {
    Write(dir.path() / "s.yaml", yaml);
    const auto r = RunGrove("sweep s.yaml --out sw", dir.path());
    EXPECT_EQ(r.exit_code, 2) << yaml;
    EXPECT_EQ(r.err, expected + "; choose another --out or remove it\n") << yaml;
  }
  Write(dir.path() / "s.yaml", tiny + "sweep:\n  seed: [1, 2, 3]\n");  // grown: taken
  const auto grown = RunGrove("sweep s.yaml --out sw --quiet", dir.path());
  EXPECT_EQ(grown.err.find("holds"), std::string::npos) << grown.err;
  EXPECT_NE(grown.err.find("3 points"), std::string::npos) << grown.err;
  fs::create_directories(dir.path() / "mine");
  Write(dir.path() / "mine/notes.txt", "mine");
  const auto foreign = RunGrove("sweep s.yaml --out mine", dir.path());
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_EQ(foreign.err, "mine: is not empty and holds no sweep; choose another --out or remove it\n");
}

// SIGTERM and Ctrl-C (SIGINT) on a run remove its unfinished folder and exit 143 and 130; a dead
// run's staging folder is removed by the next run beside it.
TEST(RunFolderTest, AnInterruptedRunLeavesNothingBehind) {
  ScratchDir dir;
  Write(dir.path() / "s.yaml", "grove: {rows: 4, trees_per_row: 8}\n");  // seconds to build
  for (const auto& [signal, code] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    // Started with both signals at their default (a shell's background job would ignore SIGINT),
    // signalled once its staging folder is there.
    const std::string binary = GROVE_BINARY, scenario = (dir.path() / "s.yaml").string(), out = (dir.path() / "out").string();
    const std::string err = (dir.path() / "err.txt").string();
    std::vector<std::string> args = {binary, "run", scenario, "--out", out};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, binary.c_str(), &files, &attributes, argv.data(), environ), 0);
    const auto staging = [&] {
      for (const auto& e : fs::directory_iterator(dir.path())) {
        if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
      }
      return false;
    };
    for (int wait = 0; wait < 1200 && !staging(); ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(staging()) << "the run made no staging folder";
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, code) << signal;
    std::ifstream in(err);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find(std::string("grove: ") + (code == 143 ? "terminated" : "interrupted") +
                        "; the unfinished run folder was removed\n"),
              std::string::npos)
        << text;
    EXPECT_FALSE(staging()) << signal;
    EXPECT_FALSE(fs::exists(dir.path() / "out"));
  }
  const fs::path dead = dir.path() / ".old.partial-999999999";  // no such process
  fs::create_directories(dead / "truth");
  fs::last_write_time(dead, fs::file_time_type::clock::now() - std::chrono::minutes(5));
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  ASSERT_EQ(RunGrove("run tiny.yaml --out next --quiet", dir.path()).exit_code, 0);
  EXPECT_FALSE(fs::exists(dead));
}

}  // namespace
}  // namespace grove::app
