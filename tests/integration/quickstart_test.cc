// The quickstart end to end, as docs/getting-started.md runs it: the run folder it leaves is
// complete, valid and reproducible, with its figures and report; and every shell block of the
// documentation is run by a test or says why not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/recording.h"
#include "support/metrics.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

size_t Lines(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(QuickstartTest, RunFolderIsCompleteValidAndReproducible) {
  testing::ScratchDir scratch;
  std::string page;
  size_t end = 0;
  const auto a = testing::RunDocBlock("docs/getting-started.md", "quickstart", scratch.path(), &page, &end);
  ASSERT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.out.substr(0, a.out.find('\n')), "results/first");  // the run folder's path, last on stdout
  const fs::path dir = scratch.path() / "results";
  EXPECT_TRUE(fs::exists(dir / "first-report/report.html"));
  EXPECT_NE(core::ReadFile(dir / "first-report/report.md").find("claim"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "first/figures/captions.json"));
  // The realism measures beside their published ranges, as the report's table has them.
  EXPECT_TRUE(fs::exists(dir / "first/figures/realism.png"));
  EXPECT_NE(core::ReadFile(dir / "first/figures/captions.json").find("\"realism\": \"How real the grove is: 10 of the run's"),
            std::string::npos);
  // The grove's still, shown before the 3-D view loads (a screenshot, a print) and in its place.
  EXPECT_TRUE(fs::exists(dir / "first/figures/grove_overview.png"));
  EXPECT_NE(
      core::ReadFile(dir / "first-report/report.html")
          .find("<img class=\"gv-poster\" style=\"display: block; max-width: 100%\" src=\"../first/figures/grove_overview.png\""),
      std::string::npos);
  // The page's next block: the resolved scenario runs again to the same bytes (diff -r).
  const auto c = testing::RunDocBlock("docs/getting-started.md", "again", scratch.path(), &page, &end);
  ASSERT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("the same bytes\n"), std::string::npos) << c.out;
  fs::rename(dir / "first", dir / "a");
  for (const char* f : {"scenario.yaml",          "truth/grove.glb",        "truth/canopies.csv",
                        "truth/fruits.csv",       "truth/ids.yaml",         "ladar/scans.csv",
                        "gps/fixes.nmea",         "truth/ladar_clean.csv",  "truth/ladar_poses.tum",
                        "truth/vehicle_path.tum", "camera/intrinsics.yaml", "camera/000000.png",
                        "camera/000060.png",      "camera/poses.tum",       "truth/camera_poses.tum",
                        "truth/depth/000060.png", "truth/ids/000060.png",   "metrics.json",
                        "ladar/points.ply",       "volumetry/canopies.csv", "volumetry/canopies.geojson",
                        "recon/vertices.csv"}) {
    EXPECT_TRUE(fs::exists(dir / "a" / f)) << f;
  }
  EXPECT_EQ(Lines(core::ReadFile(dir / "a/truth/canopies.csv")), 1u + 3u);  // header + 3 trees
  EXPECT_GT(Lines(core::ReadFile(dir / "a/truth/fruits.csv")), 1u + 150u);
  EXPECT_EQ(Lines(core::ReadFile(dir / "a/ladar/scans.csv")), 1u + 75u * 180u);  // 15 s at 5 Hz
  EXPECT_EQ(Lines(core::ReadFile(dir / "a/gps/fixes.nmea")), 2u * 16u);          // GGA + RMC at 1 Hz
  const std::string metrics = core::ReadFile(dir / "a/metrics.json");
  for (const char* key :
       {"\"plucker\"", "\"dlt\"", "\"eight_point\"", "\"eight_point_ransac\"", "\"opencv_5pt\"", "\"median_error_m\"",
        "\"outlier_share\"", "\"recon_control\"", "\"recon_matches\"", "\"reconstructed_fraction\"", "\"bundle_adjusted\"",
        "\"volumetry\"", "\"trees_found\"", "\"path_ate_m\""}) {
    EXPECT_NE(metrics.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(metrics.find("nan"), std::string::npos);
  // How real the grove looks to the camera: some sky through the crowns, some fruit in each frame.
  const auto m = testing::ReadMetrics(dir / "a/metrics.json");
  EXPECT_EQ(m.at("realism.camera.frames"), 61);
  EXPECT_GT(m.at("realism.camera.crown_views"), 61);  // 3 trees along the alley
  EXPECT_GT(m.at("realism.camera.sky_in_crown_median"), 0.0);
  EXPECT_LT(m.at("realism.camera.sky_in_crown_median"), m.at("realism.camera.sky_in_crown_p95"));
  EXPECT_GE(m.at("realism.camera.fruit_visible_per_frame_median"), 1);
  EXPECT_LE(m.at("realism.camera.fruit_visible_per_frame_max"), 180);
  // The LADAR's: every beam read, each of the 3 crowns crossed through its core, and the voxel
  // LAI of each beside its true LAI (its leaf area over its footprint, as truth/canopies.csv has it).
  EXPECT_EQ(m.at("realism.ladar.beams"), 75 * 180);
  EXPECT_EQ(m.at("realism.ladar.trees_crossed"), 3);
  // 0 on the shoots' crowns (no core beam through), the p95 above it: a crown's thin edge lets some through
  EXPECT_LE(m.at("realism.ladar.gap_fraction_median"), m.at("realism.ladar.gap_fraction_p95"));
  EXPECT_GT(m.at("realism.ladar.gap_fraction_p95"), 0.0);
  EXPECT_LT(m.at("realism.ladar.gap_fraction_median"), 0.5);
  EXPECT_EQ(m.at("realism.ladar.trees_scanned"), 3);
  EXPECT_GT(m.at("realism.ladar.lai_median"), 0.0);
  EXPECT_GT(m.at("realism.ladar.voxels_seen_median"), 0.0);
  EXPECT_LT(m.at("realism.ladar.voxels_seen_median"), 1.0);  // one side of the row, between scan lines
  {
    const auto canopies = core::ReadTrueCanopies(dir / "a");
    std::vector<double> lai;
    for (const core::TrueCanopy& c : canopies) lai.push_back(*c.leaf_area_m2 / c.footprint_area_m2);
    std::sort(lai.begin(), lai.end());
    EXPECT_NEAR(m.at("realism.ladar.lai_true_median"), lai[1], 1e-9);
  }
  // The same measures by a re-implementation written from docs/concepts.md alone (NumPy).
  {
    const auto outside = testing::RunCommand(
        "/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/ladar_realism.py' results/a", scratch.path());
    ASSERT_EQ(outside.exit_code, 0) << outside.err;
    testing::WriteText(dir / "ladar_realism.json", "{\"ladar\": " + outside.out + "}");  // a section, as ReadMetrics reads
    const auto theirs = testing::ReadMetrics(dir / "ladar_realism.json");
    ASSERT_EQ(theirs.size(), 11u);
    for (const auto& [key, value] : theirs) {
      EXPECT_NEAR(value, m.at("realism." + key), 1e-9 * std::max(1.0, std::abs(value))) << key;
    }
  }
  // The whole-tree views: two of each of the three trees, their counts and shares the same by a
  // re-implementation written from docs/concepts.md alone (NumPy and OpenCV on the ids images).
  EXPECT_EQ(m.at("realism.tree_views.views"), 6);
  EXPECT_EQ(m.at("realism.tree_views.trees"), 3);
  EXPECT_GT(m.at("realism.tree_views.fruit_seen_median"), 0);
  EXPECT_LE(m.at("realism.tree_views.share_seen_one_view_median"), m.at("realism.tree_views.share_seen_both_views_median"));
  EXPECT_LE(m.at("realism.tree_views.share_seen_both_views_median"), 1.0);
  {
    const auto outside =
        testing::RunCommand("/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/tree_views.py' results/a", scratch.path());
    EXPECT_EQ(outside.exit_code, 0) << outside.out << outside.err;
    EXPECT_NE(outside.out.find("tree_views: ok"), std::string::npos) << outside.out;
  }
  const std::string report = testing::ValidateGltf(dir / "a/truth/grove.glb");
  EXPECT_NE(report.find("\"errors\":0,\"warnings\":0,"), std::string::npos) << report;
}

// Every ```sh and ```python block of README.md and docs/ follows a line `<!-- example: NAME -->`,
// whose block a test runs (testing::RunDocBlock(…, "NAME", …) in tests/, doc_block("…", "NAME", …)
// or run_python_block(…, "NAME") in python/tests/), or `<!-- not run: why -->`.
TEST(DocsTest, EveryShellBlockRunsInATestOrSaysWhyNot) {
  std::string tests;
  for (const char* folder : {GROVE_SOURCE_DIR "/tests", GROVE_SOURCE_DIR "/python/tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (entry.path().extension() == ".cc" || entry.path().extension() == ".py") tests += core::ReadFile(entry.path());
    }
  }
  std::vector<fs::path> pages = {GROVE_SOURCE_DIR "/README.md"};
  for (const auto& entry : fs::recursive_directory_iterator(GROVE_SOURCE_DIR "/docs")) {
    if (entry.path().extension() == ".md") pages.push_back(entry.path());
  }
  int blocks = 0;
  for (const fs::path& page : pages) {
    std::istringstream lines(core::ReadFile(page));
    std::string line, before;
    for (int number = 1; std::getline(lines, line); ++number) {
      if (line.rfind("```sh", 0) == 0 || line.rfind("```bash", 0) == 0 || line.rfind("```python", 0) == 0) {
        ++blocks;
        if (before.rfind("<!-- not run: ", 0) == 0) continue;
        const std::string marker = "<!-- example: ";
        ASSERT_EQ(before.rfind(marker, 0), 0u) << page << ":" << number << ": a shell block without <!-- example: NAME -->";
        const std::string name = before.substr(marker.size(), before.find_first_of(" -", marker.size()) - marker.size());
        EXPECT_TRUE(tests.find("\"" + name + "\", ") != std::string::npos || tests.find("\"" + name + "\")") != std::string::npos)
            << page << ":" << number << ": no test runs example " << name;
      }
      if (!line.empty()) before = line;
    }
  }
  EXPECT_GE(blocks, 4);
}

}  // namespace
}  // namespace grove
