#include "core/file_io.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>

#include "core/error.h"
#include "support/test_support.h"

namespace grove::core {
namespace {

namespace fs = std::filesystem;

TEST(FileIoTest, AtomicWriteCreatesParentsAndLeavesNoTemporary) {
  testing::ScratchDir dir;
  const fs::path file = dir.path() / "a/b/c.txt";
  WriteFileAtomic(file, std::string_view("first"));
  WriteFileAtomic(file, std::string_view("second"));
  EXPECT_EQ(ReadFile(file), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);
}

// In pieces: nothing at the path until Commit(); dropped uncommitted, no temporary is left.
TEST(FileIoTest, AtomicFileAppearsWholeOnCommit) {
  testing::ScratchDir dir;
  const fs::path path = dir.path() / "sub" / "f.txt";
  {
    AtomicFile file(path);
    file.Write("ab");
    file.Write("cd");
    EXPECT_FALSE(fs::exists(path));
    file.Commit();
    EXPECT_THROW(file.Write("e"), RuntimeError);
  }
  EXPECT_EQ(ReadFile(path), "abcd");
  {
    AtomicFile dropped(dir.path() / "g.txt");
    dropped.Write("x");
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);  // sub/ alone
}

TEST(FileIoTest, ReadFileNamesAMissingFile) {
  try {
    ReadFile("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scenario.yaml: cannot open: No such file or directory");
  }
}

TEST(FileIoTest, RunFolderAppearsOnlyOnCommit) {
  testing::ScratchDir dir;
  const fs::path run = dir.path() / "run1";
  {
    RunFolder folder(run);
    WriteFileAtomic(folder.dir() / "x.txt", std::string_view("x"));
    EXPECT_FALSE(fs::exists(run));
  }  // abandoned: nothing left
  EXPECT_FALSE(fs::exists(run));
  EXPECT_TRUE(fs::is_empty(dir.path()));
  {
    RunFolder folder(run);
    WriteFileAtomic(folder.dir() / "x.txt", std::string_view("x"));
    folder.Commit();
  }
  EXPECT_EQ(ReadFile(run / "x.txt"), "x");
  try {
    RunFolder again(run);
    FAIL() << "an existing run folder must not be reused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run folder exists already"), std::string::npos);
  }
}

