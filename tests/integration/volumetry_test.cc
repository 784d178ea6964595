// The LADAR volumetry end to end through the command: a small vehicle Recording down both sides
// of one row, processed from ladar/ and gps/ alone and scored against the true canopies; its GIS
// layers opened by GDAL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/csv.h"
#include "core/recording.h"
#include "eval/metrics_json.h"
#include "support/metrics.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = R"(name: volume_small
seed: 11
grove:
  rows: 1
  trees_per_row: 2
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  canopy: {structure: shell, height_m: [2.0, 2.6], radius_m: [1.1, 1.4]}   # dense to its envelope: the method, not the crown
platform:
  type: vehicle
  vehicle: {path: serpentine, first_alley: 0, alleys: 2, alley_step: 1, speed_mps: 0.6,
            start_margin_m: 1.0, ladar_mount: {z_m: -0.25}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 0.05}
  ladar: {rate_hz: 5}
  gps: {preset: rtk}
pipeline:
  volumetry: {enabled: true}
)";

std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

// A cloud in which no canopy is found (here: none of a million returns, as a sparse LADAR would
// give) is known only once the cloud is made: the run finishes, its metrics.json says so as a
// status, and its GIS layers are empty ones GDAL opens. (A LADAR that cannot reach the crowns is
// refused before the work: CliTest.)
TEST(VolumetryTest, ALadarThatFindsNoCanopyEndsWithAStatusNotAnError) {
  testing::ScratchDir dir;
  std::string scenario = kScenario;
  scenario.replace(scenario.find("volumetry: {enabled: true}"), 26, "volumetry: {enabled: true, min_points: 1000000}");
  std::ofstream(dir.path() / "v.yaml") << scenario;
  const auto r = testing::RunGrove("run v.yaml --out run", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("; volumetry 0 canopies for 2 trees (0 found, 0 merged, 0 split)"), std::string::npos) << r.err;
  std::map<std::string, std::string> m;
  for (const auto& [key, value] : eval::FlattenMetrics(core::ReadFile(dir.path() / "run/metrics.json"), "metrics.json"))
    m[key] = value;
  EXPECT_EQ(m.at("volumetry.status"),
            "no canopy found in the LADAR's cloud (its range, dropout, path or mount keep it from the trees)");
  EXPECT_EQ(m.count("volumetry.height_error_m"), 0u);  // not measured: absent, never 0
  const std::string gdal = Shell("gdalinfo '" + (dir.path() / "run/volumetry/canopy_volume.tif").string() + "'");
  EXPECT_NE(gdal.find("WGS 84 / UTM zone 17N"), std::string::npos) << gdal;
}

