// truth/panorama.yaml: where the true orthographic panorama of the canopy face (truth/panorama.png,
// its ids in truth/panorama_ids.png) lies in the world. Written by the simulator, read by eval.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "core/config.h"
#include "core/pose.h"

namespace grove::core {

// A panorama of the view frame world_from_view (x along the travel, y down, looking along z at
// the canopy). Orthographic: view point (x, y, z) lies at pixel u = (x − x0_m)·px_per_m − ½,
// v = (y − y0_m)·px_per_m − ½. Pushbroom (what a translating camera's strips add up to): u alike,
// v = (y·depth_m / z − y0_m)·px_per_m − ½, perspective across the travel. At z = depth_m the two
// agree.
enum class PanoramaProjection { kPushbroom, kOrthographic };
constexpr std::array<std::string_view, 2> ChoiceNames(PanoramaProjection) {
  return {"pushbroom", "orthographic"};
}

struct PanoramaView {
  PanoramaProjection projection = PanoramaProjection::kPushbroom;
  Rigid3d world_from_view;
  double px_per_m = 100.0;  // the camera's fx over the canopy's median depth
  double depth_m = 1.0;     // that median depth, from the path
  double x0_m = 0.0, y0_m = 0.0;
  int width = 1, height = 1;
  bool pushbroom() const { return projection == PanoramaProjection::kPushbroom; }
  // The pixel (u, v) of a world point (nullopt behind the view plane, in a pushbroom).
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& world) const;
  void Visit(FieldVisitor& v);
};

std::string PanoramaYaml(const PanoramaView& view);
// Throws InputError naming the file, line and key of a missing or out-of-range field.
PanoramaView ParsePanoramaYaml(const std::string& text, const std::string& file);

}  // namespace grove::core
