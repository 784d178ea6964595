// Tree volumes and feature tracks made elsewhere: their readers (eval/volume_results.h,
// eval/track_results.h) on files written by hand, every refusal's text, and the volume score
// (eval/volumetry_score.h) on trees with known volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>
#include <string>
#include <vector>

#include "core/error.h"
#include "eval/track_results.h"
#include "eval/volume_results.h"
#include "eval/volumetry_score.h"

namespace grove::eval {
namespace {

// Three trees in a row, 4 m apart, crowns 1.5 m in radius; hulls 10, 20 and 40 m³, envelopes 12,
// 24 and 48 m³, heights 2, 3 and 4 m.
std::vector<core::TrueCanopy> Trees() {
  std::vector<core::TrueCanopy> trees;
  for (int i = 0; i < 3; ++i) {
    core::TrueCanopy t;
    t.tree = i + 1;
    t.base = Eigen::Vector3d(4.0 * i, 0.0, 0.0);
    t.hull_volume_m3 = 10.0 * (1 << i);
    t.volume_m3 = 1.2 * t.hull_volume_m3;
    t.height_m = 2.0 + i;
    t.footprint_radius_m = 1.5;
    trees.push_back(t);
  }
  return trees;
}

TreeEstimate At(double x, double y, double volume, std::optional<double> height = std::nullopt) {
  TreeEstimate e;
  e.xy = Eigen::Vector2d(x, y);
  e.volume_m3["volume_m3"] = volume;
  e.height_m = height;
  return e;
}

// +10 % on the first tree, −20 % on the second (by its number), the third missed; one estimate
// beyond every crown: the signed median, the |p95| and the mean-tree baseline by hand.
TEST(TreeVolumeScoreTest, ErrorsAgainstTheHullAndTheMeanTree) {
  TreeEstimate second;
  second.tree = 2;
  second.volume_m3["volume_m3"] = 16.0;
  const std::vector<TreeEstimate> estimates = {At(0.4, -0.3, 11.0, 2.25), second, At(6.0, 0.0, 5.0)};
  const TreeVolumeScore s = ScoreTreeVolumes(estimates, Trees(), TrueVolume::kHull, nullptr);
  EXPECT_EQ(s.trees, 3);
  EXPECT_EQ(s.estimates, 3);
  EXPECT_EQ(s.one_to_one, 2);
  EXPECT_EQ(s.unplaced, 1);  // 2 m from the nearest trunk, its crown 1.5 m
  EXPECT_EQ(s.missed_trees, 1);
  EXPECT_EQ(s.shared_trees, 0);
  const VolumeErrors& e = s.all.errors.at("volume_m3");
  EXPECT_EQ(e.n, 2);
  EXPECT_NEAR(e.median_pct, 10.0, 1e-9);  // the order statistic at round(0.5 · 1) = 1 of {−20, +10}
  EXPECT_NEAR(e.p95_abs_pct, 20.0, 1e-9);
  EXPECT_NEAR(e.mean_abs_pct, 15.0, 1e-9);
  EXPECT_NEAR(e.within_10pct_share, 0.5, 1e-12);
  // The mean tree: 70/3 m³ against 10 (+133.3 %) and 20 (+16.7 %).
  EXPECT_NEAR(s.all.mean_tree.mean_abs_pct, (100.0 * (70.0 / 3 - 10) / 10 + 100.0 * (70.0 / 3 - 20) / 20) / 2, 1e-9);
  ASSERT_TRUE(s.height.has_value());
  EXPECT_EQ(s.height->n, 1);
  EXPECT_NEAR(s.height->median_m, 0.25, 1e-12);
  EXPECT_FALSE(s.beside_built_in.has_value());

  const TreeVolumeScore envelope = ScoreTreeVolumes(estimates, Trees(), TrueVolume::kEnvelope, nullptr);
  EXPECT_NEAR(envelope.all.errors.at("volume_m3").mean_abs_pct,
              (100.0 * std::abs(11.0 - 12.0) / 12.0 + 100.0 * std::abs(16.0 - 24.0) / 24.0) / 2, 1e-9);
}

// Two estimates on one tree: neither is scored, the tree counted shared.
TEST(TreeVolumeScoreTest, TwoEstimatesOnATreeScoreNeither) {
  const TreeVolumeScore s =
      ScoreTreeVolumes({At(0.0, 0.0, 10.0), At(0.5, 0.5, 30.0), At(8.0, 0.2, 44.0)}, Trees(), TrueVolume::kHull, nullptr);
  EXPECT_EQ(s.one_to_one, 1);
  EXPECT_EQ(s.shared_trees, 1);
  EXPECT_EQ(s.missed_trees, 1);
  EXPECT_NEAR(s.all.errors.at("volume_m3").median_pct, 10.0, 1e-9);
}

// Beside the built-in: only the trees it scored fully seen one to one; its alpha shape against
// the envelope, its hull against the hull.
TEST(TreeVolumeScoreTest, BesideTheBuiltInOnTheTreesBothScored) {
  std::vector<CanopyRow> built(3);
  built[0].tree = 1, built[0].fully_seen = true, built[0].volume_m3 = {{"convex_hull", 9.0}, {"alpha_shape", 12.0}};
  built[1].tree = 2, built[1].fully_seen = false, built[1].volume_m3 = {{"convex_hull", 15.0}, {"alpha_shape", 18.0}};
  built[2].tree = 3, built[2].fully_seen = true, built[2].volume_m3 = {{"convex_hull", 30.0}, {"alpha_shape", 36.0}};
  const TreeVolumeScore s = ScoreTreeVolumes({At(0.0, 0.0, 11.0), At(4.0, 0.0, 22.0)}, Trees(), TrueVolume::kHull, &built);
  ASSERT_TRUE(s.beside_built_in.has_value());
  EXPECT_EQ(s.beside_built_in->trees, 1);  // tree 1 alone: tree 2 partly seen, tree 3 not estimated
  EXPECT_NEAR(s.beside_built_in->errors.at("convex_hull").median_pct, -10.0, 1e-9);
  EXPECT_NEAR(s.beside_built_in->errors.at("alpha_shape").median_pct, 0.0, 1e-9);
  EXPECT_NEAR(s.beside_built_in->errors.at("volume_m3").median_pct, 10.0, 1e-9);
  EXPECT_EQ(s.all.errors.at("volume_m3").n, 2);
}

std::string VolumesError(const std::string& text, const std::string& name) {
  try {
    ParseTreeVolumes(text, name, core::LocalFrame(core::Geodetic{29.64, -82.35, 30.0}));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TreeVolumesFileTest, CsvAndGeoJsonWrittenByHand) {
  const core::LocalFrame frame(core::Geodetic{29.64, -82.35, 30.0});
  const TreeEstimates csv =
      ParseTreeVolumes("X_m, y_m,hull_m3,alpha_m3,height_m,true_hull_m3\n1.5,-2,10.5,,2.5,11\n4,0.25,20,18,,\n", "v.csv", frame);
  EXPECT_EQ(csv.columns, (std::vector<std::string>{"hull_m3", "alpha_m3"}));
  ASSERT_EQ(csv.trees.size(), 2u);
  EXPECT_EQ(*csv.trees[0].xy, Eigen::Vector2d(1.5, -2));
  EXPECT_EQ(csv.trees[0].volume_m3.size(), 1u);  // alpha left empty; true_hull_m3 is truth
  EXPECT_DOUBLE_EQ(*csv.trees[0].height_m, 2.5);
  EXPECT_FALSE(csv.trees[1].height_m.has_value());
  EXPECT_DOUBLE_EQ(csv.trees[1].volume_m3.at("alpha_m3"), 18.0);
  const TreeEstimates by_tree = ParseTreeVolumes("tree,volume_m3\n3,7.5\n", "t.csv", frame);
  EXPECT_EQ(*by_tree.trees[0].tree, 3);
  // A byte-order mark and classic Mac line breaks read as the same lines.
  const TreeEstimates mac = ParseTreeVolumes("\xEF\xBB\xBFtree,volume_m3\r3,7.5\r4,8\r", "m.csv", frame);
  ASSERT_EQ(mac.trees.size(), 2u);
  EXPECT_EQ(*mac.trees[1].tree, 4);

  // A point 10 m east and 5 m north of the origin, and a square about (−2, 3).
  const core::Geodetic p = frame.ToGeodetic(Eigen::Vector3d(10, 5, 0));
  std::string square;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{-3, 2}, {-1, 2}, {-1, 4}, {-3, 4}, {-3, 2}}) {
    const core::Geodetic g = frame.ToGeodetic(Eigen::Vector3d(x, y, 0));
    char corner[64];
    std::snprintf(corner, sizeof corner, "[%.10f, %.10f]", g.lon_deg, g.lat_deg);
    square += (square.empty() ? "" : ",") + std::string(corner);
  }
  char point[96];
  std::snprintf(point, sizeof point, "[%.12f, %.12f]", p.lon_deg, p.lat_deg);
  const TreeEstimates geo = ParseTreeVolumes(std::string(R"({"type": "FeatureCollection", "features": [
        {"type": "Feature", "geometry": {"type": "Point", "coordinates": )") +
                                                 point + R"(}, "properties": {"Volume_m3": 12.5, "height_m": 3}},
        {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[)" +
                                                 square +
                                                 R"(]]}, "properties": {"volume_m3": 4}},
        {"type": "Feature", "geometry": null, "properties": {"tree": 2, "volume_m3": null, "other_m3": 1}}]})",
                                             "v.geojson", frame);
  ASSERT_EQ(geo.trees.size(), 3u);
  EXPECT_NEAR((*geo.trees[0].xy - Eigen::Vector2d(10, 5)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(geo.trees[0].volume_m3.at("volume_m3"), 12.5);
  EXPECT_NEAR((*geo.trees[1].xy - Eigen::Vector2d(-2, 3)).norm(), 0.0, 1e-4);
  EXPECT_EQ(*geo.trees[2].tree, 2);
  EXPECT_EQ(geo.trees[2].volume_m3.count("volume_m3"), 0u);
  EXPECT_EQ(geo.columns, (std::vector<std::string>{"volume_m3", "other_m3"}));
}

TEST(TreeVolumesFileTest, RefusalsNameTheLineOrPath) {
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"v.csv", "volume_m3\n3\n", "v.csv:1: the header names neither x_m and y_m (the grove's ENU frame, m) nor tree"},
      {"v.csv", "x_m,volume_m3\n3,1\n", "v.csv:1: the header names one of x_m and y_m"},
      {"v.csv", "x,y,height_m\n1,2,3\n", "v.csv:1: the header names no volume column (a name ending _m3"},
      {"v.csv", "x,y,volume_m3\n1,2,3\n1,two,3\n", "v.csv:3: y: needs a finite number, got 'two'"},
      {"v.csv", "x,y,volume_m3\n1,2,nan\n", "v.csv:2: volume_m3: needs a finite number, got 'nan'"},
      {"v.csv", "x,y,volume_m3\n1,2,-1\n", "v.csv:2: volume_m3: a tree's volume is from 0 to 1e6 m³, got -1"},
      {"v.csv", "x,y,volume_m3\n1,2,1e308\n", "v.csv:2: volume_m3: a tree's volume is from 0 to 1e6 m³, got 1e+308"},
      {"v.csv", "x,y,volume_m3,height_m\n1,2,3,-2\n", "v.csv:2: height_m: a tree's height is from 0 to 1000 m, got -2"},
      {"v.csv", "x,y,volume_m3\n1,2,0x10\n", "v.csv:2: volume_m3: needs a finite number, got '0x10'"},
      {"v.csv", "x,y,volume_m3\n1,2," + std::string(100, '9') + "x\n", "got '" + std::string(40, '9') + "…'"},
      {"v.csv", "x,y,Volume_m3,volume_m3\n1,2,3,4\n", "v.csv:1: the header names 'volume_m3' twice"},
      {"v.csv", "x,y,volume_m3\n", "v.csv: holds no estimate: a tree a row after the header"},
      {"v.csv", "x,y,volume_m3\n1,2,\n", "v.csv:2: the row estimates no volume"},
      {"v.csv", "tree,volume_m3\n1.5,2\n", "v.csv:2: tree: needs a tree number (a whole number from 0)"},
      {"v.csv", "tree,x,y,volume_m3\n,,,2\n", "v.csv:2: the row has neither a position (x_m, y_m) nor a tree"},
      {"v.csv", "x,y,volume_m3\n1,2,3,4\n", "v.csv:2: 4 fields where the header has 3"},
      {"v.txt", "x,y,volume_m3\n", "v.txt: tree volumes are read from .csv or .geojson, not '.txt'"},
      {"v.geojson", "[1]", "v.geojson: not a GeoJSON FeatureCollection"},
      {"v.geojson", "{\"type\": \"FeatureCollection\", \"features\": [", "v.geojson:1:"},
      {"v.geojson", R"({"type": "FeatureCollection", "features": [{"type": "Feature"}]})",
       "v.geojson: features[0]: has neither a geometry nor a tree property"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "LineString", "coordinates": []}}]})",
       "v.geojson: features[0].geometry.type: places a tree by a Point or a Polygon, not 'LineString'"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [200, 1]}}]})",
       "v.geojson: features[0].geometry.coordinates[0]: a longitude is from -180 to 180°"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2]},
          "properties": {"volume_m3": "big"}}]})",
       "v.geojson: features[0].properties.volume_m3: needs a finite number, got \"big\""},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2]}}]})",
       "v.geojson: features[0].properties: estimates no volume"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[1, 2]]]}}]})",
       "v.geojson: features[0].geometry.coordinates: a Polygon needs an outer ring of four positions or more"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[1, 2], [1, 3], [2, 3], [2, 2]]]}}]})",
       "v.geojson: features[0].geometry.coordinates[0]: a Polygon's ring closes on its first position"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": null, "coordinates": [1, 2]}}]})",
       "v.geojson: features[0].geometry.type: needs a geometry type, as \"Point\", got null"},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2, "x"]}}]})",
       "v.geojson: features[0].geometry.coordinates[2]: needs a finite number, got \"x\""},
      {"v.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2]},
          "properties": {"Volume_m3": 1, "volume_m3": 2}}]})",
       "v.geojson: features[0].properties: names 'volume_m3' twice"},
      {"v.geojson", R"({"type": "FeatureCollection", "features": []})", "v.geojson: features: holds no estimate"},
  };
  for (const auto& [name, text, says] : cases) {
    const std::string error = VolumesError(text, name);
    EXPECT_NE(error.find(says), std::string::npos) << text << "\n" << error;
  }
}