TEST(VolumetryTest, BothSidesOfARowGiveEachCanopysVolumeAndHeight) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "v.yaml") << kScenario;
  const auto r = testing::RunGrove("run v.yaml --out run", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("; volumetry 2 canopies for 2 trees (2 found, 0 merged, 0 split)"), std::string::npos) << r.err;
  const fs::path metrics = dir.path() / "run/metrics.json";
  const std::map<std::string, double> m = testing::ReadMetrics(metrics);
  EXPECT_EQ(m.at("volumetry.trees_found"), 2);
  EXPECT_NE(core::ReadFile(metrics).find("\"status\": \"ok\""), std::string::npos);
  EXPECT_EQ(m.at("volumetry.canopies_scored"), 2);
  EXPECT_LT(m.at("volumetry.volume_error_pct.convex_hull"), 15.0);
  EXPECT_NEAR(m.at("volumetry.volume_error_pct.delaunay"), m.at("volumetry.volume_error_pct.convex_hull"), 1e-3);
  EXPECT_LT(m.at("volumetry.height_error_m"), 0.1);
  EXPECT_LT(m.at("volumetry.path_ate_m.spline"), 0.05);
  EXPECT_GT(m.at("volumetry.path_ate_m.raw"), 0.0);
  // The cloud as PLY with its per-return properties, the table, the GIS layers.
  const std::string ply = core::ReadFile(dir.path() / "run/ladar/points.ply");
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  for (const char* p :
       {"property float x", "property uint scan", "property uint beam", "property double t_s", "property int canopy"}) {
    EXPECT_NE(ply.find(p), std::string::npos) << p;
  }
  const std::string table = core::ReadFile(dir.path() / "run/volumetry/canopies.csv");
  EXPECT_EQ(table.rfind("canopy,row,tree,trees_held,delaunay_m3,convex_hull_m3,alpha_shape_m3,height_m,", 0), 0u);
  // What was measured, summed and spread as on a real log, agrees with the table (4 decimals).
  std::istringstream rows(table.substr(table.find('\n') + 1));
  std::vector<double> heights;
  double hull_total = 0.0;
  for (std::string line; std::getline(rows, line);) {
    std::vector<std::string> cells;
    std::istringstream cell(line);
    for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 15u) << line;
    hull_total += std::stod(cells[5]);
    heights.push_back(std::stod(cells[7]));
    EXPECT_EQ(cells[12], "1.000") << line;  // seen from both alleys: every sector of the crown
    EXPECT_EQ(cells[14], "fully") << line;
  }
  ASSERT_EQ(heights.size(), 2u);
  EXPECT_NEAR(m.at("volumetry.total_volume_m3.convex_hull"), hull_total, 1e-4);
  // The block's total against the true trees' total (truth/canopies.csv, hull_volume_m3).
  double true_hull = 0.0;
  for (const core::TrueCanopy& t : core::ReadTrueCanopies(dir.path() / "run")) true_hull += t.hull_volume_m3;
  EXPECT_NEAR(m.at("volumetry.true_total_volume_m3.hull"), true_hull, 1e-9);
  EXPECT_NEAR(m.at("volumetry.total_volume_error_pct.convex_hull"), 100.0 * (hull_total - true_hull) / true_hull, 1e-2);
  EXPECT_NEAR(m.at("volumetry.height_m.min"), std::min(heights[0], heights[1]), 1e-4);
  EXPECT_NEAR(m.at("volumetry.height_m.max"), std::max(heights[0], heights[1]), 1e-4);
  EXPECT_GT(m.at("volumetry.width_m.median"), 1.5);  // crowns 1.1–1.4 m in radius
  const std::string ogr = Shell("ogrinfo -ro -al -so '" + (dir.path() / "run/volumetry/canopies.geojson").string() + "'");
  EXPECT_NE(ogr.find("Geometry: Point"), std::string::npos) << ogr;
  EXPECT_NE(ogr.find("Feature Count: 2"), std::string::npos) << ogr;
  for (const char* field :
       {"canopy: Integer", "row: Integer", "tree: Integer", "convex_hull_m3: Real", "height_m: Real", "width_m: Real"}) {
    EXPECT_NE(ogr.find(field), std::string::npos) << field << "\n" << ogr;
  }
  EXPECT_NE(ogr.find("WGS 84"), std::string::npos) << ogr;
  // Float32 GeoTIFFs in the grove's UTM zone, 0.5-m cells, NoData and the unit said; the cells
  // of canopy_volume.tif sum to the canopies' hull volume within the midpoint rule's 5 %.
  for (const char* layer : {"canopy_volume.tif", "volume_variability.tif"}) {
    const std::string gdal = Shell("gdalinfo -stats '" + (dir.path() / "run/volumetry" / layer).string() + "'");
    EXPECT_NE(gdal.find("Type=Float32"), std::string::npos) << gdal;
    EXPECT_NE(gdal.find("NoData Value=-9999"), std::string::npos) << gdal;
    EXPECT_NE(gdal.find("Unit Type: m3"), std::string::npos) << gdal;
    EXPECT_NE(gdal.find("WGS 84 / UTM zone 17N"), std::string::npos) << gdal;
    EXPECT_NE(gdal.find("Pixel Size = (0.500000000000000,-0.500000000000000)"), std::string::npos) << gdal;
  }
  // (The dataset held in a name: a band outlives a collected dataset as garbage.)
  const std::string sum = Shell("/usr/bin/python3 -c \"from osgeo import gdal; d = gdal.Open('" +
                                (dir.path() / "run/volumetry/canopy_volume.tif").string() +
                                "'); b = d.GetRasterBand(1).ReadAsArray(); print(float(b[b > -9999].sum()))\"");
  ASSERT_NE(sum.find_first_of("0123456789"), std::string::npos) << sum;
  EXPECT_NEAR(std::stod(sum), m.at("volumetry.total_volume_m3.convex_hull"),
              0.05 * m.at("volumetry.total_volume_m3.convex_hull"));
  // Grouped by the planting map instead: the same two trees.
  std::string by_map = kScenario;
  by_map.replace(by_map.find("volumetry: {enabled: true}"), 26, "volumetry: {enabled: true, grouping: planting_map}");
  std::ofstream(dir.path() / "m.yaml") << by_map;
  const auto mapped = testing::RunGrove("run m.yaml --out mapped", dir.path());
  ASSERT_EQ(mapped.exit_code, 0) << mapped.err;
  EXPECT_NE(mapped.err.find("; volumetry 2 canopies for 2 trees (2 found, 0 merged, 0 split)"), std::string::npos) << mapped.err;
  // Its figures, from those files alone.
  const auto figures = testing::RunGrove("figures run", dir.path());
  ASSERT_EQ(figures.exit_code, 0) << figures.err;
  EXPECT_TRUE(fs::exists(dir.path() / "run/figures/fig9-14_volumetry_cloud.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "run/figures/fig9-17_volume_variability.svg"));
}

// The GPS-preset sweep as shipped (results/reference/gps_presets): the block's total volume error
// ranks the receivers as their fixes' quality does (RTK, DGPS, standalone), and the per-tree
// figure says how many trees a receiver had scored where it has no value, not a bare n/a.
TEST(VolumetryTest, TheGpsSweepsFiguresRankByTheBlocksTotalAndCountWhatWasScored) {
  testing::ScratchDir dir;
  fs::copy(GROVE_SOURCE_DIR "/results/reference/gps_presets", dir.path() / "gps", fs::copy_options::recursive);
  fs::remove_all(dir.path() / "gps/figures");
  std::map<std::string, double> total;
  const core::CsvTable table = core::ReadCsv(dir.path() / "gps/summary_by_seed.csv");
  const size_t preset = *table.Column("sensors.gps.preset");
  const size_t error = *table.Column("volumetry.total_volume_error_pct.convex_hull.mean");
  for (const auto& row : table.rows) total[row[preset]] = std::stod(row[error]);
  ASSERT_EQ(total.size(), 3u);
  EXPECT_LT(std::abs(total["rtk"]), std::abs(total["dgps"]));
  EXPECT_LT(std::abs(total["dgps"]), std::abs(total["standalone"]));
  const auto r = testing::RunGrove("figures gps", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.path() / "gps/figures/total_volume_error_vs_preset.png"));
  const std::string captions = core::ReadFile(dir.path() / "gps/figures/captions.json");
  EXPECT_NE(captions.find("each marked with how many of its trees were scored (k of n)"), std::string::npos) << captions;
  EXPECT_NE(captions.find("\"total_volume_error_vs_preset\": \"Total volume error of the block"), std::string::npos) << captions;
}

}  // namespace
}  // namespace grove
