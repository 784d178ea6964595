// coco, yolo and yolo-seg: one annotation per object a frame shows (exporters/masks.h).
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/camera_model.h"
#include "core/config.h"
#include "core/ids.h"
#include "core/recording.h"
#include "exporters/masks.h"
#include "exporters/writers.h"

namespace grove::exporters {
namespace {

namespace fs = std::filesystem;
namespace files = core::files;

// How many pixels the fruit would cover unoccluded: those whose ray meets its sphere. nullopt
// when the camera is inside it or the sphere reaches behind the camera.
std::optional<long> UnoccludedPixels(const core::CameraModel& camera, const std::vector<Eigen::Vector3d>& rays,
                                     const Eigen::Vector3d& center_in_camera, double radius_m) {
  if (center_in_camera.z() <= radius_m) return std::nullopt;
  // The sphere's image lies within the box of its silhouette's points (projected through the
  // lens), grown by 2 px for the lens's curvature between them.
  const Eigen::Vector3d c = center_in_camera;
  const Eigen::Vector3d axis = c.normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  const double d = c.norm(), s = std::sqrt(d * d - radius_m * radius_m);
  double x0 = camera.width, y0 = camera.height, x1 = -1, y1 = -1;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64.0;
    // A point on the silhouette circle: tangent rays of length s from the camera.
    const Eigen::Vector3d dir = (axis * s / d + (std::cos(a) * u + std::sin(a) * v) * radius_m / d).normalized();
    const std::optional<Eigen::Vector2d> p = camera.Project(dir * s);
    if (!p) return std::nullopt;
    x0 = std::min(x0, p->x()), y0 = std::min(y0, p->y()), x1 = std::max(x1, p->x()), y1 = std::max(y1, p->y());
  }
  // Clamped to a little past the image first: a sphere just in front of the lens and far off
  // its axis projects past any int.
  const auto px = [](double v, int limit) { return static_cast<int>(std::clamp(v, -4.0, limit + 4.0)); };
  const int ix0 = std::max(0, px(std::floor(x0), camera.width) - 2), iy0 = std::max(0, px(std::floor(y0), camera.height) - 2);
  const int ix1 = std::min(camera.width - 1, px(std::ceil(x1), camera.width) + 2);
  const int iy1 = std::min(camera.height - 1, px(std::ceil(y1), camera.height) + 2);
  long n = 0;
  const double cos_limit = s / d;  // a ray within the cone of half-angle asin(r/d) meets the sphere
  for (int y = iy0; y <= iy1; ++y) {
    for (int x = ix0; x <= ix1; ++x) {
      const Eigen::Vector3d& r = rays[static_cast<size_t>(y) * camera.width + x];
      if (r.squaredNorm() > 0 && r.dot(axis) >= cos_limit) ++n;
    }
  }
  return n;
}

std::map<std::uint32_t, bool> Ripeness(const std::vector<core::TrueFruit>& fruits) {
  std::map<std::uint32_t, bool> ripe;
  for (const core::TrueFruit& f : fruits) ripe[f.id] = f.ripe;
  return ripe;
}

nlohmann::json NumberOrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

double Thousandths(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

constexpr const char* kCocoReadme = R"(COCO instances of a Virtual Grove run (grove export --format coco)

annotations.json  COCO's object-detection format: images, categories, annotations
images/           the camera's frames as it delivered them (distorted, noisy), NNNNNN.png = frame N

images:       id = frame + 1, file_name, width, height; extra: frame, t_s (the run's clock, s)
categories:   1 ripe_fruit, 2 unripe_fruit, 3 trunk (a tree's wood: its trunk and its branches),
              4 leaf, 5 occluder (a swaying branch)
annotations:  one per object that a frame shows at least one pixel of, from truth/ids (what each
              pixel shows, aligned with the delivered frame): trunks, fruit and occluders, and
              leaves only when exported with --leaves; never the ground or the sky
  segmentation  its visible pixels, COCO's compressed RLE (column-major, size [height, width])
  area          the number of visible pixels
  bbox          [x, y, width, height] in pixels, x and y the top-left pixel's outer corner
  iscrowd       0
  extra:
  grove_id           the 32-bit id: class << 28 | tree << 16 | instance (truth/ids.yaml); an
                     occluder's stem and leaves are one object, its id the stem's (instance 0); a
                     tree's trunk and branches are one object, its id the trunk's
  tree               the tree's number (for an occluder: the occluder's)
  depth_m            the median depth of its visible pixels along the optical axis, m
  visible_fraction   fruit: visible pixels over the pixels its sphere (truth/fruits.csv) would
                     cover unoccluded within the image, to 0.001 and at most 1 (a whole fruit reads
                     0.95 to 1: the rendered icosphere and the pixel grid are not the ideal sphere);
                     null for the others
  center_distance_m  fruit: from the camera's true centre (truth/camera_poses.tum) to the fruit's
                     centre, m; null for the others
Pixel coordinates: COCO's, the top-left pixel spans [0, 1) x [0, 1).
)";

constexpr const char* kYoloReadme = R"(YOLO labels of a Virtual Grove run (grove export --format %s)

data.yaml      Ultralytics' dataset file: path, train and val (both images/: one set), names
images/        the camera's frames as it delivered them (distorted, noisy), NNNNNN.png = frame N
labels/        NNNNNN.txt per frame, one line per object that frame shows
  yolo:        class x_center y_center width height (the tight box of its visible pixels)
  yolo-seg:    class x1 y1 x2 y2 ... (the outline of its visible pixels' largest 8-connected
               part through its boundary pixels' centres, or for a part one pixel wide or high
               the box of its pixels; the other parts of an object split by an occluder are left
               out: COCO's export has every pixel)
classes:       0 ripe_fruit, 1 unripe_fruit, 2 trunk (its branches too), 3 leaf (only with --leaves),
               4 occluder
Objects are read from truth/ids (what each pixel shows); never the ground or the sky.
Coordinates are normalised: x over the image's width, y over its height, from its top-left
corner (a pixel's centre at (i + 0.5) / width).
)";

struct CameraScene {
  core::CameraModel camera;
  std::vector<core::StampedPose> true_poses;
  std::map<std::uint32_t, core::TrueFruit> fruits;
  std::map<std::uint32_t, bool> ripe;
};

// A frame's truth/ids or truth/depth image, refused (naming it) when it is not the camera's size.
core::Image ReadTruthImage(const fs::path& run, const core::RecordingFile& file, int frame, const core::CameraModel& camera) {
  core::Image image = core::ReadFrameImage(run, file, frame);
  if (image.width != camera.width || image.height != camera.height) {
    throw core::InputError(core::Problem{core::PathOf(run, file, frame).string(), 0, 0, "",
                                         std::to_string(image.width) + " x " + std::to_string(image.height) +
                                             ", not camera/intrinsics.yaml's " + std::to_string(camera.width) + " x " +
                                             std::to_string(camera.height)});
  }
  return image;
}

CameraScene ReadCameraScene(const fs::path& run, int* frames) {
  CameraScene s;
  const core::CameraRecording recording = core::LoadCameraRecording(run);
  s.camera = recording.intrinsics;
  *frames = static_cast<int>(recording.frames.size());
  s.true_poses = core::ReadPoses(run, files::kTrueCameraPoses);
  if (static_cast<int>(s.true_poses.size()) != *frames) {
    throw core::InputError(core::Problem{
        core::PathOf(run, files::kTrueCameraPoses).string(), 0, 0, "",
        std::to_string(s.true_poses.size()) + " poses for " + std::to_string(*frames) + " camera frames: one per frame"});
  }
  const std::vector<core::TrueFruit> fruits = core::ReadTrueFruits(run);
  s.ripe = Ripeness(fruits);
  for (const core::TrueFruit& f : fruits) s.fruits[f.id] = f;
  return s;
}

}  // namespace

ExportSummary WriteCoco(const fs::path& run, const fs::path& out, const ExportOptions& options) {
  int frames = 0;
  const CameraScene scene = ReadCameraScene(run, &frames);
  const core::CameraModel& camera = scene.camera;
  const std::vector<Eigen::Vector3d> rays = camera.PixelRays();
  nlohmann::json images = nlohmann::json::array(), annotations = nlohmann::json::array();
  nlohmann::json categories = nlohmann::json::array();
  for (const Category c : kCategories) {
    const bool fruit = c == Category::kRipeFruit || c == Category::kUnripeFruit;
    categories.push_back({{"id", static_cast<int>(c)},
                          {"name", CategoryName(c)},
                          {"supercategory", fruit                      ? "fruit"
                                            : c == Category::kOccluder ? "clutter"
                                                                       : "tree"}});
  }
  long long next_id = 1;
  for (int k = 0; k < frames; ++k) {
    const core::Image ids = ReadTruthImage(run, files::kTrueIdImage, k, camera);
    const core::Image depth = ReadTruthImage(run, files::kTrueDepth, k, camera);
    images.push_back({{"id", k + 1},
                      {"file_name", FrameFileName(k)},
                      {"width", camera.width},
                      {"height", camera.height},
                      {"frame", k},
                      {"t_s", scene.true_poses[k].t_s}});
    const core::Rigid3d camera_from_world = scene.true_poses[k].pose.Inverse();
    for (const Instance& o : FrameInstances(ids, depth, scene.ripe, options.leaves, k)) {
      std::optional<double> visible, distance;
      if (o.category == Category::kRipeFruit || o.category == Category::kUnripeFruit) {
        const core::TrueFruit& f = scene.fruits.at(o.id);
        const Eigen::Vector3d c = camera_from_world * f.center;
        distance = c.norm();
        const std::optional<long> whole = UnoccludedPixels(camera, rays, c, f.radius_m);
        if (whole && *whole > 0) visible = std::min(1.0, Thousandths(static_cast<double>(o.pixels.size()) / *whole));
      }
      annotations.push_back({{"id", next_id++},
                             {"image_id", k + 1},
                             {"category_id", static_cast<int>(o.category)},
                             {"segmentation",
                              {{"size", {camera.height, camera.width}},
                               {"counts", CompressedRle(RunLengths(o.pixels, camera.width, camera.height))}}},
                             {"area", o.pixels.size()},
                             {"bbox", {o.x_min, o.y_min, o.x_max - o.x_min + 1, o.y_max - o.y_min + 1}},
                             {"iscrowd", 0},
                             {"grove_id", o.id},
                             {"tree", core::TreeOfId(o.id)},
                             {"depth_m", NumberOrNull(o.depth_m)},
                             {"visible_fraction", NumberOrNull(visible)},
                             {"center_distance_m", NumberOrNull(distance)}});
    }
  }
  CopyCameraFrames(run, out / "images", frames);
  const nlohmann::json doc = {
      {"info", {{"description", "Virtual Grove run " + fs::path(run).filename().string()}, {"version", "1"}, {"year", 2026}}},
      {"images", images},
      {"annotations", annotations},
      {"categories", categories}};
  WriteOut(out, "annotations.json", doc.dump() + "\n");
  WriteOut(out, "README.txt", kCocoReadme);
  return {frames, next_id - 1, "annotations"};
}

ExportSummary WriteYolo(const fs::path& run, const fs::path& out, const ExportOptions& options) {
  int frames = 0;
  const CameraScene scene = ReadCameraScene(run, &frames);
  const double w = scene.camera.width, h = scene.camera.height;
  const bool seg = options.format == ExportFormat::kYoloSeg;
  long long labels = 0;
  for (int k = 0; k < frames; ++k) {
    const core::Image ids = ReadTruthImage(run, files::kTrueIdImage, k, scene.camera);
    const core::Image depth = ReadTruthImage(run, files::kTrueDepth, k, scene.camera);
    std::string text;
    char buf[96];
    for (const Instance& o : FrameInstances(ids, depth, scene.ripe, options.leaves, k)) {
      text += std::to_string(static_cast<int>(o.category) - 1);
      if (seg) {
        int parts = 0;
        const std::vector<std::pair<int, int>> outline = LargestOutline(o, ids.height, &parts);
        if (outline.size() >= 3) {
          for (const auto& [x, y] : outline) {
            std::snprintf(buf, sizeof buf, " %.6f %.6f", (x + 0.5) / w, (y + 0.5) / h);
            text += buf;
          }
        } else {  // a part one pixel wide or high: its pixels' box, edge to edge
          int x0 = outline[0].first, x1 = x0, y0 = outline[0].second, y1 = y0;
          for (const auto& [x, y] : outline)
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
          std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f", x0 / w, y0 / h, (x1 + 1) / w, y0 / h,
                        (x1 + 1) / w, (y1 + 1) / h, x0 / w, (y1 + 1) / h);
          text += buf;
        }
      } else {
        const double bw = o.x_max - o.x_min + 1, bh = o.y_max - o.y_min + 1;
        std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f %.6f", (o.x_min + bw / 2) / w, (o.y_min + bh / 2) / h, bw / w, bh / h);
        text += buf;
      }
      text += "\n";
      ++labels;
    }
    WriteOut(out / "labels", fs::path(FrameFileName(k)).replace_extension(".txt").string(), text);
  }
  CopyCameraFrames(run, out / "images", frames);
  // Ultralytics resolves a relative path against its own datasets folder: the folder's own.
  std::string yaml = "# Ultralytics dataset: a Virtual Grove run (README.txt); moved, change path\npath: " +
                     core::YamlQuoted(fs::absolute(options.final_dir).lexically_normal().string()) +
                     "\ntrain: images\nval: images\nnames:\n";
  for (const Category c : kCategories) yaml += "  " + std::to_string(static_cast<int>(c) - 1) + ": " + CategoryName(c) + "\n";
  WriteOut(out, "data.yaml", yaml);
  char readme[2048];
  std::snprintf(readme, sizeof readme, kYoloReadme, seg ? "yolo-seg" : "yolo");
  WriteOut(out, "README.txt", readme);
  return {frames, labels, "labels"};
}

}  // namespace grove::exporters
