#include "algos/volumetry/volumetry.h"

namespace grove::algos {

void VolumetryOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Real("fix_sigma_m", fix_sigma_m, -1.0, 100.0);
  v.Choice("grouping", grouping);
  v.Real("cluster_radius_m", cluster_radius_m, 0.01, 10.0);
  v.Integer("min_points", min_points, 4, 1000000);
  v.Real("attach_m", attach_m, 0.0, 10.0);
  v.Real("planting_map_radius_m", planting_map_radius_m, 0.1, 50.0);
  v.Choice("ground", ground);
  v.Real("ground_cut_m", ground_cut_m, 0.0, 10.0);
  v.Real("alpha_m", alpha_m, 0.01, 100.0);
  v.Real("raster_cell_m", raster_cell_m, 0.05, 100.0);
  v.Choice("structure", structure);
}

void VolumetryOptions::Validate() const {
  core::ValidateOptions(*this, "pipeline.volumetry");
}

VolumetryResult RunVolumetry(const VolumetryInputs& in, const VolumetryOptions& o) {
  o.Validate();
  VolumetryResult r{GpsPath(in.fixes, o.fix_sigma_m), {}, {}, {}, {}};
  r.cloud = Georeference(in.beams, r.path, in.vehicle_from_ladar, in.max_range_m, in.spinning);
  GroundOptions ground;
  ground.cut_m = o.ground_cut_m;
  if (o.ground == GroundModel::kRansac) {
    r.ground = FitGround(r.cloud, ground);
  } else {
    std::vector<double> z;
    for (const TimedFix& f : in.fixes) z.push_back(r.path.Position(f.t_s).z());
    r.ground = GroundBelowPath(z, in.ladar_height_m);
  }
  r.above = AboveGround(r.cloud, r.ground, o.ground_cut_m);
  std::vector<Eigen::Vector3d> points;
  for (int i : r.above) points.push_back(r.cloud[static_cast<size_t>(i)].world);
  std::vector<std::vector<int>> groups;
  if (o.grouping == CanopyGrouping::kPlantingMap) {
    groups = AssignToTrees(points, in.planting_map, o.planting_map_radius_m);
  } else {
    groups = EuclideanClusters(points, ClusterOptions{o.cluster_radius_m, o.min_points, o.attach_m});
  }
  for (size_t g = 0; g < groups.size(); ++g) {
    if (static_cast<int>(groups[g].size()) < o.min_points) continue;
    std::vector<Eigen::Vector3d> members;
    std::vector<int> in_cloud;
    for (int i : groups[g])
      members.push_back(points[static_cast<size_t>(i)]), in_cloud.push_back(r.above[static_cast<size_t>(i)]);
    Canopy c{MeasureCanopy(members, r.ground, o.alpha_m), in_cloud,
             o.grouping == CanopyGrouping::kPlantingMap ? static_cast<int>(g) : -1};
    if (c.measure.ok) r.canopies.push_back(std::move(c));
  }
  return r;
}

}  // namespace grove::algos
