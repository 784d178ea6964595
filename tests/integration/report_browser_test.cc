// The report's 3-D view in a real browser: a one-tree run's report opened from file:// in headless
// Chromium (tests/tools/report_viewer.mjs, playwright-core, WebGL on SwiftShader) loads without a
// console error, its view says it is ready, and the screenshot of its canvas shows the grove in
// the scene's own colours: sky, soil, leaf green and ripe-fruit orange (scenes/gltf_export.cc,
// scenes/textures.cc). Skipped, saying why, only without Chromium or the node modules
// (scripts/install-deps.sh --test installs both; CI does).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/file_io.h"
#include "core/png.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

// One ripe-laden tree beside the alley, the vehicle's camera and LADAR for 4 s: 6 s to run.
constexpr const char* kScenario = R"(name: report_viewer
seed: 3
grove:
  rows: 1
  trees_per_row: 1
  row_spacing_m: 6.0
  canopy: {model: gaussian_crown, height_m: [2.2, 2.2], radius_m: [1.5, 1.5], bumps: [4, 4]}
  leaves: {area_density_m2_per_m3: 3.0, leaf_length_m: 0.07, shell_depth_m: 0.3}
  fruit: {per_tree: 60, ripe_fraction: 1.0, radius_m: [0.05, 0.06]}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, speed_mps: 0.8, start_margin_m: 1.0, duration_s: 4,
            camera_mount: {z_m: 0.8, yaw_deg: 90}}
sensors:
  camera: {preset: dissertation_table_8_1, fps: 2}
  ladar: {pattern: line_2d, fov_deg: 180, beams: 90, rate_hz: 5, max_range_m: 20}
pipeline:
  reconstruct: {enabled: true, max_pairs: 4, guided: {near_m: 1.0, far_m: 20.0}}
)";

// The shares of a screenshot's pixels near the scene's colours.
struct Shares {
  double sky = 0, leaf = 0, fruit = 0, ground = 0;
  int colours = 0;  // distinct colours at 4 bits a channel
};

Shares Measure(const core::Image& image) {
  Shares s;
  std::vector<bool> seen(4096, false);
  const double n = static_cast<double>(image.width) * image.height;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel8(x, y);
      const int r = p[0], g = p[1], b = p[2];
      const size_t bin = static_cast<size_t>((r >> 4) << 8 | (g >> 4) << 4 | (b >> 4));
      if (!seen[bin]) seen[bin] = true, ++s.colours;
      const bool fruit = r > 110 && r > g + 30 && g > b + 20;  // fruit_ripe (0.95, 0.45, 0.04), lit or shaded
      if (std::abs(r - 214) <= 12 && std::abs(g - 230) <= 12 && std::abs(b - 242) <= 12) {
        s.sky += 1 / n;  // the viewer's background, #d6e6f2
      } else if (g > r + 10 && g > b + 10) {
        s.leaf += 1 / n;  // the leaf atlas's greens (0.13–0.24, 0.30–0.44, 0.09–0.16), lit
      } else if (fruit) {
        s.fruit += 1 / n;
      } else if (r >= g && g >= b && r - b >= 15 && r - b <= 90 && r < 200) {
        s.ground += 1 / n;  // the soil texture's browns
      }
    }
  }
  return s;
}

std::string Shell(const std::string& command, int* status) {
  const fs::path out = fs::temp_directory_path() / ("grove_browser_" + std::to_string(::getpid()) + ".out");
  const int raw = std::system((command + " >'" + out.string() + "'").c_str());
  *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::string text = fs::exists(out) ? core::ReadFile(out) : "";
  fs::remove(out);
  return text;
}