std::string TracksError(const std::string& text) {
  try {
    ParseTracks(text, "t.csv", 5);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

// Rows in any order, tracks by any label: each track's positions frame by frame.
TEST(TracksFileTest, RowsInAnyOrderMakeConsecutiveTracks) {
  const std::vector<TrackToScore> t =
      ParseTracks("Track,frame,x,y\nb,2,5.5,6\na,1,1,2\nb,1,4.5,5\na,2,1.25,2.5\na,3,1.5,3\n", "t.csv", 5);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].first_frame, 2 - 1);  // b, first met, starts at frame 1
  ASSERT_EQ(t[0].positions.size(), 2u);
  EXPECT_EQ(t[0].positions[0], Eigen::Vector2d(4.5, 5));
  EXPECT_EQ(t[0].positions[1], Eigen::Vector2d(5.5, 6));
  EXPECT_EQ(t[1].first_frame, 1);
  EXPECT_EQ(t[1].positions.size(), 3u);
  EXPECT_EQ(t[1].positions[2], Eigen::Vector2d(1.5, 3));
}

TEST(TracksFileTest, RefusalsNameTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"track,frame,u\n", "t.csv:1: the header names no v (or y) column: a tracks file has track, frame, u, v"},
      {"frame,u,v\n", "t.csv:1: the header names no track column"},
      {"track,frame,u,v\n1,5,1,2\n", "t.csv:2: frame: needs a frame of the run from 0 to 4, got '5'"},
      {"track,frame,u,v\n1,-1,1,2\n", "from 0 to 4, got '-1'"},
      {"track,frame,u,v\n1,0.5,1,2\n", "from 0 to 4, got '0.5'"},
      {"track,frame,u,v\n1,0,1,inf\n", "t.csv:2: v: needs a finite number, got 'inf'"},
      {"track,frame,u,v\n,0,1,2\n", "t.csv:2: track: needs a track label"},
      {"track,frame,u,v\n7,0,1,2\n7,1,1,2\n7,0,3,3\n", "t.csv:4: frame: track '7' has frame 0 twice (lines 2 and 4)"},
      {"track,frame,u,v\n7,0,1,2\n7,2,1,2\n", "t.csv:3: frame: track '7' jumps from frame 0 to 2"},
      {"track,frame,u,v,U\n7,0,1,2,3\n", "t.csv:1: the header names 'u' twice"},
      {"track,frame,u,v\n", "t.csv: holds no tracked position: a row after the header"},
      {"track,frame,u,v\n7,0,1e200,2\n", "t.csv:2: u: a position is within 1e6 px of the image, got 1e+200"},
  };
  for (const auto& [text, says] : cases) {
    const std::string error = TracksError(text);
    EXPECT_NE(error.find(says), std::string::npos) << text << "\n" << error;
  }
}

}  // namespace
}  // namespace grove::eval
