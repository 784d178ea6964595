// What `grove run` and `grove sweep` leave in their folders when something else is there or when
// they are stopped: a sweep folder holds one sweep, an interrupted run removes its staging folder,
// and the staging folders of killed runs (and only those) are removed by the next.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/file_io.h"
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

// Whether `dir` holds a staging folder of a run folder named `name`.
bool HasStaging(const fs::path& dir, const std::string& name) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind("." + name + ".partial-", 0) == 0) return true;
  }
  return false;
}

// Starts `command` (found on PATH) with its stderr into `err`, its stdout discarded, and SIGINT and
// SIGTERM at their default (a shell's background job would ignore SIGINT); -1 when it cannot.
pid_t Spawn(std::vector<std::string> command, const std::string& err) {
  std::vector<char*> argv;
  for (std::string& a : command) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setpgroup(&attributes, 0);  // a group of its own: signalled as one with its children
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, argv[0], &files, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  return started == 0 ? pid : -1;
}

// SIGTERM and Ctrl-C (SIGINT) on a run remove its unfinished folder and exit 143 and 130; a
// user's folder named like a staging folder is left alone by the next run beside it.
TEST(RunFolderTest, AnInterruptedRunLeavesNothingBehind) {
  ScratchDir dir;
  Write(dir.path() / "s.yaml", "grove: {rows: 4, trees_per_row: 8}\n");  // seconds to build
  for (const auto& [signal, code] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    // Signalled once its staging folder is there.
    const std::string binary = GROVE_BINARY, scenario = (dir.path() / "s.yaml").string(), out = (dir.path() / "out").string();
    const std::string err = (dir.path() / "err.txt").string();
    const pid_t pid = Spawn({binary, "run", scenario, "--out", out}, err);
    ASSERT_GT(pid, 0);
    const auto staging = [&] { return HasStaging(dir.path(), "out"); };
    for (int wait = 0; wait < 1200 && !staging(); ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(staging()) << "the run made no staging folder";
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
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
  // A user's folder that only looks like a staging folder is not the program's to remove.
  const fs::path lookalike = dir.path() / ".old.partial-999999999";
  fs::create_directories(lookalike / "truth");
  fs::last_write_time(lookalike, fs::file_time_type::clock::now() - std::chrono::minutes(5));
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  ASSERT_EQ(RunGrove("run tiny.yaml --out next --quiet", dir.path()).exit_code, 0);
  EXPECT_TRUE(fs::exists(lookalike / "truth"));
}

// A run beside a live one in another PID namespace (as on another node's container: its pid is
// nobody here) and beside a user's look-alikes of temporaries leaves all of them alone, and the
// live run finishes; a run killed with SIGKILL (no clean-up) has its staging removed by the next.
TEST(RunFolderTest, ARunRemovesOnlyTheStagingOfDeadRuns) {
  ScratchDir dir;
  if (std::system("unshare --pid --fork true 2>/dev/null") != 0) GTEST_SKIP() << "unshare --pid needs root here";
  Write(dir.path() / "s.yaml", "grove: {rows: 4, trees_per_row: 8}\n");  // seconds to build
  Write(dir.path() / "tiny.yaml", "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n");
  Write(dir.path() / "db.tmp-2024-01-05.sql", "user data");
  fs::create_directories(dir.path() / ".thesis.partial-2024/chapters");
  Write(dir.path() / ".thesis.partial-2024/chapters/ch1.tex", "chapter");
  Write(dir.path() / "summary.csv.tmp-999999999", "half");
  for (const char* p : {"db.tmp-2024-01-05.sql", ".thesis.partial-2024", "summary.csv.tmp-999999999"}) {
    fs::last_write_time(dir.path() / p, fs::file_time_type::clock::now() - std::chrono::hours(2));
  }
  const auto wait_for_staging = [&](const std::string& name) {
    for (int wait = 0; wait < 1200 && !HasStaging(dir.path(), name); ++wait)
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    return HasStaging(dir.path(), name);
  };
  const std::string binary = GROVE_BINARY, scenario = (dir.path() / "s.yaml").string();
  const pid_t killed =
      Spawn({binary, "run", scenario, "--out", (dir.path() / "killed").string()}, (dir.path() / "k.err").string());
  ASSERT_TRUE(wait_for_staging("killed"));
  ::kill(killed, SIGKILL);
  ::waitpid(killed, nullptr, 0);
  ASSERT_TRUE(HasStaging(dir.path(), "killed"));  // SIGKILL leaves it
  const pid_t live = Spawn(
      {"unshare", "--pid", "--fork", "--kill-child", binary, "run", scenario, "--out", (dir.path() / "live").string(), "--quiet"},
      (dir.path() / "live.err").string());
  ASSERT_TRUE(wait_for_staging("live"));
  ::kill(-live, SIGSTOP);  // held alive (its lock held) while the next run looks beside it
  const auto next = RunGrove("run tiny.yaml --out next --quiet", dir.path());
  ASSERT_EQ(next.exit_code, 0) << next.err;
  EXPECT_FALSE(HasStaging(dir.path(), "killed"));
  EXPECT_TRUE(HasStaging(dir.path(), "live")) << "a live run's staging folder was removed";
  ::kill(-live, SIGCONT);
  int status = 0;
  ::waitpid(live, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << std::ifstream(dir.path() / "live.err").rdbuf();
  EXPECT_TRUE(fs::exists(dir.path() / "live/scenario.yaml"));
  EXPECT_EQ(core::ReadFile(dir.path() / "db.tmp-2024-01-05.sql"), "user data");
  EXPECT_EQ(core::ReadFile(dir.path() / ".thesis.partial-2024/chapters/ch1.tex"), "chapter");
  EXPECT_EQ(core::ReadFile(dir.path() / "summary.csv.tmp-999999999"), "half");
}

}  // namespace
}  // namespace grove::app
