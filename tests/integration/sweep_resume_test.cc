// Kill-safety of the sweep runner on tests/data/sweep/tiny_sweep.yaml (six 1.6-s points): a
// sweep kill -9'd with its children at random moments and resumed ends with the summary.csv of
// an uninterrupted one, no point run twice; two runners on one folder share it; -j1 and -j2 give
// the same bytes; the Slurm scripts of a known sweep are the reviewed ones.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "core/file_io.h"
#include "core/version.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = GROVE_SOURCE_DIR "/tests/data/sweep/tiny_sweep.yaml";

// `grove sweep` started in its own process group (so that it and its children can be killed
// together), its stderr into `err_file`.
pid_t StartSweep(const fs::path& cwd, const std::vector<std::string>& args, const fs::path& err_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int null = ::open("/dev/null", O_WRONLY), err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(null, STDOUT_FILENO), ::dup2(err, STDERR_FILENO);
    std::vector<std::string> all = {GROVE_BINARY, "sweep"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(GROVE_BINARY, argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: the kill may come before the child ran setpgid
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Each finished point's metrics.json by its inode and modification time: a point run again would
// get a new file.
std::map<std::string, std::pair<ino_t, long>> FinishedPoints(const fs::path& sweep) {
  std::map<std::string, std::pair<ino_t, long>> done;
  if (!fs::exists(sweep)) return done;
  for (const auto& entry : fs::directory_iterator(sweep)) {
    struct stat st {};
    if (::stat((entry.path() / "metrics.json").c_str(), &st) == 0) {
      done[entry.path().filename().string()] = {st.st_ino, st.st_mtim.tv_sec * 1000000000L + st.st_mtim.tv_nsec};
    }
  }
  return done;
}

std::string Stderr(const fs::path& file) {
  return core::ReadFile(file);
}

TEST(SweepResumeTest, KilledAtRandomMomentsAndResumedEqualsAnUninterruptedSweep) {
  testing::ScratchDir dir;
  const auto start = std::chrono::steady_clock::now();
  const auto reference = testing::RunGrove("sweep '" + kScenario + "' -j 1 --out ref", dir.path());
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const std::string expected = core::ReadFile(dir.path() / "ref/summary.csv");
  // Kills at random moments within the first part of a sweep (scaled to this machine's speed:
  // the one-process reference took `reference_ms`), so that each lands while points still run.
  const int reference_ms =
      static_cast<int>(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());

  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> delay_ms(std::max(50, reference_ms / 20), std::max(100, reference_ms / 5));
  int kills = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const auto before = FinishedPoints(dir.path() / "k");
    if (before.size() == 6) break;
    const pid_t pid = StartSweep(dir.path(), {kScenario, "-j", "2", "--out", "k"}, dir.path() / "k.err");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ::kill(-pid, SIGKILL);  // the runner and every point process it started
    const int code = Wait(pid);
    kills += code == -SIGKILL ? 1 : 0;
    // Give the killed point processes time to be reaped by init before the next look.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (const auto& [id, stamp] : before) {
      EXPECT_EQ(FinishedPoints(dir.path() / "k").at(id), stamp) << "point " << id << " was run again";
    }
  }
  EXPECT_GE(kills, 2) << "the sweep finished before it could be killed";
  const auto before = FinishedPoints(dir.path() / "k");
  EXPECT_LT(before.size(), 6u);
  const auto resumed = testing::RunGrove("sweep '" + kScenario + "' -j 2 --out k", dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const std::string counts =
      "6 points: " + std::to_string(before.size()) + " already done, " + std::to_string(6 - before.size()) + " run, 0 failed";
  EXPECT_NE(resumed.err.find(counts), std::string::npos) << resumed.err;
  for (const auto& [id, stamp] : before) EXPECT_EQ(FinishedPoints(dir.path() / "k").at(id), stamp) << id;
  EXPECT_EQ(core::ReadFile(dir.path() / "k/summary.csv"), expected);  // -j2, killed, against -j1
  // Nothing of the killed runs is left: no staging folders, no half-written files.
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "k")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << entry.path();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST(SweepResumeTest, TwoRunnersOnOneFolderShareThePoints) {
  testing::ScratchDir dir;
  const pid_t a = StartSweep(dir.path(), {kScenario, "-j", "1", "--out", "sw"}, dir.path() / "a.err");
  const pid_t b = StartSweep(dir.path(), {kScenario, "-j", "1", "--out", "sw"}, dir.path() / "b.err");
  ASSERT_EQ(Wait(a), 0) << Stderr(dir.path() / "a.err");
  ASSERT_EQ(Wait(b), 0) << Stderr(dir.path() / "b.err");
  // Each point was run by one runner: the two "run" counts add up to the six points.
  int ran = 0;
  for (const char* err : {"a.err", "b.err"}) {
    const std::string text = Stderr(dir.path() / err);
    const size_t at = text.find(" already done, ");
    ASSERT_NE(at, std::string::npos) << text;
    ran += std::stoi(text.substr(at + 15));
    EXPECT_NE(text.find(", 0 failed"), std::string::npos) << text;
  }
  EXPECT_EQ(ran, 6);
  const auto alone = testing::RunGrove("sweep '" + kScenario + "' -j 2 --out alone", dir.path());
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  // Two -j1 runners and one -j2 runner: the same bytes.
  EXPECT_EQ(core::ReadFile(dir.path() / "sw/summary.csv"), core::ReadFile(dir.path() / "alone/summary.csv"));
}

// Files named like temporaries (NAME.tmp-PID of a dead process, old) are not the sweep's to
// remove: its own temporaries have no name until they are complete, so a killed writer leaves none.
TEST(SweepResumeTest, LookAlikesOfTemporariesAreLeftAlone) {
  testing::ScratchDir dir;
  ASSERT_EQ(testing::RunGrove("sweep '" + kScenario + "' -j 2 --out sw", dir.path()).exit_code, 0);
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  Wait(gone);
  const fs::path sw = dir.path() / "sw";
  const auto plant = [&](const fs::path& file) {
    const fs::path path = file.string() + ".tmp-" + std::to_string(gone);
    std::ofstream(path) << "mine";
    fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::minutes(5));
    return path;
  };
  const fs::path planted[] = {plant(sw / "summary.csv"), plant(sw / ".inputs/0000000000000000.yaml"), plant(sw / "a.csv")};
  ASSERT_EQ(testing::RunGrove("sweep '" + kScenario + "' -j 2 --out sw", dir.path()).exit_code, 0);
  for (const fs::path& p : planted) EXPECT_EQ(core::ReadFile(p), "mine") << p;
}

// The reviewed scripts in tests/data/sweep/slurm/, with @GROVE@, @SCENARIO@, @SWEEP@ and
// @VERSION@ for what depends on the machine.
std::string Expected(const std::string& name, const fs::path& sweep) {
  std::string text = core::ReadFile(fs::path(GROVE_SOURCE_DIR) / "tests/data/sweep/slurm" / name);
  const std::vector<std::pair<std::string, std::string>> fill = {
      {"@GROVE@", GROVE_BINARY}, {"@SCENARIO@", kScenario}, {"@SWEEP@", sweep.string()}, {"@VERSION@", core::kVersion}};
  for (const auto& [key, value] : fill) {
    for (size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), value);
  }
  return text;
}

