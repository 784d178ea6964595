#include "algos/detection/fruit_detection.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace grove::algos {
namespace {

cv::Mat Rgb(const core::Image& image) {
  if (image.bit_depth != 8 || image.channels != 3) throw core::RuntimeError("detection: expected an RGB8 image");
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
}

cv::Mat Disk(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)); }

cv::Mat SharpGrey(const cv::Mat& rgb) {
  cv::Mat grey, blurred, sharp;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::GaussianBlur(grey, blurred, cv::Size(0, 0), 1.5);
  cv::addWeighted(grey, 1.8, blurred, -0.8, 0, sharp);  // unsharp mask
  return sharp;
}

}  // namespace

int AutoSegmentSize(const core::Image& image) {
  const cv::Mat grey = SharpGrey(Rgb(image));
  cv::Scalar mean, sd;
  cv::meanStdDev(grey, mean, sd);
  const double total = sd[0] * sd[0];
  for (int r = 1; r <= 30; ++r) {
    cv::Mat opened;
    cv::morphologyEx(grey, opened, cv::MORPH_OPEN, Disk(r));
    cv::meanStdDev(opened, mean, sd);
    if (sd[0] * sd[0] <= 0.5 * total) return r;
  }
  return 30;
}

std::vector<Patch> DetectLeaves(const core::Image& image, const LeafDetectionOptions& o) {
  const cv::Mat rgb = Rgb(image);
  const cv::Mat grey = SharpGrey(rgb);
  const int r = o.segment_size_px > 0 ? o.segment_size_px : AutoSegmentSize(image);
  cv::Mat opened;
  cv::morphologyEx(grey, opened, cv::MORPH_OPEN, Disk(r));  // eq 5-1
  // Watershed from the opened image's regional maxima (one marker per bright plateau).
  cv::Mat dilated, peaks;
  cv::dilate(opened, dilated, Disk(r));
  cv::compare(opened, dilated, peaks, cv::CMP_GE);
  cv::Mat markers;
  const int n = cv::connectedComponents(peaks, markers, 8, CV_32S);
  cv::Mat opened3;
  cv::cvtColor(opened, opened3, cv::COLOR_GRAY2BGR);
  cv::watershed(opened3, markers);  // labels 1…n−1, −1 on the ridges
  // Per segment: its pixels' grey levels, to find the brightest quarter.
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
  std::vector<int> threshold(static_cast<size_t>(n), 256);
  for (int l = 1; l < n; ++l) {
    auto& v = levels[l];
    const cv::Rect& b = boxes[l];
    if (static_cast<int>(v.size()) < o.min_segment_px || b.width == 0 || b.height == 0) continue;
    if (std::max(b.width, b.height) > o.max_elongation * std::min(b.width, b.height)) continue;  // thin
    // The threshold raised from 0 until the bright area is under the fraction: a quantile.
    const size_t k = static_cast<size_t>((1.0 - o.bright_fraction) * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    threshold[l] = v[k] + 1;
  }
  cv::Mat bright(markers.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < markers.rows; ++y) {
    for (int x = 0; x < markers.cols; ++x) {
      const int l = markers.at<int>(y, x);
      if (l > 0 && grey.at<std::uint8_t>(y, x) >= threshold[l]) bright.at<std::uint8_t>(y, x) = 255;
    }
  }
  cv::morphologyEx(bright, bright, cv::MORPH_OPEN, Disk(o.small_disk_px));
  // Each remaining blob is a patch; its centre is the feature.
  cv::Mat blobs, stats, centroids, hsv;
  const int m = cv::connectedComponentsWithStats(bright, blobs, stats, centroids, 8, CV_32S);
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  std::vector<cv::Vec3d> hsv_sum(static_cast<size_t>(m), cv::Vec3d(0, 0, 0));
  for (int y = 0; y < blobs.rows; ++y) {
    for (int x = 0; x < blobs.cols; ++x) {
      const int b = blobs.at<int>(y, x);
      if (b > 0) {
        const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
        hsv_sum[b] += cv::Vec3d(p[0], p[1], p[2]);
      }
    }
  }
  std::vector<Patch> out;
  for (int b = 1; b < m; ++b) {
    const double area = stats.at<int>(b, cv::CC_STAT_AREA);
    cv::Mat one = blobs == b;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(one, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    const double perimeter = contours.empty() ? 0.0 : cv::arcLength(contours[0], true);
    Patch p;
    p.centre = Eigen::Vector2d(centroids.at<double>(b, 0), centroids.at<double>(b, 1));
    p.area_px = area;
    p.circularity = perimeter > 0 ? std::min(1.0, 4.0 * CV_PI * area / (perimeter * perimeter)) : 0.0;
    p.mean_hue_deg = 2.0 * hsv_sum[b][0] / area;  // OpenCV's hue is 0–180
    p.mean_saturation = hsv_sum[b][1] / area / 255.0;
    p.mean_value = hsv_sum[b][2] / area / 255.0;
    out.push_back(p);
  }
  return out;
}

void DetectionOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Integer("segment_size_px", segment_size_px, 0, 200);
  v.Integer("every_nth_frame", every_nth_frame, 1, 100000);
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
