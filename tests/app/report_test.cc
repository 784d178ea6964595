// grove report on folders with known numbers: a run (metrics.json, scenario.yaml, a figure) and a
// sweep (summary.csv with a missing point and a quoted value); the exact Markdown, the HTML
// escaped, the same bytes twice; bad folders refused by name with nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/file_io.h"
#include "core/version.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

void MakeFolders(const fs::path& root) {
  testing::WriteText(root / "runs/b/scenario.yaml", "name: <alpha>\nseed: 4\nplatform:\n  type: arm\n");
  testing::WriteText(root / "runs/b/metrics.json", R"({
  "camera": {"frames": 5, "median_canopy_range_m": 0.5, "median_baseline_m": 0.01, "parallax_deg": 1.14576},
  "recon": {"plucker": {"matches": "guided", "points": 9, "median_error_m": 0.25, "p95_error_m": 0.5,
                        "outlier_share": 0, "trimmed_rms_error_m": 0.3, "reprojection_second_median_px": 0.125, "median_views": 2},
            "eight_point": {"matches": "unguided", "points": 0, "median_error_m": null}},
  "recon_control": {"plucker": {"median_error_m": 2.5e-13, "outlier_share": 0}},
  "detection": {"shape": {"all": {"precision": 0.875, "recall": 0.625, "f1": 0.75, "ripe": {"recall": 0.75, "visible": 8},
                                  "unripe": {"recall": 0.5, "visible": 8}},
                          "backlit": {"f1": 0.5}},
                "chance_shape": {"all": {"precision": 0.0625, "recall": 0.125, "f1": null}}},
  "mosaic": {"crop_edge": {"status": "ok", "ssim": 0.123456, "registration": "ok"},
             "homography_chain": {"status": "ok", "registration": "degenerate map"}},
  "volumetry": {"height_error_m": 0.0625, "trees": 3}
}
)");
  testing::WriteText(root / "runs/b/figures/recon_errors.png", "\x89PNG");
  testing::WriteText(root / "runs/b/figures/recon_errors.svg", "<svg/>");
  testing::WriteText(root / "runs/b/figures/captions.json", R"({"recon_errors": "Each method's errors <m>."})");
  testing::WriteText(root / "runs/a/nothing.txt", "");  // not a run: left out
  testing::WriteText(root / "sw/summary.csv",
                     "point,status,pipeline.reconstruct.pixel_noise_px,grove.canopy.height_m,recon.plucker.median_error_m,"
                     "recon.plucker.points,recon.dlt.median_error_m\n"
                     "0000000000000001,done,0,\"[1.5, 2]\",0.001,100,0.002\n"
                     "0000000000000002,missing,2,\"[1.5, 2]\",,,\n");
}

