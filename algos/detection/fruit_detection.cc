#include "algos/detection/fruit_detection.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "algos/features/matching.h"
#include "core/error.h"

namespace grove::algos {
namespace {

cv::Mat Rgb(const core::Image& image) {
  if (image.bit_depth != 8 || image.channels != 3) throw core::RuntimeError("detection: expected an RGB8 image");
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
}

cv::Mat Disk(int r) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
}

cv::Mat SharpGrey(const cv::Mat& rgb) {
  cv::Mat grey, blurred, sharp;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::GaussianBlur(grey, blurred, cv::Size(0, 0), 1.5);
  cv::addWeighted(grey, 1.8, blurred, -0.8, 0, sharp);  // unsharp mask
  return sharp;
}

}  // namespace

int AutoSegmentSize(const core::Image& image) {
  // On the smoothed grey levels, not the sharpened: in a dark (backlit) frame the sensor's noise,
  // which sharpening amplifies, is the finest texture, and an opening of 2 px removes half of it.
  cv::Mat grey;
  cv::cvtColor(Rgb(image), grey, cv::COLOR_RGB2GRAY);
  cv::GaussianBlur(grey, grey, cv::Size(0, 0), 1.5);
  // The canopy's texture alone: sky specks between backlit leaves are the brightest, smallest
  // detail of the frame, and would set the size (2 px) if their variance counted. Sky pixels
  // (and a 2-px margin) take the canopy's median and are left out of the variance.
  const core::Image sky_image = SkyMask(image);
  cv::Mat sky(image.height, image.width, CV_8U, const_cast<std::uint8_t*>(sky_image.data.data())), near_sky, canopy;
  cv::dilate(sky, near_sky, Disk(2));
  cv::bitwise_not(near_sky, canopy);
  if (cv::countNonZero(canopy) < 100) return 30;  // (almost) all sky: no leaves to size
  std::vector<std::uint8_t> levels;
  for (int y = 0; y < grey.rows; ++y) {
    for (int x = 0; x < grey.cols; ++x) {
      if (canopy.at<std::uint8_t>(y, x)) levels.push_back(grey.at<std::uint8_t>(y, x));
    }
  }
  std::nth_element(levels.begin(), levels.begin() + static_cast<std::ptrdiff_t>(levels.size() / 2), levels.end());
  grey.setTo(levels[levels.size() / 2], near_sky);
  cv::Scalar mean, sd;
  cv::meanStdDev(grey, mean, sd, canopy);
  const double total = sd[0] * sd[0];
  for (int r = 1; r <= 30; ++r) {
    cv::Mat opened;
    cv::morphologyEx(grey, opened, cv::MORPH_OPEN, Disk(r));
    cv::meanStdDev(opened, mean, sd, canopy);
    if (sd[0] * sd[0] <= 0.5 * total) return r;
  }
  return 30;
}