TEST(ReportBrowserTest, TheGroveIn3DLoadsAndShowsTheGrove) {
  const char* env_chromium = std::getenv("CHROMIUM");
  const std::string chromium = env_chromium ? env_chromium : "/usr/bin/chromium";
  const fs::path modules = fs::path(GROVE_SOURCE_DIR) / ".tools/node_modules";
  if (!fs::exists(chromium)) GTEST_SKIP() << "no Chromium at " << chromium << "; run scripts/install-deps.sh --test";
  if (std::system("command -v node >/dev/null 2>&1") != 0) GTEST_SKIP() << "no Node.js; run scripts/install-deps.sh --test";
  for (const char* module : {"playwright-core", "three", "esbuild"}) {
    if (!fs::exists(modules / module)) {
      GTEST_SKIP() << "no " << module << " in " << modules << "; run scripts/install-deps.sh --test";
    }
  }
  // The program's data (core/data_dir.h): the build tree's share/virtual-grove/, beside bin's sibling.
  ASSERT_TRUE(fs::exists(fs::path(GROVE_BINARY).parent_path().parent_path() / "share/virtual-grove/viewer/grove-viewer.js"))
      << "three.js and esbuild are installed but the viewer is not built: configure the build again";

  testing::ScratchDir dir;
  std::ofstream(dir.path() / "v.yaml") << kScenario;
  const auto run = testing::RunGrove("run v.yaml --out run", dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = testing::RunGrove("report run --out rep", dir.path());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  ASSERT_TRUE(fs::exists(dir.path() / "rep/viewer/grove-viewer.js"));
  ASSERT_TRUE(fs::exists(dir.path() / "rep/viewer/run-1.data.js"));

  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  const std::string result =
      Shell("cd '" + dir.path().string() + "' && PLAYWRIGHT_CORE='" + (modules / "playwright-core").string() + "' CHROMIUM='" +
                chromium + "' node '" GROVE_SOURCE_DIR "/tests/tools/report_viewer.mjs' rep/report.html .",
            &status);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(status, 0) << result;
  EXPECT_NE(result.find("\"ready\":true,\"error\":\"\",\"console_errors\":[]"), std::string::npos) << result;
  for (const char* layer :
       {"\"grove\"", "\"ladar_clean\"", "\"recon_plucker\"", "\"camera_path\"", "\"vehicle_path\"", "\"ladar_path\""}) {
    EXPECT_NE(result.find(layer), std::string::npos) << layer << " in " << result;
  }

  // The grove alone, framed from above the alley: sky behind, soil below, the crown and its fruit.
  const core::Image grove = core::ReadPng(dir.path() / "grove.png");
  const Shares g = Measure(grove);
  std::printf("browser %.1f s; grove alone %dx%d: sky %.3f, soil %.3f, leaves %.3f, fruit %.4f, %d colours\n", seconds,
              grove.width, grove.height, g.sky, g.ground, g.leaf, g.fruit, g.colours);
  EXPECT_GE(grove.width, 640);
  EXPECT_GT(g.colours, 100) << "a blank canvas";
  EXPECT_GT(g.sky, 0.05);
  EXPECT_LT(g.sky, 0.6);
  EXPECT_GT(g.ground, 0.2);
  EXPECT_GT(g.leaf, 0.08);
  EXPECT_GT(g.fruit, 0.002);
  EXPECT_GT(g.sky + g.ground + g.leaf + g.fruit, 0.8) << "colours that are not the scene's";

  // As it opens, with the LADAR returns, the reconstruction and the paths over the grove.
  const core::Image view = core::ReadPng(dir.path() / "view.png");
  ASSERT_EQ(view.width, grove.width);
  ASSERT_EQ(view.height, grove.height);
  const Shares v = Measure(view);
  size_t differ = 0;
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const std::uint8_t *a = view.Pixel8(x, y), *b = grove.Pixel8(x, y);
      differ += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30 ? 1 : 0;
    }
  }
  const double share = static_cast<double>(differ) / (static_cast<double>(view.width) * view.height);
  std::printf("as it opens: sky %.3f, soil %.3f, leaves %.3f, fruit %.4f; %.4f of the pixels differ\n", v.sky, v.ground, v.leaf,
              v.fruit, share);
  EXPECT_GT(v.leaf, 0.05);
  EXPECT_GT(share, 0.002) << "the layers over the grove draw nothing";
  EXPECT_LT(share, 0.3);
}

}  // namespace
}  // namespace grove
