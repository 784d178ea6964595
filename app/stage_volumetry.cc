// The volumetry stage: the LADAR cloud on the GPS (or odometry) path, canopies, volumes, hedgerows, GIS layers.
#include "app/stages.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include "core/pose.h"
#include "app/gis_layers.h"
#include "algos/volumetry/gis.h"
#include "algos/volumetry/hedgerow.h"
#include "algos/volumetry/volumetry.h"
#include "core/file_io.h"
#include "core/nmea.h"
#include "core/ply.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

// The planting map a grower would have: the scenario's nominal grid, without the jitter.
std::vector<Eigen::Vector2d> PlantingMap(const scenes::GroveOptions& g) {
  std::vector<Eigen::Vector2d> trees;
  for (int row = 0; row < g.rows; ++row) {
    for (int i = 0; i < g.trees_per_row; ++i) trees.emplace_back(i * g.tree_spacing_m, row * g.row_spacing_m);
  }
  return trees;
}

// The GIS layers (a located run only: an unlocated log would land at the scenario's default
// origin): canopies.geojson, canopy_volume.tif (m³ per cell) and volume_variability.tif (Fig 9-17).
void WriteGisLayers(const algos::VolumetryResult& r, const eval::VolumetryScore& score, const core::LocalFrame& frame,
                    double cell_m, const fs::path& run_dir) {
  std::vector<CanopyFeature> features;
  std::vector<std::vector<Eigen::Vector3d>> hulls;
  std::vector<Eigen::Vector2d> at;
  std::vector<double> volumes;
  for (size_t c = 0; c < r.canopies.size(); ++c) {
    const algos::CanopyMeasure& m = r.canopies[c].measure;
    CanopyFeature f;
    f.canopy = static_cast<int>(c);
    f.x_m = m.centroid.x(), f.y_m = m.centroid.y();
    f.convex_hull_m3 = m.convex_hull_m3, f.delaunay_m3 = m.delaunay_m3, f.alpha_shape_m3 = m.alpha_shape_m3;
    f.height_m = m.height_m, f.width_m = m.width_m, f.points = m.points;
    for (const eval::CanopyRow& row : score.rows) {  // the true tree it holds one to one, and what was seen of it
      if (row.canopy != f.canopy || row.tree < 0) continue;
      f.row = row.row, f.tree = row.tree;
      f.azimuth_coverage = row.azimuth_coverage, f.height_coverage = row.height_coverage;
    }
    features.push_back(f);
    hulls.emplace_back();
    for (int i : r.canopies[c].members) hulls.back().push_back(r.cloud[static_cast<size_t>(i)].world);
    at.push_back(m.centroid.head<2>());
    volumes.push_back(m.convex_hull_m3);
  }
  namespace files = core::files;
  core::WriteRecordingFile(run_dir, files::kVolumetryGeoJson, CanopiesGeoJson(features, frame));
  WriteGeoTiff(core::PathOf(run_dir, files::kVolumetryVolumeGrid), algos::CanopyVolumeGrid(hulls, frame, cell_m), "m3",
               "canopy volume in the cell: each canopy's convex hull above the cell's centre times the cell's area");
  WriteGeoTiff(core::PathOf(run_dir, files::kVolumetryVariability), algos::IdwGrid(at, volumes, frame, cell_m), "m3",
               "the canopies' convex-hull volumes, inverse-distance weighted (power 2, within 6 m)");
}

}  // namespace