// A run whose matches are good but whose points are often over 1 in off (the quickstart: 98.7 %
// of guided matches within 2 px, 57.7 % of Plücker points over 1 in) says why, from its numbers.
TEST(ReportTest, AnAlarmingShareOver1InSaysWhyFromTheRunsGeometry) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "q/scenario.yaml", "name: q\nseed: 7\n");
  testing::WriteText(dir.path() / "q/metrics.json", R"({
  "camera": {"frames": 61, "median_canopy_range_m": 1.868, "median_baseline_m": 0.2, "parallax_deg": 6.11,
             "depth_per_px_m": 0.0234},
  "recon": {"plucker": {"matches": "guided", "points": 12486, "median_error_m": 0.032, "outlier_share": 0.577}}
}
)");
  const auto r = testing::RunGrove("report q --out rep", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = core::ReadFile(dir.path() / "rep/report.md");
  EXPECT_NE(md.find("- Why so many points are over 1 in: at the camera's median range and baseline, one pixel of matching "
                    "error along the motion moves a point by about 23.4 mm (0.921 in; range² / (fx · baseline)), so 1 in "
                    "takes only 1.09 px: matches within 2 px still leave 57.7 % of plucker's points more than 1 in off."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| depth moved by 1 px of matching error (m) | 0.0234 |"), std::string::npos) << md;
  // The table in the sentence's unit: the share as a percentage, the error in mm.
  EXPECT_NE(md.find("| plucker | 32 | n/a | n/a | 57.7 | 12486 |"), std::string::npos) << md;
}

// A run's realism measures stand beside the published citrus ranges (data/published/citrus.json):
// a share in %, a measure with no published citrus value "not found", one not measured n/a.
TEST(ReportTest, RealismMeasuresStandBesideThePublishedRanges) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "q/scenario.yaml", "name: q\nseed: 7\n");
  testing::WriteText(dir.path() / "q/metrics.json", R"({
  "camera": {"frames": 61},
  "realism": {"camera": {"sky_in_crown_median": 0.061, "fruit_visible_per_frame_median": 7.0},
              "grove": {"fruit_per_tree_median": 60.0, "lai_median": 3.11},
              "ladar": {"gap_fraction_median": null}}
}
)");
  const auto r = testing::RunGrove("report q --out rep", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = core::ReadFile(dir.path() / "rep/report.md");
  EXPECT_NE(md.find("**Realism: the grove beside published citrus measurements**"), std::string::npos) << md;
  EXPECT_NE(
      md.find("| sky inside a crown's silhouette, camera (median, %) | 6.1 | 12 – 20 | light through a mature orange canopy"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| fruit per tree (median) | 60 | 342 – 639 | California Valencia"), std::string::npos) << md;
  EXPECT_NE(md.find("| true LAI, leaf area over the crown's footprint (median) | 3.11 | not found | not found:"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| LADAR beams through a crown's core (median, %) | n/a | 12 – 20 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| fruit at least 30 % visible in a frame (median) | 7 | 56 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("fruit diameter"), std::string::npos) << md;  // not in this run's metrics: no row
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

*What drives these numbers*

- Camera: 5 frames, the canopy at a median 0.50 m, 0.010 m moved between frames (a parallax of 1.1° between two views: the smaller, the more a pixel of matching error costs in depth).
- Reconstruction: the best median error on the real front end is 250 mm (plucker); with exact correspondences (the truth control) the same methods reach 2.5e-10 mm, so what is left comes from the matches, not from the triangulation. The share over 1 in counts each point's error against the true surface point it was matched on.
- Fruit detection: 16 visible fruit instances (≥ 30 % of the disk in view) over the frames; each chance_* row places as many detections per frame uniformly: a detector is worth its F1 above its chance row.

**3-D reconstruction (error against the truth; over 1 in: the outliers; the truth control: the same method on exact matches)**

|  | median error (mm) | median error (in) | p95 error (mm) | over 1 in (%) | n | truth control: median (mm) | truth control: over 1 in (%) | RMS, best 95 % (mm) | reprojection, 2nd view, median (px) | views per point, median | matches |
| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |
| plucker | 250 | n/a | 500 | 0 | 9 | 2.5e-10 | 0 | 300 | 0.125 | 2 | guided |
| eight_point | n/a | n/a | n/a | n/a | 0 | n/a | n/a | n/a | n/a | n/a | unguided |

**Fruit detection (one to one; chance_*: as many detections per frame, uniform)**

|  | F1 | precision | recall, ripe | recall, unripe | visible, ripe | visible, unripe | F1, front-lit | F1, backlit |
| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |
| shape | 0.75 | 0.875 | 0.75 | 0.5 | 8 | 8 | n/a | 0.5 |
| chance_shape | n/a | 0.0625 | n/a | n/a | n/a | n/a | n/a | n/a |

**Mosaicing**

|  | SSIM | PSNR (dB) | seam discord | drift (px/10 m) | registration |
| --- | ---: | ---: | ---: | ---: | ---: |
| crop_edge | 0.1235 | n/a | n/a | n/a | ok |
| homography_chain | n/a | n/a | n/a | n/a | degenerate map |

**Other headline numbers**

|  | value |
| --- | ---: |
| tree height error (m) | 0.0625 |
| trees | 3 |
| camera frames | 5 |
| camera range to the canopy, median (m) | 0.5 |
| camera baseline between frames, median (m) | 0.01 |
| parallax between frames (°) | 1.146 |

![recon_errors](../runs/b/figures/recon_errors.png)

*Each method's errors <m>.*

## sw — sweep

- folder: `sw`
- points: `1 done of 2`
- swept: `pipeline.reconstruct.pixel_noise_px, grove.canopy.height_m`

**Headline numbers by point (every metric is in summary.csv)**

| pipeline.reconstruct.pixel_noise_px | grove.canopy.height_m | plucker: median error (mm) | dlt: median error (mm) |
| --- | ---: | ---: | ---: |
| 0 | [1.5, 2] | 1 | 2 |
| 2 | [1.5, 2] | – | – |
)";
  EXPECT_EQ(core::ReadFile(dir.path() / "rep/report.md"), expected);
  const std::string html = core::ReadFile(dir.path() / "rep/report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<h2>&lt;alpha&gt; — run</h2>"), std::string::npos);
  EXPECT_NE(
      html.find("<tr><td>plucker</td><td>250</td><td>n/a</td><td>500</td><td>0</td><td>9</td><td>2.5e-10</td><td>0</td><td>300</"
                "td><td>0.125</td><td>2</td><td>guided</td></tr>"),
      std::string::npos);
  EXPECT_NE(html.find("<figcaption>Each method's errors &lt;m&gt;.</figcaption>"), std::string::npos);  // captions.json
  EXPECT_NE(html.find("<img src=\"../runs/b/figures/recon_errors.png\""), std::string::npos);
  EXPECT_EQ(html.find("<alpha>"), std::string::npos);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");

  // From the folders alone: the same bytes again (into a new folder: an existing one is refused).
  ASSERT_EQ(testing::RunGrove("report runs sw --out rep2", dir.path()).exit_code, 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "rep2/report.md"), expected);
  EXPECT_EQ(core::ReadFile(dir.path() / "rep2/report.html"), html);
}

TEST(ReportTest, CountsKeepEveryDigit) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "run/metrics.json",
                     R"({"recon": {"plucker": {"median_error_m": 0.000634219, "points": 12099}}})");
  ASSERT_EQ(testing::RunGrove("report run --out rep", dir.path()).exit_code, 0);
  // A count as written; a measure to four significant digits, in its column's unit (mm).
  EXPECT_NE(core::ReadFile(dir.path() / "rep/report.md").find("| plucker | 0.6342 | n/a | n/a | n/a | 12099 | n/a | n/a | n/a |"),
            std::string::npos)
      << core::ReadFile(dir.path() / "rep/report.md");
}

