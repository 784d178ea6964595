// A harvest sweep end to end through the command: a small arm Recording per point, reconstructed
// from truth correspondences and scored; summary.csv, resuming, a failing point, the figures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/file_io.h"
#include "eval/metrics_json.h"
#include "support/metrics.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> Csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(core::ReadFile(file));
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) rows.back().push_back(f);
  }
  return rows;
}

// docs/tasks.md's sweep example, run as written: scenarios/noise_sweep.yaml, a small arm Recording
// per point reconstructed from truth correspondences, its figures, its report.
TEST(SweepTest, HarvestSweepScoresResumesAndDraws) {
  testing::ScratchDir dir;
  std::string page;
  size_t end = 0;
  const auto first = testing::RunDocBlock("docs/tasks.md", "sweep", dir.path(), &page, &end);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out.rfind("results/noise/summary.csv\n", 0), 0u) << first.out;
  EXPECT_NE(first.err.find("noise_sweep: 4 points: 0 already done, 4 run, 0 failed; 2 at a time"), std::string::npos)
      << first.err;
  EXPECT_TRUE(fs::exists(dir.path() / "results/noise-report/report.html"));
  const fs::path sw = dir.path() / "results/noise";
  const auto rows = Csv(sw / "summary.csv");
  ASSERT_EQ(rows.size(), 5u);
  ASSERT_GE(rows[0].size(), 9u);
  EXPECT_EQ(rows[0][0], "point");
  EXPECT_EQ(rows[0][1], "status");
  EXPECT_EQ(rows[0][2], "pipeline.reconstruct.pixel_noise_px");
  EXPECT_EQ(rows[0][3], "camera.frames");  // metrics in metrics.json order: what drove them first
  EXPECT_EQ(rows[0][6], "camera.parallax_deg");
  EXPECT_EQ(rows[0][7], "camera.depth_per_px_m");  // range² / (fx · baseline) at the median range and baseline
  EXPECT_GT(std::stod(rows[1][7]), 0.0);
  EXPECT_EQ(rows[0][8], "recon.bundle_adjusted.matches");
  EXPECT_EQ(rows[1][8], "truth");
  EXPECT_EQ(rows[1][1], "done");
  EXPECT_EQ(rows[1][2], "0");
  EXPECT_EQ(rows[3][2], "2");
  EXPECT_EQ(rows[4][2], "4");
  const std::string exact_id = rows[1][0], noisy_id = rows[3][0], noisiest_id = rows[4][0];
  EXPECT_EQ(exact_id.size(), 16u);
  EXPECT_NE(exact_id, noisy_id);

  // The harvest Recording, reconstructed and scored: exact without noise, every method; with ±2 px
  // the methods with known poses stay at millimetres (the range is about 0.45 m).
  const auto exact = testing::ReadMetrics(sw / exact_id / "metrics.json");
  for (const char* m : {"plucker", "dlt", "eight_point", "eight_point_ransac", "opencv_5pt", "bundle_adjusted"}) {
    EXPECT_LT(exact.at(std::string("recon.") + m + ".rms_error_m"), 1e-9) << m;
    EXPECT_GT(exact.at(std::string("recon.") + m + ".points"), 300) << m;
    // The surface grid of exact vertices is the grid of their truth (but for the odd vertex that
    // 1e-13 m puts on the other side of a cell border, where the depth may jump).
    EXPECT_LT(exact.at(std::string("recon.") + m + ".surface_median_error_m"), 1e-9) << m;
    EXPECT_LT(exact.at(std::string("recon.") + m + ".surface_p95_error_m"), 0.005) << m;
    EXPECT_GT(exact.at(std::string("recon.") + m + ".surface_cells"), 50) << m;
  }
  // Fruit vertices lie on their fruit's sphere of truth/fruits.csv (to its 24-segment mesh).
  EXPECT_GT(exact.at("recon.plucker.fruits_reconstructed"), 0);
  EXPECT_LT(exact.at("recon.plucker.fruit_sphere_median_error_m"), 0.002);
  EXPECT_EQ(core::ReadFile(sw / exact_id / "recon/surface_plucker.ply").substr(0, 21), "ply\nformat ascii 1.0\n");
  const auto noisy = testing::ReadMetrics(sw / noisy_id / "metrics.json");
  EXPECT_GT(noisy.at("recon.plucker.median_error_m"), 1e-4);
  EXPECT_LT(noisy.at("recon.plucker.median_error_m"), 0.02);
  EXPECT_EQ(noisy.at("recon.plucker.reconstructed_fraction"), 1.0);
  // ±2 px in both views: the midpoint's reprojection into the second view is off by about a pixel.
  EXPECT_GT(noisy.at("recon.plucker.reprojection_second_p95_px"), 0.5);
  EXPECT_LT(noisy.at("recon.plucker.reprojection_second_median_px"), 2.0);
  // The page's reading of the figure at ±4 px: the DLT within 5 mm of the Plücker lines' median
  // (both given the poses); the methods that recover the motion further off, but within 1.5 times
  // the Plücker lines after each pair's alignment (their extra error is the motion); OpenCV's
  // 5-point over ten times theirs, and still over twice after the alignment.
  const auto noisiest = testing::ReadMetrics(sw / noisiest_id / "metrics.json");
  const double plucker = noisiest.at("recon.plucker.median_error_m");
  const double plucker_aligned = noisiest.at("recon.plucker.aligned_median_error_m");
  EXPECT_NEAR(noisiest.at("recon.dlt.median_error_m"), plucker, 0.005);
  for (const char* m : {"eight_point", "eight_point_ransac", "bundle_adjusted"}) {
    EXPECT_GT(noisiest.at(std::string("recon.") + m + ".median_error_m"), plucker) << m;
    EXPECT_LT(noisiest.at(std::string("recon.") + m + ".aligned_median_error_m"), 1.5 * plucker_aligned) << m;
  }
  EXPECT_GT(noisiest.at("recon.opencv_5pt.median_error_m"), 10 * plucker);
  EXPECT_GT(noisiest.at("recon.opencv_5pt.aligned_median_error_m"), 2 * plucker_aligned);

  // Nothing to do the second time; a point whose metrics are gone (and a killed run's staging
  // folder) is redone alone, to the same bytes, at another process count.
  const auto again = testing::RunGrove("sweep scenarios/noise_sweep.yaml --out results/noise", dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 points: 4 already done, 0 run, 0 failed"), std::string::npos) << again.err;
  const std::string before = core::ReadFile(sw / noisy_id / "metrics.json");
  fs::remove(sw / noisy_id / "metrics.json");
  fs::create_directories(sw / ("." + noisy_id + ".partial-99999"));
  const auto resumed = testing::RunGrove("sweep scenarios/noise_sweep.yaml -j 1 --out results/noise", dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("4 points: 3 already done, 1 run, 0 failed; 1 at a time"), std::string::npos) << resumed.err;
  EXPECT_EQ(core::ReadFile(sw / noisy_id / "metrics.json"), before);
  // A folder only named like a staging folder holds no marker that proves it the sweep's: kept.
  EXPECT_TRUE(fs::exists(sw / ("." + noisy_id + ".partial-99999")));

  // Figures from the files alone (the block drew them), the same SVG bytes each time. Named after the dissertation figure they
  // answer (Fig 8-11: the error against the feature noise, and the reconstruction at both ends), each with its caption in
  // captions.json.
  for (const char* f :
       {"fig8-11_recon_error_vs_pixel_noise_px.png", "fig8-11_recon_error_vs_pixel_noise_px.svg",
        "fig8-11_reconstruction_pixel_noise_px.png", "fig8-11_reconstruction_pixel_noise_px.svg", "captions.json"}) {
    EXPECT_TRUE(fs::exists(sw / "figures" / f)) << f;
  }
  EXPECT_EQ(core::ReadFile(sw / "figures/fig8-11_recon_error_vs_pixel_noise_px.png").substr(1, 3), "PNG");
  const std::string captions = core::ReadFile(sw / "figures/captions.json");
  EXPECT_NE(captions.find("\"fig8-11_recon_error_vs_pixel_noise_px\": \"Median 3D error (mm)"), std::string::npos) << captions;
  EXPECT_NE(captions.find("one run (n = 1, no interval; 4 points)"), std::string::npos) << captions;
  const std::string svg = core::ReadFile(sw / "figures/fig8-11_recon_error_vs_pixel_noise_px.svg");
  ASSERT_EQ(testing::RunGrove("figures results/noise", dir.path()).exit_code, 0);
  EXPECT_EQ(core::ReadFile(sw / "figures/fig8-11_recon_error_vs_pixel_noise_px.svg"), svg);
  EXPECT_EQ(core::ReadFile(sw / "figures/captions.json"), captions);
  const auto run_figures = testing::RunGrove("figures results/noise/" + exact_id, dir.path());
  ASSERT_EQ(run_figures.exit_code, 0) << run_figures.err;
  EXPECT_TRUE(fs::exists(sw / exact_id / "figures/recon_errors.svg"));
  EXPECT_TRUE(fs::exists(sw / exact_id / "figures/fig8-25_reconstruction.png"));
  EXPECT_TRUE(fs::exists(sw / exact_id / "figures/captions.json"));
}