TEST(SweepSlurmTest, ScriptsOfAKnownSweepAreTheReviewedOnesAndSkipDonePoints) {
  testing::ScratchDir dir;
  const fs::path sweep = fs::canonical(dir.path()) / "sw";
  const auto first = testing::RunGrove("sweep '" + kScenario + "' --slurm --out sw", dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, (sweep / "slurm/array.sbatch").string() + "\n" + (sweep / "slurm/merge.sbatch").string() + "\n");
  EXPECT_NE(first.err.find("6 of 6 points not done: 6 array tasks of up to 1 point"), std::string::npos) << first.err;
  std::vector<std::string> ids;
  std::istringstream all(core::ReadFile(sweep / "slurm/blocks.txt"));
  for (std::string id; all >> id;) ids.push_back(id);
  ASSERT_EQ(ids.size(), 6u);
  for (const std::string& id : ids) EXPECT_TRUE(fs::exists(sweep / ".inputs" / (id + ".yaml"))) << id;

  // One point done (run as its array task would; a metrics.json of {} would not count): the five
  // others in blocks of three, at most two tasks at once.
  ASSERT_EQ(testing::RunGrove("run sw/.inputs/" + ids[0] + ".yaml --out sw/" + ids[0] + " --quiet", dir.path()).exit_code, 0);
  const auto second = testing::RunGrove("sweep '" + kScenario +
                                            "' --slurm --array-max 2 --max-running 2 --time 0:30:00 "
                                            "--partition short --cpus-per-task 2 --out sw",
                                        dir.path());
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.err.find("5 of 6 points not done: 2 array tasks of up to 3 points"), std::string::npos) << second.err;
  EXPECT_EQ(core::ReadFile(sweep / "slurm/blocks.txt"),
            ids[1] + " " + ids[2] + " " + ids[3] + "\n" + ids[4] + " " + ids[5] + "\n");
  EXPECT_EQ(core::ReadFile(sweep / "slurm/array.sbatch"), Expected("array.sbatch", sweep));
  EXPECT_EQ(core::ReadFile(sweep / "slurm/merge.sbatch"), Expected("merge.sbatch", sweep));
  EXPECT_TRUE((fs::status(sweep / "slurm/array.sbatch").permissions() & fs::perms::owner_exec) != fs::perms::none);

  // What the array task runs: line 1's two points, no summary (the merge job writes it).
  const auto task = testing::RunGrove("sweep '" + kScenario + "' --out sw --array-task 1 -j 2", dir.path());
  ASSERT_EQ(task.exit_code, 0) << task.err;
  EXPECT_NE(task.err.find("sweep_tiny array task 1: 2 points: 0 already done, 2 run, 0 failed"), std::string::npos) << task.err;
  EXPECT_TRUE(fs::exists(sweep / ids[4] / "metrics.json"));
  EXPECT_FALSE(fs::exists(sweep / ids[1]));
  EXPECT_FALSE(fs::exists(sweep / "summary.csv"));
  const auto merge = testing::RunGrove("sweep '" + kScenario + "' --out sw --merge", dir.path());
  EXPECT_EQ(merge.exit_code, 1);
  EXPECT_NE(merge.err.find("summary of 6 points, 3 missing"), std::string::npos) << merge.err;
  EXPECT_NE(core::ReadFile(sweep / "summary.csv").find(ids[1] + ",missing"), std::string::npos);
}