// A folder of reference sweeps with its claims.yaml: the report opens with the claims, and
// claims.md holds each in full, its verdict computed from the sweep.
TEST(ReportTest, AReferenceFolderBringsItsDissertationClaims) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "ref/sw/summary.csv",
                     "point,status,pipeline.noise_px,recon.a.error_in\np1,done,4,5.1\np2,done,0,0.1\n");
  testing::WriteText(
      dir.path() / "ref/claims.yaml",
      "claims:\n  - id: fig8-11\n    chapter: 8\n    published_in: \"Fig 8-11\"\n    claim: \"8-point is hypersensitive\"\n"
      "    quote: \"6.33 in\"\n    published: \"6.33 in at ±4 px\"\n    published_value: 6.33\n    unit: in\n    sweep: sw\n"
      "    where: {pipeline.noise_px: 4}\n    metric: recon.a.error_in\n    test: {within: [3.16, 12.66]}\n"
      "  - id: field\n    chapter: 9\n    published_in: \"Table 9-1\"\n    claim: \"c\"\n    quote: \"q\"\n    published: \"p\"\n"
      "    not_measurable: \"field trees\"\n");
  const auto r = testing::RunGrove("report ref --out rep", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("grove report: 0 runs, 1 sweeps, 2 dissertation claims"), std::string::npos) << r.err;
  const std::string md = core::ReadFile(dir.path() / "rep/report.md");
  EXPECT_NE(md.find("## Dissertation claims\n\n- claims: `ref/claims.yaml`\n- verdicts: `1 reproduced, 0 refuted, 0 "
                    "inconclusive, 1 not measurable`"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| fig8-11 | 8 (Fig 8-11) | 6.33 in at ±4 px | 5.1 in (n = 1, no interval) | reproduced |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| field | 9 (Table 9-1) | p | n/a | not measurable |"), std::string::npos) << md;
  const std::string page = core::ReadFile(dir.path() / "rep/claims.md");
  EXPECT_NE(page.find("## fig8-11 — reproduced\n\n- chapter: `8, Fig 8-11`"), std::string::npos) << page;
  EXPECT_NE(page.find("- measured: `sw (pipeline.noise_px = 4): recon.a.error_in`\n- testbed: `5.1 in (n = 1, no interval)`\n- "
                      "test: `within [3.16, 12.66] in`"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("## field — not measurable\n"), std::string::npos) << page;
  EXPECT_NE(page.find("- not measurable: `field trees`"), std::string::npos) << page;
  EXPECT_TRUE(fs::exists(dir.path() / "rep/claims.html"));
  // Sweeps on a second crown: its measure and verdict beside the first's, in the table and on the page.
  testing::WriteText(dir.path() / "ref/shoots/sw/summary.csv", "point,status,pipeline.noise_px,recon.a.error_in\np1,done,4,13\n");
  const std::string claims = core::ReadFile(dir.path() / "ref/claims.yaml");
  testing::WriteText(dir.path() / "ref/claims.yaml", "crowns: {shell: ., shoots: shoots}\n" + claims);
  ASSERT_EQ(testing::RunGrove("report ref --out rep3", dir.path()).exit_code, 0);
  const std::string md3 = core::ReadFile(dir.path() / "rep3/report.md");
  EXPECT_NE(md3.find("| claim | chapter | published | testbed: mean ± 95 % (n) (shell crown) | verdict (shell crown) | on the "
                     "shoots crown |"),
            std::string::npos)
      << md3;
  EXPECT_NE(md3.find("| 5.1 in (n = 1, no interval) | reproduced | 13 in (n = 1, no interval): refuted |"), std::string::npos)
      << md3;
  const std::string page3 = core::ReadFile(dir.path() / "rep3/claims.md");
  EXPECT_NE(page3.find("- testbed, shell crown: `5.1 in (n = 1, no interval)`\n- testbed, shoots crown: `13 in (n = 1, no "
                       "interval): refuted`"),
            std::string::npos)
      << page3;
  // A malformed claim stops the report, named, with nothing written.
  testing::WriteText(dir.path() / "ref/claims.yaml", "claims:\n  - id: x\n");
  const auto bad = testing::RunGrove("report ref --out rep2", dir.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "ref/claims.yaml:2:5: claims[0].chapter: missing\n");
  EXPECT_FALSE(fs::exists(dir.path() / "rep2"));
}

// The matches are blamed only where the truth control is far better than the real front end.
TEST(ReportTest, AControlThatIsNoBetterDoesNotBlameTheMatches) {
  testing::ScratchDir dir;
  testing::WriteText(
      dir.path() / "run/metrics.json",
      R"({"recon": {"plucker": {"median_error_m": 0.02}}, "recon_control": {"plucker": {"median_error_m": 0.01}}})");
  ASSERT_EQ(testing::RunGrove("report run --out rep", dir.path()).exit_code, 0);
  const std::string md = core::ReadFile(dir.path() / "rep/report.md");
  EXPECT_NE(md.find("the same methods reach 10 mm, so the poses and the views' geometry, not only the matches, limit it."),
            std::string::npos)
      << md;
}

TEST(ReportTest, BadFoldersAreNamedAndNothingIsWritten) {
  testing::ScratchDir dir;
  MakeFolders(dir.path());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"report runs/a --out rep", "runs/a: holds no run folder (metrics.json, scenario.yaml) or sweep folder (summary.csv)"},
      {"report nowhere --out rep", "nowhere: is not a folder"},
      {"report --out rep", "grove: report takes one or more DIRs"},
      {"report runs --colour --out rep", "grove: unknown option '--colour' for report"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = testing::RunGrove(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  testing::WriteText(dir.path() / "bad_csv/summary.csv", "point,status,recon.plucker.median_error_m\n1,done,0.5,7\n");
  const auto csv = testing::RunGrove("report runs bad_csv --out rep", dir.path());
  EXPECT_EQ(csv.exit_code, 2);
  EXPECT_NE(csv.err.find("bad_csv/summary.csv:2: has 4 fields, the header 3"), std::string::npos) << csv.err;
  testing::WriteText(dir.path() / "bad_json/metrics.json", "[1, 2]\n");
  const auto json = testing::RunGrove("report bad_json --out rep", dir.path());
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_NE(json.err.find("bad_json/metrics.json: not a JSON object"), std::string::npos) << json.err;
  EXPECT_FALSE(fs::exists(dir.path() / "rep"));
}

}  // namespace
}  // namespace grove
