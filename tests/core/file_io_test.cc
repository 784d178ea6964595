#include "core/file_io.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace grove::core