TEST(SweepSlurmTest, BadOptionsAndStaleBlocksAreRefusedByName) {
  testing::ScratchDir dir;
  const std::string sweep = "sweep '" + kScenario + "' ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--slurm --time 90min --out sw", "grove: --time: '90min' is not a Slurm time (MINUTES, MM:SS, HH:MM:SS"},
      {"--slurm --partition 'a b' --out sw", "grove: --partition: 'a b' is not a partition name"},
      {"--slurm --array-max 0 --out sw", "grove: --array-max needs a number of array tasks from 1 to 100000"},
      {"--submit --out sw", "grove: --submit goes with --slurm"},
      {"--time 1:00 --out sw",
       "grove: --partition, --time, --array-max, --max-running and --cpus-per-task go with "
       "--slurm"},
      {"--slurm --merge --out sw", "grove: --slurm, --array-task and --merge exclude each other"},
      {"--array-task x --out sw", "grove: --array-task needs the array task's index ($SLURM_ARRAY_TASK_ID) from 0 to"},
      {"--slurm --out 'with space'", "with space: --out: a sweep folder for Slurm must have no blanks, quotes or %"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = testing::RunGrove(sweep + args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "sw/slurm"));
  EXPECT_FALSE(fs::exists(dir.path() / "with space/slurm"));

  // An array task of scripts the scenario no longer matches, or past the last line.
  ASSERT_EQ(testing::RunGrove(sweep + "--slurm --out sw", dir.path()).exit_code, 0);
  std::ofstream(dir.path() / "sw/slurm/blocks.txt") << "0123456789abcdef\n";
  const auto stale = testing::RunGrove(sweep + "--out sw --array-task 0", dir.path());
  EXPECT_EQ(stale.exit_code, 2);
  EXPECT_NE(stale.err.find("sw/slurm/blocks.txt:1: point 0123456789abcdef is not a point of the scenario (it changed "
                           "since the scripts were written: write them again with --slurm)"),
            std::string::npos)
      << stale.err;
  const auto past = testing::RunGrove(sweep + "--out sw --array-task 1", dir.path());
  EXPECT_EQ(past.exit_code, 2);
  EXPECT_NE(past.err.find("sw/slurm/blocks.txt: has no line for array task 1"), std::string::npos) << past.err;
}

}  // namespace
}  // namespace grove