eval::VolumetryScore Volumetry(const Scenario& scenario, const std::filesystem::path& run_dir) {
  const algos::VolumetryOptions& options = scenario.pipeline.volumetry;
  const core::FrameAndClock where = FrameAndClockOf(scenario, run_dir);
  const core::LocalFrame frame(where.origin);
  algos::VolumetryInputs in;
  in.beams = core::ReadLadarScans(run_dir);
  if (core::Has(run_dir, core::files::kGpsFixes)) {
    in.fixes = GpsTrack(where, run_dir);
  } else {  // a log's own positions, in the local frame
    for (const core::OdometryPosition& p : core::ReadOdometry(run_dir)) {
      in.fixes.push_back({p.t_s, Eigen::Vector3d(p.x_m, p.y_m.value_or(0.0), p.z_m.value_or(0.0))});
    }
  }
  if (scenario.platform.type == sim::PlatformType::kVehicle ||
      scenario.platform.type == sim::PlatformType::kRecording) {  // the mounting, as given
    const sim::MountOptions& m = scenario.platform.vehicle.ladar_mount;
    const double deg = core::kRadiansPerDegree;
    in.vehicle_from_ladar =
        core::Rigid3d::FromRollPitchYaw(m.roll_deg * deg, m.pitch_deg * deg, m.yaw_deg * deg, Eigen::Vector3d::Zero())
            .rotation.toRotationMatrix();
    in.ladar_height_m = scenario.platform.vehicle.axle_height_m + m.z_m;
  } else {
    in.ladar_height_m = scenario.scan.start_z_m;  // the scan pass carries the LADAR at this height
  }
  in.max_range_m = scenario.sensors.ladar.max_range_m;
  in.spinning = scenario.sensors.ladar.pattern == sensors::ScanPattern::kSpinning3d;
  in.planting_map = PlantingMap(scenario.grove);
  const algos::VolumetryResult r = algos::RunVolumetry(in, options);

  // The cloud, labelled by canopy (−1: ground or clutter).
  std::vector<double> canopy_of(r.cloud.size(), -1.0);
  for (size_t c = 0; c < r.canopies.size(); ++c) {
    for (int i : r.canopies[c].members) canopy_of[static_cast<size_t>(i)] = static_cast<double>(c);
  }
  std::vector<Eigen::Vector3d> xyz;
  std::vector<core::PlyProperty> props = {{"scan", core::PlyType::kUint32, {}},
                                          {"beam", core::PlyType::kUint32, {}},
                                          {"t_s", core::PlyType::kFloat64, {}},
                                          {"canopy", core::PlyType::kInt32, {}}};
  for (size_t i = 0; i < r.cloud.size(); ++i) {
    const algos::CloudPoint& p = r.cloud[i];
    xyz.push_back(p.world);
    props[0].values.push_back(p.scan), props[1].values.push_back(p.beam), props[2].values.push_back(p.t_s);
    props[3].values.push_back(canopy_of[i]);
  }
  core::WritePlyPoints(core::PathOf(run_dir, core::files::kLadarPoints), xyz, props);

  std::vector<eval::MeasuredCanopy> measured;
  for (const algos::Canopy& c : r.canopies) {
    eval::MeasuredCanopy m;
    for (int i : c.members) m.points_xy.push_back(r.cloud[static_cast<size_t>(i)].world.head<2>());
    m.volume_m3 = {{"delaunay", c.measure.delaunay_m3},
                   {"convex_hull", c.measure.convex_hull_m3},
                   {"alpha_shape", c.measure.alpha_shape_m3}};
    m.height_m = c.measure.height_m;
    m.width_m = c.measure.width_m;
    for (int i : c.members) m.heights_m.push_back(r.ground.Height(r.cloud[static_cast<size_t>(i)].world));
    measured.push_back(std::move(m));
  }
  fs::create_directories(core::PathOf(run_dir, core::files::kVolumetryCanopies).parent_path());  // for the GeoTIFFs

  std::vector<eval::TimedPosition> fixes;
  for (const algos::TimedFix& f : in.fixes) fixes.push_back({f.t_s, f.enu});
  eval::VolumetryScore score = eval::ScoreVolumetry(
      measured, fixes, [&](double t) { return r.path.Position(t); }, run_dir);
  std::vector<double> times;
  for (const algos::CloudPoint& p : r.cloud) times.push_back(p.t_s);
  eval::CloudCheckOptions checks;
  checks.trunks = in.spinning;
  std::vector<double> path_t;
  std::vector<Eigen::Vector3d> path_xyz;  // the smoothed path at the fixes: passes from its heading
  for (const algos::TimedFix& f : in.fixes) path_t.push_back(f.t_s), path_xyz.push_back(r.path.Position(f.t_s));
  score.cloud = eval::CheckCloud(xyz, times, r.ground.normal, r.ground.d, checks, eval::SplitPasses(path_t, path_xyz));
  score.cloud.path_above_ground_m = eval::MedianHeightAbove(path_xyz, r.ground.normal, r.ground.d);
  score.located = where.located;
  core::WriteRecordingFile(run_dir, core::files::kVolumetryCanopies, eval::CanopyTableCsv(score));
  // The same canopy as hedgerows: per metre of row and per row.
  algos::HedgerowOptions hedge;
  hedge.travel = algos::MainTravelAxis(path_xyz);  // the rows run along the alleys
  if (scenario.platform.type != sim::PlatformType::kRecording) {
    hedge.row_spacing_m = scenario.grove.row_spacing_m;
  } else if (scenario.recording.row_spacing_m > 0) {
    hedge.row_spacing_m = scenario.recording.row_spacing_m;
  }
  std::vector<Eigen::Vector3d> canopy_returns;  // every canopy's, not the clutter's
  for (const algos::Canopy& c : r.canopies) {
    for (int i : c.members) canopy_returns.push_back(r.cloud[static_cast<size_t>(i)].world);
  }
  const algos::Hedgerows rows = algos::MeasureHedgerows(canopy_returns, r.ground, hedge);
  for (const algos::HedgerowRow& row : rows.rows) {
    score.hedgerows.push_back(
        {row.length_m, row.continuity, row.height_m, row.width_m, row.cross_section_m2, row.volume_m3, row.trv_m3_per_ha});
  }
  score.row_spacing_m = rows.row_spacing_m;
  score.hedgerow = options.structure == algos::CanopyStructure::kAuto ? algos::IsWall(rows)
                                                                      : options.structure == algos::CanopyStructure::kHedgerow;
  std::string slices = "row,along_m,height_m,width_m,cross_section_m2,points\n";
  for (const algos::HedgerowSlice& h : rows.slices) {
    char line[160];
    std::snprintf(line, sizeof(line), "%d,%.3f,%.4f,%.4f,%.4f,%d\n", h.row, h.along_m, h.height_m, h.width_m, h.cross_section_m2,
                  h.points);
    slices += line;
  }
  core::WriteRecordingFile(run_dir, core::files::kVolumetryHedgerow, slices);
  if (where.located) WriteGisLayers(r, score, frame, options.raster_cell_m, run_dir);
  return score;
}

}  // namespace grove::app
