#include "exporters/masks.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

#include "core/error.h"
#include "core/ids.h"

namespace grove::exporters {

const char* CategoryName(Category category) {
  switch (category) {
    case Category::kRipeFruit:
      return "ripe_fruit";
    case Category::kUnripeFruit:
      return "unripe_fruit";
    case Category::kTrunk:
      return "trunk";
    case Category::kLeaf:
      return "leaf";
    case Category::kOccluder:
      return "occluder";
  }
  return "";
}

namespace {

std::string FrameFile(const char* folder, int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "truth/%s/%06d.png", folder, frame);
  return name;
}

std::optional<Category> CategoryOf(std::uint32_t id, const std::map<std::uint32_t, bool>& ripe, bool leaves, int frame) {
  switch (core::ClassOfId(id)) {
    case core::IdClass::kTrunk:
    case core::IdClass::kBranch:  // wood: the trunk's category
      return Category::kTrunk;
    case core::IdClass::kOccluder:
      return Category::kOccluder;
    case core::IdClass::kLeaf:
      if (leaves) return Category::kLeaf;
      return std::nullopt;
    case core::IdClass::kFruit: {
      const auto it = ripe.find(id);
      if (it == ripe.end())
        throw core::InputError(core::Problem{FrameFile("ids", frame), 0, 0, "",
                                             "shows fruit " + std::to_string(id) + ", which truth/fruits.csv lacks"});
      return it->second ? Category::kRipeFruit : Category::kUnripeFruit;
    }
    default:
      return std::nullopt;  // sky, ground
  }
}

}  // namespace

std::uint32_t ObjectOf(std::uint32_t id) {
  switch (core::ClassOfId(id)) {
    case core::IdClass::kOccluder:
      return id & ~core::kMaxInstance;
    case core::IdClass::kBranch:  // a tree's wood is one object: its trunk's
      return core::MakeId(core::IdClass::kTrunk, core::TreeOfId(id), 1);
    default:
      return id;
  }
}

std::vector<Instance> FrameInstances(const core::Image& ids, const core::Image& depth, const std::map<std::uint32_t, bool>& ripe,
                                     bool leaves, int frame) {
  if (ids.channels != 4 || ids.bit_depth != 8) {
    throw core::InputError(core::Problem{FrameFile("ids", frame), 0, 0, "", "is not RGBA8 (the id little-endian)"});
  }
  if (depth.width != ids.width || depth.height != ids.height || depth.channels != 1 || depth.bit_depth != 16) {
    throw core::InputError(core::Problem{FrameFile("depth", frame), 0, 0, "", "is not 16-bit grey of its ids image's size"});
  }
  std::map<std::uint32_t, Instance> found;
  std::map<std::uint32_t, std::vector<std::uint16_t>> depths;
  std::set<std::uint32_t> skipped;  // ids that are no object (ground, leaves unless asked)
  for (int x = 0; x < ids.width; ++x) {
    for (int y = 0; y < ids.height; ++y) {
      const std::uint32_t id = core::IdFromRgba(ids.Pixel8(x, y));
      if (id == 0 || skipped.count(id)) continue;
      const std::uint32_t object = ObjectOf(id);
      auto it = found.find(object);
      if (it == found.end()) {
        const std::optional<Category> category = CategoryOf(id, ripe, leaves, frame);
        if (!category) {
          skipped.insert(id);
          continue;
        }
        it = found.emplace(object, Instance{object, *category, {}, x, y, x, y, std::nullopt}).first;
      }
      Instance& o = it->second;
      o.pixels.push_back(static_cast<std::uint32_t>(x) * ids.height + y);
      o.x_min = std::min(o.x_min, x), o.x_max = std::max(o.x_max, x);
      o.y_min = std::min(o.y_min, y), o.y_max = std::max(o.y_max, y);
      const std::uint16_t mm = *depth.Pixel16(x, y);
      if (mm > 0) depths[object].push_back(mm);
    }
  }
  std::vector<Instance> out;
  out.reserve(found.size());
  for (auto& [id, o] : found) {
    std::vector<std::uint16_t>& d = depths[id];
    if (!d.empty()) {
      const size_t half = d.size() / 2;
      std::nth_element(d.begin(), d.begin() + half, d.end());
      double mm = d[half];
      if (d.size() % 2 == 0) mm = 0.5 * (mm + *std::max_element(d.begin(), d.begin() + half));
      o.depth_m = mm / 1000.0;
    }
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<std::uint32_t> RunLengths(const std::vector<std::uint32_t>& pixels, int width, int height) {
  const std::uint32_t total = static_cast<std::uint32_t>(width) * height;
  std::vector<std::uint32_t> counts;
  std::uint32_t at = 0;  // the next pixel not yet counted
  for (size_t i = 0; i < pixels.size();) {
    size_t j = i + 1;
    while (j < pixels.size() && pixels[j] == pixels[j - 1] + 1) ++j;
    counts.push_back(pixels[i] - at);  // zeros before the run (0 for a run at the start)
    counts.push_back(static_cast<std::uint32_t>(j - i));
    at = pixels[j - 1] + 1;
    i = j;
  }
  if (at < total || counts.empty()) counts.push_back(total - at);
  return counts;
}

std::string CompressedRle(const std::vector<std::uint32_t>& counts) {
  std::string s;
  for (size_t i = 0; i < counts.size(); ++i) {
    long long x = counts[i];
    if (i > 2) x -= static_cast<long long>(counts[i - 2]);
    bool more = true;
    while (more) {
      int c = static_cast<int>(x & 0x1f);
      x >>= 5;  // arithmetic: a negative difference keeps its sign
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

std::vector<std::pair<int, int>> LargestOutline(const Instance& instance, int height, int* parts) {
  *parts = 0;
  if (instance.pixels.empty()) return {};
  // The box with a pixel of margin, so that an outline never touches the border.
  const int x0 = instance.x_min - 1, y0 = instance.y_min - 1;
  cv::Mat mask = cv::Mat::zeros(instance.y_max - y0 + 2, instance.x_max - x0 + 2, CV_8U);
  for (const std::uint32_t p : instance.pixels) {
    const int x = static_cast<int>(p / height), y = static_cast<int>(p % height);
    mask.at<std::uint8_t>(y - y0, x - x0) = 255;
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  *parts = n - 1;
  int largest = 1;
  for (int k = 2; k < n; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = k;
  }
  cv::Mat part = labels == largest;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(part, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (contours.empty()) return {};
  std::vector<std::pair<int, int>> outline;
  outline.reserve(contours[0].size());
  for (const cv::Point& q : contours[0]) outline.emplace_back(q.x + x0, q.y + y0);
  return outline;
}

}  // namespace grove::exporters
