#include "core/file_io.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/recording.h"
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

namespace grove::core {
namespace {

TEST(LadarScansTest, RowsReadBackAndABadRowIsNamedByFileAndLine) {
  testing::ScratchDir dir;
  const auto file = dir.path() / "scans.csv";
  WriteFileAtomic(file, "t_s,scan,beam,angle_rad,range_m,elevation_rad\n0.1,0,0,0.5,2.25,0.1\n0.2,1,7,1.5,81,-0.2\n");
  const std::vector<LadarBeam> beams = LoadLadarScans(file);
  ASSERT_EQ(beams.size(), 2u);
  EXPECT_EQ(beams[1].scan, 1);
  EXPECT_EQ(beams[1].beam, 7);
  EXPECT_EQ(beams[0].range_m, 2.25);
  EXPECT_EQ(beams[1].elevation_rad, -0.2);
  WriteFileAtomic(file, "t_s,scan,beam,angle_rad,range_m\n0.1,0,0,0.5,2.0\n0.2,0,1,x,2.0\n");
  try {
    LoadLadarScans(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":3:1: malformed row '0.2,0,1,x,2.0'");
  }
  WriteFileAtomic(file, "time,range\n");
  EXPECT_THROW(LoadLadarScans(file), InputError);
}

}  // namespace
}  // namespace grove::core