// The fruit-detection table of a seeded sweep, from a hand-made summary.csv: three seeds, the
// shape detector's ripe F1 0.3, 0.4, 0.5 against chance's 0.1, 0.2, 0.2 (margins 0.2, 0.2, 0.3:
// mean 0.233, t₂ 4.303 × sd 0.0577 / √3 = 0.143 — above 0: it beats chance), its unripe F1 0.3
// three times against 0.2, 0.4, 0.3 (margins 0.1, −0.1, 0: it does not).
TEST(SweepTest, TheFruitTableGivesMeanAndIntervalOverTheSeedsAndTheMarginPairedBySeed) {
  testing::ScratchDir dir;
  fs::create_directories(dir.path() / "fd");
  std::ofstream(dir.path() / "fd/summary.csv")
      << "point,status,seed,grove.light.sun_azimuth_deg,detection.shape.all.f1,"
         "detection.shape.front_lit.ripe.visible,detection.shape.front_lit.ripe.precision,"
         "detection.shape.front_lit.ripe.recall,detection.shape.front_lit.ripe.f1,detection.chance_shape.front_lit.ripe.f1,"
         "detection.shape.front_lit.unripe.visible,detection.shape.front_lit.unripe.f1,detection.chance_shape.front_lit.unripe."
         "f1\n"
         "a,done,1,180,0.3,100,0.2,0.6,0.3,0.1,90,0.3,0.2\n"
         "b,done,2,180,0.4,100,0.3,0.6,0.4,0.2,90,0.3,0.4\n"
         "c,done,3,180,0.5,100,0.4,0.6,0.5,0.2,90,0.3,0.3\n";
  const auto r = testing::RunGrove("figures fd", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = core::ReadFile(dir.path() / "fd/figures/fruit_detection_table.md");
  EXPECT_NE(table.find("| shape | front_lit | ripe | 3 | 300 | 0.300 ± 0.248 | 0.600 ± 0.000 | 0.400 ± 0.248 | 0.167 ± 0.143 | "
                       "0.233 ± 0.143 | 3/3 | yes |"),
            std::string::npos)
      << table;
  EXPECT_NE(
      table.find("| shape | front_lit | unripe | 3 | 270 | — | — | 0.300 ± 0.000 | 0.300 ± 0.248 | 0.000 ± 0.248 | 1/3 | no |"),
      std::string::npos)
      << table;
}

TEST(SweepTest, APointThatFailsIsReportedAndLeftMissing) {
  testing::ScratchDir dir;
  std::string yaml = core::ReadFile(GROVE_SOURCE_DIR "/scenarios/noise_sweep.yaml");
  const std::string swept = "pipeline.reconstruct.pixel_noise_px: [0, 1, 2, 4]";
  ASSERT_NE(yaml.find(swept), std::string::npos);
  yaml.replace(yaml.find(swept), swept.size(), "platform.arm.path.tree: [7]");
  std::ofstream(dir.path() / "s.yaml") << yaml;
  const auto r = testing::RunGrove("sweep s.yaml --out sw", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(": exit code 2 (see logs/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 points: 0 already done, 1 run, 1 failed"), std::string::npos) << r.err;
  const auto rows = Csv(dir.path() / "sw/summary.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], "missing");
  const std::string log = core::ReadFile(dir.path() / "sw/logs" / (rows[1][0] + ".log"));
  EXPECT_NE(log.find("platform.arm.path.tree: tree 7 is not in the grove"), std::string::npos) << log;
}

}  // namespace
}  // namespace grove
