// OpenCV's Stitcher in its own translation unit: opencv2/stitching.hpp is a heavy header.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/stitching.hpp>

#include <algorithm>

#include "algos/mosaic/sequence_mosaic.h"

namespace grove::algos {

core::Image StitchScans(const std::vector<core::Image>& frames, std::string* status) {
  std::vector<cv::Mat> images;
  for (const core::Image& f : frames) {
    cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.data.data())), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    images.push_back(bgr);
  }
  cv::Ptr<cv::Stitcher> stitcher = cv::Stitcher::create(cv::Stitcher::SCANS);
  // A sequence: only neighbours within two frames are matched (all pairs grow as n²).
  cv::Mat mask(static_cast<int>(images.size()), static_cast<int>(images.size()), CV_8U, cv::Scalar(0));
  for (int i = 0; i < mask.rows; ++i) {
    for (int j = std::max(0, i - 2); j <= std::min(mask.cols - 1, i + 2); ++j) mask.at<std::uint8_t>(i, j) = 1;
  }
  stitcher->setMatchingMask(mask.getUMat(cv::ACCESS_READ));
  cv::Mat pano;
  const cv::Stitcher::Status s = stitcher->stitch(images, pano);
  if (s != cv::Stitcher::OK || pano.empty()) {
    *status = s == cv::Stitcher::ERR_NEED_MORE_IMGS              ? "failed: too few matching images"
              : s == cv::Stitcher::ERR_HOMOGRAPHY_EST_FAIL       ? "failed: no homography"
              : s == cv::Stitcher::ERR_CAMERA_PARAMS_ADJUST_FAIL ? "failed: camera adjustment"
                                                                 : "failed";
    return {};
  }
  *status = "ok";
  cv::Mat rgba;
  cv::cvtColor(pano, rgba, cv::COLOR_BGR2RGBA);
  // Where the panorama is black, nothing was stitched (the Stitcher fills its mask with black).
  core::Image out = core::Image::Make(rgba.cols, rgba.rows, 4);
  for (int y = 0; y < rgba.rows; ++y) {
    for (int x = 0; x < rgba.cols; ++x) {
      const cv::Vec4b p = rgba.at<cv::Vec4b>(y, x);
      std::uint8_t* o = out.Pixel8(x, y);
      o[0] = p[0], o[1] = p[1], o[2] = p[2];
      o[3] = (p[0] | p[1] | p[2]) ? 255 : 0;
    }
  }
  return out;
}

}  // namespace grove::algos
