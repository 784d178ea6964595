// grove report on folders with known numbers: a run (metrics.json, scenario.yaml, a figure) and a
// sweep (summary.csv with a missing point and a quoted value); the exact Markdown, the HTML
// escaped, the same bytes twice; bad folders refused by name with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/file_io.h"
#include "core/version.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

void MakeFolders(const fs::path& root) {
  Write(root / "runs/b/scenario.yaml", "name: <alpha>\nseed: 4\nplatform:\n  type: arm\n");
  Write(root / "runs/b/metrics.json", R"({
  "recon": {"plucker": {"matches": "guided", "points": 9, "median_error_m": 0.25, "p95_error_m": 0.5,
                        "outlier_share": 0, "trimmed_rms_error_m": 0.3, "reprojection_second_median_px": 0.125, "median_views": 2},
            "eight_point": {"matches": "unguided", "points": 0, "median_error_m": null}},
  "detection": {"shape": {"all": {"precision": 0.875, "recall": 0.625, "f1": 0.75, "ripe": {"recall": 0.75, "visible": 8},
                                  "unripe": {"recall": 0.5, "visible": 8}},
                          "backlit": {"f1": 0.5}},
                "chance_shape": {"all": {"precision": 0.0625, "recall": 0.125, "f1": null}}},
  "mosaic": {"crop_edge": {"status": "ok", "ssim": 0.123456, "registration": "ok"},
             "homography_chain": {"status": "ok", "registration": "degenerate map"}},
  "volumetry": {"height_error_m": 0.0625, "trees": 3}
}
)");
  Write(root / "runs/b/figures/recon_errors.png", "\x89PNG");
  Write(root / "runs/b/figures/recon_errors.svg", "<svg/>");
  Write(root / "runs/a/nothing.txt", "");  // not a run: left out
  Write(root / "sw/summary.csv",
        "point,status,pipeline.reconstruct.pixel_noise_px,grove.canopy.height_m,recon.plucker.median_error_m,"
        "recon.plucker.points,recon.dlt.median_error_m\n"
        "0000000000000001,done,0,\"[1.5, 2]\",0.001,100,0.002\n"
        "0000000000000002,missing,2,\"[1.5, 2]\",,,\n");
}

TEST(ReportTest, HeadlineTablesOfARunAndASweep) {
  testing::ScratchDir dir;
  MakeFolders(dir.path());
  const auto r = testing::RunGrove("report runs sw --out rep", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "rep/report.md\nrep/report.html\n");
  EXPECT_NE(r.err.find("grove report: 1 runs, 1 sweeps"), std::string::npos) << r.err;
  const std::string expected = std::string("# Virtual Grove results\n\nMade by `grove report` (grove ") + core::kVersion +
                               R"() from the run and sweep folders alone.

## <alpha> — run

- scenario: `<alpha>`
- seed: `4`
- platform: `arm`
- folder: `runs/b`

**3-D reconstruction (error against the truth; share > 1 in: the outliers)**

|  | median error (m) | p95 error (m) | share > 1 in | n | RMS, best 95 % (m) | reprojection, 2nd view, median (px) | views per point, median | matches |
| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |
| plucker | 0.25 | 0.5 | 0 | 9 | 0.3 | 0.125 | 2 | guided |
| eight_point | n/a | – | – | 0 | – | – | – | unguided |

**Fruit detection (one to one; chance_*: as many detections per frame, uniform)**

|  | F1 | precision | recall, ripe | recall, unripe | visible, ripe | visible, unripe | F1, front-lit | F1, backlit |
| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |
| shape | 0.75 | 0.875 | 0.75 | 0.5 | 8 | 8 | – | 0.5 |
| chance_shape | n/a | 0.0625 | – | – | – | – | – | – |

**Mosaicing**

|  | SSIM | PSNR (dB) | seam discord | drift (px/10 m) | registration |
| --- | ---: | ---: | ---: | ---: | ---: |
| crop_edge | 0.1235 | – | – | – | ok |
| homography_chain | – | – | – | – | degenerate map |

**Other headline numbers**

|  | value |
| --- | ---: |
| tree height error (m) | 0.0625 |
| trees | 3 |

![recon_errors](../runs/b/figures/recon_errors.png)

## sw — sweep

- folder: `sw`
- points: `1 done of 2`
- swept: `pipeline.reconstruct.pixel_noise_px, grove.canopy.height_m`

**Headline numbers by point (every metric is in summary.csv)**

| pipeline.reconstruct.pixel_noise_px | grove.canopy.height_m | plucker: median error (m) | dlt: median error (m) |
| --- | ---: | ---: | ---: |
| 0 | [1.5, 2] | 0.001 | 0.002 |
| 2 | [1.5, 2] | – | – |
)";
  EXPECT_EQ(core::ReadFile(dir.path() / "rep/report.md"), expected);
  const std::string html = core::ReadFile(dir.path() / "rep/report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<h2>&lt;alpha&gt; — run</h2>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>plucker</td><td>0.25</td><td>0.5</td><td>0</td><td>9</td><td>0.3</td><td>0.125</td><td>2</td><td>guided</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"../runs/b/figures/recon_errors.png\""), std::string::npos);
  EXPECT_EQ(html.find("<alpha>"), std::string::npos);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");

  // From the folders alone: the same bytes again.
  ASSERT_EQ(testing::RunGrove("report runs sw --out rep", dir.path()).exit_code, 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "rep/report.md"), expected);
  EXPECT_EQ(core::ReadFile(dir.path() / "rep/report.html"), html);
}

TEST(ReportTest, CountsKeepEveryDigit) {
  testing::ScratchDir dir;
  Write(dir.path() / "run/metrics.json", R"({"recon": {"plucker": {"median_error_m": 0.000634219, "points": 12099}}})");
  ASSERT_EQ(testing::RunGrove("report run --out rep", dir.path()).exit_code, 0);
  // A count as written; a measure to four significant digits.
  EXPECT_NE(core::ReadFile(dir.path() / "rep/report.md").find("| plucker | 0.0006342 | – | – | 12099 | – | – | – |"),
            std::string::npos)
      << core::ReadFile(dir.path() / "rep/report.md");
}

TEST(ReportTest, BadFoldersAreNamedAndNothingIsWritten) {
  testing::ScratchDir dir;
  MakeFolders(dir.path());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"report runs/a --out rep", "runs/a: holds no run folder (metrics.json) or sweep folder (summary.csv)"},
      {"report nowhere --out rep", "nowhere: is not a folder"},
      {"report --out rep", "grove: report takes one or more DIRs"},
      {"report runs --colour --out rep", "grove: unknown option '--colour' for report"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = testing::RunGrove(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  Write(dir.path() / "bad_csv/summary.csv", "point,status,recon.plucker.median_error_m\n1,done,0.5,7\n");
  const auto csv = testing::RunGrove("report runs bad_csv --out rep", dir.path());
  EXPECT_EQ(csv.exit_code, 2);
  EXPECT_NE(csv.err.find("bad_csv/summary.csv:2: has 4 fields, the header 3"), std::string::npos) << csv.err;
  Write(dir.path() / "bad_json/metrics.json", "[1, 2]\n");
  const auto json = testing::RunGrove("report bad_json --out rep", dir.path());
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_NE(json.err.find("bad_json/metrics.json: not a JSON object"), std::string::npos) << json.err;
  EXPECT_FALSE(fs::exists(dir.path() / "rep"));
}

}  // namespace
}  // namespace grove
