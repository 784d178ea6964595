#include "core/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "support/test_support.h"

namespace grove::core {
namespace {

namespace fs = std::filesystem;

TEST(DataDirTest, BesideTheBinaryAsInstalledOrWhereTheEnvironmentSays) {
  // A test binary lives in build/tests/: its data are the build tree's share/virtual-grove/.
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  ::unsetenv("GROVE_DATA_DIR");
  EXPECT_EQ(DataDir(), (exe.parent_path().parent_path() / "share/virtual-grove").lexically_normal());
  EXPECT_TRUE(fs::is_regular_file(DataFile("models/r1207_arm.xml")));

  testing::ScratchDir dir;
  ::setenv("GROVE_DATA_DIR", dir.path().c_str(), 1);
  std::ofstream(dir.path() / "here.txt") << "x";
  EXPECT_EQ(DataFile("here.txt"), dir.path() / "here.txt");
  try {
    DataFile("models/none.xml");
    ADD_FAILURE() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()), "missing " + (dir.path() / "models/none.xml").string() +
                                         " (the program's data: installed beside it by 'cmake --install', mirrored in the "
                                         "build tree's share/virtual-grove/; GROVE_DATA_DIR overrides " +
                                         dir.path().string() + ")");
  }
  ::unsetenv("GROVE_DATA_DIR");
}

}  // namespace
}  // namespace grove::core
