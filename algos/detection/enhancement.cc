#include "algos/detection/enhancement.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>

#include "core/error.h"

namespace grove::algos {

core::Image Enhance(const core::Image& image, std::string_view method) {
  if (image.bit_depth != 8 || image.channels != 3) throw core::RuntimeError("Enhance: expected an RGB8 image");
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat grey, out;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  if (method == "none") {
    out = grey;
  } else if (method == "equalize") {
    cv::equalizeHist(grey, out);
  } else if (method == "hsv_value") {
    cv::Mat hsv;
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    cv::extractChannel(hsv, out, 2);
  } else if (method == "sharpen") {
    cv::Mat blurred;
    cv::GaussianBlur(grey, blurred, cv::Size(0, 0), 1.5);
    cv::addWeighted(grey, 1.8, blurred, -0.8, 0, out);
  } else if (method == "emboss") {
    const cv::Mat kernel = (cv::Mat_<float>(3, 3) << -2, -1, 0, -1, 1, 1, 0, 1, 2);
    cv::filter2D(grey, out, CV_8U, kernel);  // the kernel sums to 1: grey plus its relief
  } else {
    throw core::RuntimeError("Enhance: unknown method '" + std::string(method) + "'");
  }
  core::Image result = core::Image::Make(image.width, image.height, 1);
  for (int y = 0; y < out.rows; ++y)
    std::copy(out.ptr<std::uint8_t>(y), out.ptr<std::uint8_t>(y) + out.cols, result.Pixel8(0, y));
  return result;
}

double GridCoverage(const std::vector<Eigen::Vector2d>& points, int width, int height, int cells) {
  std::vector<char> hit(static_cast<size_t>(cells * cells), 0);
  for (const Eigen::Vector2d& p : points) {
    const int i = std::clamp(static_cast<int>(p.x() * cells / width), 0, cells - 1);
    const int j = std::clamp(static_cast<int>(p.y() * cells / height), 0, cells - 1);
    hit[static_cast<size_t>(j * cells + i)] = 1;
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), 1)) / static_cast<double>(cells * cells);
}

}  // namespace grove::algos