// A writer that dies before its commit leaves nothing, not even a temporary under another name.
TEST(FileIoTest, AKilledWritersTemporaryIsGoneWithIt) {
  testing::ScratchDir dir;
  const int probe = ::open(dir.path().c_str(), O_TMPFILE | O_WRONLY, 0644);
  if (probe < 0) GTEST_SKIP() << "no O_TMPFILE here: the temporary is named NAME.tmp-TOKEN and stays";
  ::close(probe);
  const pid_t child = ::fork();
  if (child == 0) {
    AtomicFile file(dir.path() / "big.csv");
    file.Write(std::string(1 << 20, 'x'));
    ::_exit(0);  // as if killed: no destructor, no commit
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

// Trailing slashes dropped; control characters, over-long names and paths refused with the reason.
TEST(FileIoTest, OutputPathsAreNormalisedAndBounded) {
  EXPECT_EQ(NormalizedOutputPath("a/b/"), fs::path("a/b"));
  EXPECT_EQ(NormalizedOutputPath("a//"), fs::path("a"));
  EXPECT_EQ(NormalizedOutputPath("/"), fs::path("/"));
  EXPECT_EQ(OutputPathProblem("results/run-1/"), "");
  EXPECT_EQ(OutputPathProblem(""), "an empty path names no output folder");
  EXPECT_EQ(OutputPathProblem("a\nb"), "holds a control character (\\x0a), which an output folder's path may not");
  EXPECT_EQ(OutputPathProblem("a\tb"), "holds a control character (\\x09), which an output folder's path may not");
  EXPECT_EQ(OutputPathProblem(std::string(213, 'n')), "");
  EXPECT_EQ(OutputPathProblem(std::string(214, 'n')),
            "its last name is 214 bytes; at most 213 (its staging name adds 42 to the 255 a file system allows)");
  EXPECT_EQ(OutputPathProblem(std::string(256, 'p') + "/run"), "a folder name in it is 256 bytes; a file system allows 255");
  std::string deep;
  for (int i = 0; i < 2000; ++i) deep += "x/";
  EXPECT_EQ(OutputPathProblem("/" + deep),
            "is 4000 bytes long as an absolute path; at most 3800 (room for the files inside under PATH_MAX, 4096)");
  EXPECT_EQ(RunFolderProblem("/"), "run folder exists already; choose another --out or remove it");
}

// A run folder given with a trailing slash is made at the name without it, and the parents it had
// to make go again when it is abandoned.
TEST(FileIoTest, ARunFolderTakesTrailingSlashesAndTidiesTheParentsItMade) {
  testing::ScratchDir dir;
  {
    RunFolder folder((dir.path() / "new/deep/run").string() + "/");
    EXPECT_EQ(folder.final_path(), dir.path() / "new/deep/run");
    EXPECT_EQ(folder.dir().parent_path(), dir.path() / "new/deep");
  }
  EXPECT_TRUE(fs::is_empty(dir.path()));
  {
    RunFolder folder((dir.path() / "r").string() + "//");
    WriteFileAtomic(folder.dir() / "x.txt", std::string_view("x"));
    folder.Commit();
  }
  EXPECT_EQ(ReadFile(dir.path() / "r/x.txt"), "x");
  EXPECT_FALSE(fs::exists(dir.path() / "r" / kStagingMarker));  // a run folder holds no marker
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

std::string BootIdForTest() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(in, id);
  return id;
}

// A hand-made staging folder: NAME.partial-TOKEN holding a marker with these fields.
fs::path PlantStaging(const fs::path& dir, const std::string& name, const std::string& token, const std::string& marker) {
  const fs::path staging = dir / ("." + name + ".partial-" + token);
  fs::create_directories(staging / "truth");
  std::ofstream(staging / "truth/fruits.csv") << "id\n";
  if (!marker.empty()) std::ofstream(staging / kStagingMarker) << marker;
  return staging;
}

std::string Marker(const std::string& token, const std::string& boot_id, const std::string& pid_namespace, long pid,
                   const char* locked = "yes") {
  return "virtual-grove staging folder\ntoken " + token + "\nhost elsewhere\nboot_id " + boot_id + "\npid_namespace " +
         pid_namespace + "\npid " + std::to_string(pid) + "\nlocked " + locked + "\nend\n";
}

// Only what provably is a dead run's staging folder goes: a user's look-alikes of every kind stay,
// and so does a live run's (its lock held) from another PID namespace, whatever its pid says.
TEST(FileIoTest, RemoveDeadStagingRemovesOnlyWhatItProvesDeadAndOurs) {
  testing::ScratchDir dir;
  const std::string boot = BootIdForTest();
  ASSERT_FALSE(boot.empty());
  const std::string t1 = "0123456789abcdef0123456789abcdef", t2 = "fedcba9876543210fedcba9876543210",
                    t3 = "00000000000000000000000000000003", t4 = "00000000000000000000000000000004",
                    t5 = "00000000000000000000000000000005", t6 = "00000000000000000000000000000006";
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  std::error_code ec;
  const std::string here = fs::read_symlink("/proc/self/ns/pid", ec).string();
  // Look-alikes and what cannot be proven: all stay.
  std::ofstream(dir.path() / "db.tmp-2024-01-05.sql") << "user data";
  std::ofstream(dir.path() / ("summary.csv.tmp-" + std::to_string(gone))) << "half";
  fs::create_directories(dir.path() / ".thesis.partial-2024/chapters");
  std::ofstream(dir.path() / ".thesis.partial-2024/chapters/ch1.tex") << "chapter";
  const fs::path keep[] = {
      PlantStaging(dir.path(), "bare", t1, ""),                                                   // no marker
      PlantStaging(dir.path(), "other-token", t2, Marker(t1, boot, here, gone)),                  // names another token
      PlantStaging(dir.path(), "other-kernel", t3, Marker(t3, "another-boot", "pid:[1]", gone)),  // another machine's
      PlantStaging(dir.path(), "unlocked", t4, Marker(t4, boot, here, gone, "no")),               // its maker had no lock
      PlantStaging(dir.path(), "cut", t5, Marker(t5, boot, here, gone).substr(0, 60)),            // cut short
      dir.path() / ("." + std::string("upper.partial-") + "0123456789ABCDEF0123456789ABCDEF"),    // not our token's digits
  };
  fs::create_directories(keep[5]);
  // A live run in another PID namespace: its pid means nothing here, its lock does.
  const fs::path live = PlantStaging(dir.path(), "live", t6, Marker(t6, boot, "pid:[4026599999]", gone));
  const int lock = ::open((live / kStagingMarker).c_str(), O_RDONLY);
  ASSERT_EQ(::flock(lock, LOCK_EX), 0);
  // A dead run of this namespace and one of another (no lock held, this kernel): both go.
  const fs::path dead = PlantStaging(dir.path(), "dead", "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa",
                                     Marker("aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa", boot, here, gone));
  const fs::path dead_elsewhere = PlantStaging(dir.path(), "dead-elsewhere", "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb",
                                               Marker("bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb", boot, "pid:[4026599999]", 1));
  // A live process's in this namespace, its lock somehow free: its pid still says alive.
  const fs::path alive = PlantStaging(dir.path(), "alive", "cccccccccccccccccccccccccccccccc",
                                      Marker("cccccccccccccccccccccccccccccccc", boot, here, ::getpid()));
  for (const fs::path& p : {dir.path(), keep[0]})
    fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::hours(2));

  EXPECT_EQ(RemoveDeadStaging(dir.path()), 2);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(dead_elsewhere));
  for (const fs::path& p : keep) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_TRUE(fs::exists(live / "truth/fruits.csv"));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_EQ(ReadFile(dir.path() / "db.tmp-2024-01-05.sql"), "user data");
  EXPECT_EQ(ReadFile(dir.path() / ("summary.csv.tmp-" + std::to_string(gone))), "half");
  EXPECT_EQ(ReadFile(dir.path() / ".thesis.partial-2024/chapters/ch1.tex"), "chapter");
  ::close(lock);  // its maker is gone now
  EXPECT_EQ(RemoveDeadStaging(dir.path()), 1);
  EXPECT_FALSE(fs::exists(live));
}

// A RunFolder's own staging folder holds its lock: another RunFolder beside it leaves it alone,
// and once its maker is gone (a process killed without clean-up) the next one removes it.
TEST(FileIoTest, AKilledRunsStagingGoesWithTheNextRunAndALiveOnesStays) {
  testing::ScratchDir dir;
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    RunFolder folder(dir.path() / "child");
    (void)!::write(ready[1], "r", 1);
    ::pause();  // killed here, as SIGKILL leaves a run
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  const auto staging_of = [&](const std::string& name) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir.path()))
      n += e.path().filename().string().rfind("." + name + ".partial-", 0) == 0;
    return n;
  };
  ASSERT_EQ(staging_of("child"), 1);
  { RunFolder beside(dir.path() / "beside"); }
  EXPECT_EQ(staging_of("child"), 1);  // alive: kept
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(staging_of("child"), 1);  // SIGKILL leaves it
  { RunFolder next(dir.path() / "next"); }
  EXPECT_EQ(staging_of("child"), 0);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  ::close(ready[0]);
  ::close(ready[1]);
}

}  // namespace
}  // namespace grove::core
