// Feature and fruit detection (dissertation ch. 5). Leaf detection (Fig 5-6): sharpen → opening
// with a large disk (5-1: erosion then dilation) → watershed → in each segment the opened image's
// threshold raised from 0 until the bright area falls under a quarter of the segment → opening
// with a small disk → one point per segment, its patch's centre. The large disk's radius is the
// segment-size factor the dissertation left open (its code: 8 px); AutoSegmentSize picks it from
// the image. Fruit: Table 5-1 counts a fruit detected when a leaf-detection point falls on it
// (colour-blind); the testbed adds a shape filter (round patches) and a colour detector.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/config.h"
#include "core/png.h"

namespace grove::algos {

struct LeafDetectionOptions {
  int segment_size_px = 7;        // the large opening disk's radius (0: AutoSegmentSize)
  int small_disk_px = 2;          // the second opening's radius
  double bright_fraction = 0.25;  // the patch: the brightest quarter of its segment
  int min_segment_px = 40;        // smaller segments are noise
  double max_elongation = 4.0;    // thinner segments (bounding-box side ratio) are skipped
};

struct Patch {
  Eigen::Vector2d centre;
  double area_px = 0.0;                                                // the bright patch
  double circularity = 0.0;                                            // 4π area / perimeter², 1 for a disk
  double mean_hue_deg = 0.0, mean_saturation = 0.0, mean_value = 0.0;  // of the patch, HSV (0–360, 0–1)
};

std::vector<Patch> DetectLeaves(const core::Image& rgb, const LeafDetectionOptions& options);

// The segment-size factor from the image (ch. 5's future work: "varying the size of segment
// iteratively"): the radius whose opening keeps half the canopy's grey-level variance (texture
// finer than the leaves is what the opening should remove), sky left out.
int AutoSegmentSize(const core::Image& rgb);

struct FruitDetectionOptions {
  double min_circularity = 0.7;  // shape detector: patches this round
  double min_area_px = 30.0;
  double max_area_px = 5000.0;
  // Colour detector (ripe fruit only): orange hue, saturated, bright.
  double hue_min_deg = 10.0, hue_max_deg = 50.0;
  double min_saturation = 0.55, min_value = 0.35;
};

// The scenario's pipeline.detection section.
struct DetectionOptions {
  bool enabled = false;
  int segment_size_px = 0;  // the large opening's radius; 0: AutoSegmentSize on the first frame
  int every_nth_frame = 1;
  void Visit(core::FieldVisitor& v);  // every field with its range
  void Validate() const;              // InputError naming each field out of range (core::ValidateOptions)
};

// Fruit among the leaf patches, by shape.
std::vector<Eigen::Vector2d> FruitByShape(const std::vector<Patch>& patches, const FruitDetectionOptions& options);
// Fruit by colour: the centres of orange blobs.
std::vector<Eigen::Vector2d> FruitByColour(const core::Image& rgb, const FruitDetectionOptions& options);

}  // namespace grove::algos