// Ch. 5's leaf detection, step by step as Fig 5-6 draws it and segment_detect.m (Appendix) runs it.
std::vector<Patch> DetectLeaves(const core::Image& image, const LeafDetectionOptions& o) {
  const cv::Mat rgb = Rgb(image);
  // 1. "Image → Sharpness" (Fig 5-6): an unsharp mask of the grey levels.
  const cv::Mat grey = SharpGrey(rgb);
  // 2. "Opening (Large Mask)", eq 5-1: A ∘ B = (A ⊗ B) ⊕ B with a disk of the segment size
  //    (segment_detect.m: strel('disk', 8)); "with a large mask … inadequately small segment can be
  //    avoided".
  const int r = o.segment_size_px > 0 ? o.segment_size_px : AutoSegmentSize(image);
  cv::Mat opened;
  cv::morphologyEx(grey, opened, cv::MORPH_OPEN, Disk(r));
  // 3. "Watershed Segmentation" of the opened image (segment_detect.m: watershed(−opened), so the
  //    basins are its bright plateaus): flooded from one marker per regional maximum.
  cv::Mat dilated, peaks;
  cv::dilate(opened, dilated, Disk(r));
  cv::compare(opened, dilated, peaks, cv::CMP_GE);
  cv::Mat markers;
  const int n = cv::connectedComponents(peaks, markers, 8, CV_32S);
  cv::Mat opened3;
  cv::cvtColor(opened, opened3, cv::COLOR_GRAY2BGR);
  cv::watershed(opened3, markers);  // labels 1…n−1, −1 on the ridges
  std::vector<std::vector<std::uint8_t>> levels(static_cast<size_t>(n));
  std::vector<cv::Rect> boxes(static_cast<size_t>(n), cv::Rect());
  for (int y = 0; y < markers.rows; ++y) {
    for (int x = 0; x < markers.cols; ++x) {
      const int l = markers.at<int>(y, x);
      if (l <= 0) continue;
      levels[l].push_back(opened.at<std::uint8_t>(y, x));
      boxes[l] |= cv::Rect(x, y, 1, 1);
    }
  }
  // 4. "Selecting segment by threshold" (Fig 5-4): in each segment the opened image's intensity
  //    patch, the threshold "increases from zero until an area of the binary image becomes a
  //    quarter of the area of the segment" — the level that leaves under bright_fraction of it
  //    brighter (segment_detect.m steps it by 1 % of the range; the quantile is that level
  //    exactly). Too small segments and "thinner segments" (bounding-box side ratio) are skipped.
  std::vector<int> threshold(static_cast<size_t>(n), 256);
  for (int l = 1; l < n; ++l) {
    auto& v = levels[l];
    const cv::Rect& b = boxes[l];
    if (static_cast<int>(v.size()) < o.min_segment_px || b.width == 0 || b.height == 0) continue;
    if (std::max(b.width, b.height) > o.max_elongation * std::min(b.width, b.height)) continue;  // thin
    const size_t k = static_cast<size_t>((1.0 - o.bright_fraction) * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    threshold[l] = v[k] + 1;
  }
  cv::Mat bright(markers.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < markers.rows; ++y) {
    for (int x = 0; x < markers.cols; ++x) {
      const int l = markers.at<int>(y, x);
      if (l > 0 && opened.at<std::uint8_t>(y, x) >= threshold[l]) bright.at<std::uint8_t>(y, x) = 255;
    }
  }
  // 5. "Opening (Small Mask)" (Fig 5-5 B: "to reflect the actual image").
  cv::morphologyEx(bright, bright, cv::MORPH_OPEN, Disk(o.small_disk_px));
  // 6. "compute Center of segment" (Fig 5-5 A): one point per segment, the centroid of its
  //    selected patch (segment_detect.m: regionprops(bw, 'Centroid') of the segment's binary image).
  struct Sum {
    double area = 0.0, x = 0.0, y = 0.0;
    cv::Vec3d hsv{0, 0, 0};
  };
  std::vector<Sum> sums(static_cast<size_t>(n));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  for (int y = 0; y < markers.rows; ++y) {
    for (int x = 0; x < markers.cols; ++x) {
      const int l = markers.at<int>(y, x);
      if (l <= 0 || !bright.at<std::uint8_t>(y, x)) continue;
      Sum& s = sums[static_cast<size_t>(l)];
      s.area += 1.0, s.x += x, s.y += y;
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      s.hsv += cv::Vec3d(p[0], p[1], p[2]);
    }
  }
  std::vector<Patch> out;
  for (int l = 1; l < n; ++l) {
    const Sum& s = sums[static_cast<size_t>(l)];
    if (s.area <= 0.0) continue;
    // The patch's shape (the testbed's fruit filter; ch. 5 has none): its outline's length
    // summed over its pieces, for the circularity 4π area / perimeter².
    const cv::Rect& box = boxes[static_cast<size_t>(l)];  // the segment's pixels lie inside its box
    cv::Mat one = (markers(box) == l) & bright(box);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(one, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    double perimeter = 0.0;
    for (const auto& c : contours) perimeter += cv::arcLength(c, true);
    Patch p;
    p.centre = Eigen::Vector2d(s.x / s.area, s.y / s.area);
    p.area_px = s.area;
    p.circularity = perimeter > 0 ? std::min(1.0, 4.0 * CV_PI * s.area / (perimeter * perimeter)) : 0.0;
    p.mean_hue_deg = 2.0 * s.hsv[0] / s.area;  // OpenCV's hue is 0–180
    p.mean_saturation = s.hsv[1] / s.area / 255.0;
    p.mean_value = s.hsv[2] / s.area / 255.0;
    out.push_back(p);
  }
  return out;
}

void DetectionOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Integer("segment_size_px", segment_size_px, 0, 200);
  v.Integer("every_nth_frame", every_nth_frame, 1, 100000);
}

void DetectionOptions::Validate() const {
  core::ValidateOptions(*this, "pipeline.detection");
}

std::vector<Eigen::Vector2d> FruitByShape(const std::vector<Patch>& patches, const FruitDetectionOptions& o) {
  std::vector<Eigen::Vector2d> out;
  for (const Patch& p : patches) {
    if (p.circularity >= o.min_circularity && p.area_px >= o.min_area_px && p.area_px <= o.max_area_px) {
      out.push_back(p.centre);
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> FruitByColour(const core::Image& image, const FruitDetectionOptions& o) {
  cv::Mat hsv, mask, blobs, stats, centroids;
  cv::cvtColor(Rgb(image), hsv, cv::COLOR_RGB2HSV);
  cv::inRange(hsv, cv::Scalar(o.hue_min_deg / 2, o.min_saturation * 255, o.min_value * 255),
              cv::Scalar(o.hue_max_deg / 2, 255, 255), mask);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, Disk(2));
  const int m = cv::connectedComponentsWithStats(mask, blobs, stats, centroids, 8, CV_32S);
  std::vector<Eigen::Vector2d> out;
  for (int b = 1; b < m; ++b) {
    const double area = stats.at<int>(b, cv::CC_STAT_AREA);
    if (area >= o.min_area_px && area <= o.max_area_px) out.emplace_back(centroids.at<double>(b, 0), centroids.at<double>(b, 1));
  }
  return out;
}

}  // namespace grove::algos
