#include "eval/realism.h"

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include "core/ids.h"
#include "core/statistics.h"
#include "eval/camera_truth.h"
#include "eval/detection_score.h"

namespace grove::eval {

std::optional<double> BeerLambertLai(double gap_fraction, double zenith_rad, double projection) {
  if (!(gap_fraction > 0.0 && gap_fraction <= 1.0) || !(zenith_rad >= 0.0 && zenith_rad < 0.5 * std::numbers::pi) ||
      !(projection > 0.0)) {
    return std::nullopt;
  }
  return -std::log(gap_fraction) * std::cos(zenith_rad) / projection;
}

std::optional<double> BeamGapFraction(std::span<const std::uint32_t> hits, const std::function<bool(std::uint32_t)>& canopy) {
  if (hits.empty()) return std::nullopt;
  size_t through = 0;
  for (const std::uint32_t id : hits) through += !canopy(id);
  return static_cast<double>(through) / static_cast<double>(hits.size());
}

std::optional<double> SilhouetteGapFraction(std::span<const std::uint32_t> ids, int width, int height,
                                            const std::function<bool(std::uint32_t)>& crown) {
  size_t inside = 0, sky = 0;
  for (int v = 0; v < height; ++v) {
    const std::uint32_t* row = ids.data() + static_cast<size_t>(v) * width;
    int first = -1, last = -1;
    for (int u = 0; u < width; ++u) {
      if (crown(row[u])) {
        if (first < 0) first = u;
        last = u;
      }
    }
    if (first < 0) continue;
    inside += static_cast<size_t>(last - first + 1);
    for (int u = first; u <= last; ++u) sky += row[u] == 0;
  }
  if (inside == 0) return std::nullopt;
  return static_cast<double>(sky) / static_cast<double>(inside);
}

CameraRealism MeasureCameraRealism(CameraTruth& truth) {
  CameraRealism r;
  r.frames = truth.frames();
  std::vector<double> sky, fruit;
  std::vector<std::uint32_t> ids;
  for (int f = 0; f < r.frames; ++f) {
    const std::shared_ptr<const core::Image> image = truth.IdImage(f);
    const int w = image->width, h = image->height;
    ids.resize(static_cast<size_t>(w) * h);
    std::map<std::uint32_t, int> crown_pixels;  // by tree
    for (size_t i = 0; i < ids.size(); ++i) {
      ids[i] = core::IdFromRgba(image->data.data() + 4 * i);
      if (core::IsCanopyId(ids[i])) ++crown_pixels[core::TreeOfId(ids[i])];
    }
    for (const auto& [tree, pixels] : crown_pixels) {
      if (pixels < kMinCrownPixels) continue;
      const auto crown = [tree = tree](std::uint32_t id) { return core::IsCanopyId(id) && core::TreeOfId(id) == tree; };
      if (const auto gap = SilhouetteGapFraction(ids, w, h, crown)) sky.push_back(*gap), ++r.crown_views;
    }
    int visible = 0;
    for (const auto& [id, counts] : FruitInView(f, truth)) visible += counts;
    fruit.push_back(visible);
  }
  r.sky_in_crown_median = core::TryQuantile(sky, 0.5);
  r.sky_in_crown_p95 = core::TryQuantile(sky, 0.95);
  r.fruit_visible_per_frame_median = core::TryQuantile(fruit, 0.5);
  r.fruit_visible_per_frame_max = core::TryQuantile(fruit, 1.0);
  return r;
}

TreeViewRealism MeasureTreeViewRealism(const std::filesystem::path& run_dir, std::span<const core::TrueFruit> fruits) {
  TreeViewRealism r;
  const std::vector<core::TreeView> views = core::ReadTreeViews(run_dir);
  std::vector<TrueFruitDisk> disks;
  std::map<int, int> fruit_of_tree;
  for (const core::TrueFruit& f : fruits) disks.push_back({f.id, f.center, f.radius_m, f.ripe}), ++fruit_of_tree[f.tree];
  std::vector<double> seen_per_view;
  std::map<int, std::vector<double>> one_view;    // by tree: each view's share of its fruit
  std::map<int, std::set<std::uint32_t>> either;  // by tree: its fruit either view shows
  const core::CameraModel camera = views.empty() ? core::CameraModel() : core::ReadIntrinsics(run_dir);
  for (const core::TreeView& v : views) {
    const core::Image ids = core::ReadTreeViewIds(run_dir, v, camera.width, camera.height);
    const auto id_at = [&](const Eigen::Vector2d& p) -> std::uint32_t {
      const auto uv = PixelOf(ids, p);
      return uv ? core::IdFromRgba(ids.Pixel8(uv->first, uv->second)) : 0;
    };
    int seen = 0, own = 0;
    for (const FruitDisk& d : FruitDisks(camera, v.world_from_camera, disks, id_at)) {
      if (d.showing < kTreeViewSeenFraction * d.pixels) continue;
      ++seen;
      if (static_cast<int>(core::TreeOfId(d.id)) == v.tree) ++own, either[v.tree].insert(d.id);
    }
    seen_per_view.push_back(seen);
    if (fruit_of_tree[v.tree] > 0) one_view[v.tree].push_back(static_cast<double>(own) / fruit_of_tree[v.tree]);
  }
  r.views = static_cast<int>(views.size());
  std::vector<double> one, both;
  for (const auto& [tree, shares] : one_view) {
    one.push_back(*core::TryQuantile(shares, 0.5));
    both.push_back(static_cast<double>(either[tree].size()) / fruit_of_tree[tree]);
  }
  r.trees = static_cast<int>(one.size());
  r.fruit_seen_median = core::TryQuantile(seen_per_view, 0.5);
  r.fruit_seen_max = core::TryQuantile(seen_per_view, 1.0);
  r.share_seen_one_view_median = core::TryQuantile(one, 0.5);
  r.share_seen_both_views_median = core::TryQuantile(both, 0.5);
  return r;
}

std::optional<double> TrueLai(const core::TrueCanopy& c) {
  if (!c.leaf_area_m2 || !(c.footprint_area_m2 > 0.0)) return std::nullopt;
  return *c.leaf_area_m2 / c.footprint_area_m2;
}

GroveRealism MeasureGroveRealism(std::span<const core::TrueCanopy> canopies, std::span<const core::TrueFruit> fruits) {
  GroveRealism r;
  r.trees = static_cast<int>(canopies.size());
  std::map<int, double> per_tree;
  std::vector<double> diameter, per, area, lai;
  for (const core::TrueCanopy& c : canopies) per_tree[c.tree] = 0.0;
  for (const core::TrueFruit& f : fruits) {
    per_tree[f.tree] += 1.0;
    diameter.push_back(2000.0 * f.radius_m);
  }
  for (const auto& [tree, n] : per_tree) per.push_back(n);
  for (const core::TrueCanopy& c : canopies) {
    if (c.leaf_area_m2) area.push_back(*c.leaf_area_m2);
    if (const std::optional<double> l = TrueLai(c)) lai.push_back(*l);
  }
  r.fruit_per_tree_median = core::TryQuantile(per, 0.5);
  r.fruit_diameter_mm_median = core::TryQuantile(diameter, 0.5);
  r.leaf_area_m2_median = core::TryQuantile(area, 0.5);
  r.lai_median = core::TryQuantile(lai, 0.5);
  return r;
}

}  // namespace grove::eval
