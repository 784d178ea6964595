// The objects a camera frame shows, read from its truth/ids image: one mask per id with its box,
// and the mask in the encodings the annotation formats use (COCO's RLE, an outline polygon).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/png.h"

namespace grove::exporters {

// What an annotation calls an object. COCO's category_id is the value, YOLO's class the value − 1.
enum class Category { kRipeFruit = 1, kUnripeFruit = 2, kTrunk = 3, kLeaf = 4, kOccluder = 5 };
inline constexpr Category kCategories[] = {Category::kRipeFruit, Category::kUnripeFruit, Category::kTrunk, Category::kLeaf,
                                           Category::kOccluder};
const char* CategoryName(Category category);  // "ripe_fruit", …

// The object a pixel's id belongs to: an occluder's stem and leaves are one (its instance-0 id), a
// tree's trunk and branches are one (the trunk's id); every other id is an object of its own.
std::uint32_t ObjectOf(std::uint32_t id);

// One object's visible pixels in one frame.
struct Instance {
  std::uint32_t id = 0;  // the object's 32-bit id (ObjectOf; core/ids.h)
  Category category = Category::kTrunk;
  std::vector<std::uint32_t> pixels;               // column-major indices x·height + y, ascending (COCO's order)
  int x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // the tight box, pixel indices (inclusive)
  std::optional<double> depth_m;                   // the median of its pixels' true depth
};

// Every trunk, fruit and occluder (leaves too where `leaves`) that frame `frame`'s `ids` (RGBA8,
// the id little-endian) shows, ordered by id; `depth` (16-bit mm, same size) gives depth_m. A
// fruit's ripeness comes from `ripe` (truth/fruits.csv). InputError naming the frame's file for
// an image of another format or size, or a fruit that truth/fruits.csv lacks.
std::vector<Instance> FrameInstances(const core::Image& ids, const core::Image& depth, const std::map<std::uint32_t, bool>& ripe,
                                     bool leaves, int frame = 0);

// COCO's run-length encoding of a mask given by its ascending column-major pixel indices: the
// lengths of alternating runs of 0 and 1 over the image's height·width pixels, a run of 0 first.
std::vector<std::uint32_t> RunLengths(const std::vector<std::uint32_t>& pixels, int width, int height);
// Those run lengths as COCO's compressed string (pycocotools' rleToString: each count after the
// second as its difference from the count two before, in 5-bit groups, ASCII from '0').
std::string CompressedRle(const std::vector<std::uint32_t>& counts);

// The outline of the mask's largest 8-connected part, its vertices the centres of boundary pixels
// (OpenCV's findContours, CHAIN_APPROX_SIMPLE), as x, y pixel indices; empty for an empty mask.
// `parts` is set to how many 8-connected parts the mask has.
std::vector<std::pair<int, int>> LargestOutline(const Instance& instance, int height, int* parts);

}  // namespace grove::exporters
