#include "algos/features/matching.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>

#include "algos/features/opencv_image.h"
#include "core/error.h"
#include "core/statistics.h"

namespace grove::algos {

cv::Mat GreyMat(const core::Image& image, const char* who) {
  if (image.bit_depth != 8 || (image.channels != 1 && image.channels != 3)) {
    throw core::RuntimeError(std::string(who) + ": expected an 8-bit grey or RGB image");
  }
  cv::Mat m(image.height, image.width, image.channels == 3 ? CV_8UC3 : CV_8UC1, const_cast<std::uint8_t*>(image.data.data()));
  if (image.channels == 1) return m.clone();
  cv::Mat grey;
  cv::cvtColor(m, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

namespace {

cv::Mat Grey(const core::Image& image) {
  return GreyMat(image, "MatchFrames");
}

using core::Median;

cv::Mat SkyMat(const core::Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data())), hsv, sky;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::inRange(hsv, cv::Scalar(90, 0, 120), cv::Scalar(135, 255, 255), sky);  // OpenCV hue is 0–180
  return sky;
}

// Where corners may lie: everywhere, or off the sky and its margin.
cv::Mat CornerMask(const core::Image& image, const MatchingOptions& o) {
  if (!o.mask_sky || image.channels != 3) return cv::Mat();
  cv::Mat sky = SkyMat(image), grown, allowed;
  const int r = std::max(0, o.sky_margin_px);
  cv::dilate(sky, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  cv::bitwise_not(grown, allowed);
  return allowed;
}

std::vector<cv::Point2f> HarrisCorners(const cv::Mat& grey, const MatchingOptions& o, const cv::Mat& mask = cv::Mat()) {
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(grey, corners, o.max_features, o.harris_quality, o.harris_min_distance_px, mask, 3, o.use_harris,
                          0.04);  // an empty mask masks nothing
  return corners;
}

std::vector<Match> TrackHarris(const cv::Mat& a, const cv::Mat& b, const MatchingOptions& o, const cv::Mat& mask) {
  std::vector<cv::Point2f> corners = HarrisCorners(a, o, mask);
  std::vector<Match> out;
  if (corners.empty()) return out;
  std::vector<cv::Point2f> tracked;
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(a, b, corners, tracked, status, error, cv::Size(o.lk_window_px, o.lk_window_px), 3);
  for (size_t i = 0; i < corners.size(); ++i) {
    if (status[i]) out.push_back({{corners[i].x, corners[i].y}, {tracked[i].x, tracked[i].y}});
  }
  return out;
}

std::vector<Match> MatchDescriptors(const cv::Mat& a, const cv::Mat& b, const MatchingOptions& o) {
  cv::Ptr<cv::Feature2D> detector;
  int norm = cv::NORM_L2;
  switch (o.features) {
    case Detector::kSift:
      detector = cv::SIFT::create(o.max_features);
      break;
    case Detector::kOrb:
      detector = cv::ORB::create(o.max_features);
      norm = cv::NORM_HAMMING;
      break;
    case Detector::kAkaze:
      detector = cv::AKAZE::create();
      norm = cv::NORM_HAMMING;
      break;
    default:
      throw core::RuntimeError("MatchFrames: no descriptors for features '" + std::string(core::NameOf(o.features)) + "'");
  }
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  detector->detectAndCompute(a, cv::noArray(), ka, da);
  detector->detectAndCompute(b, cv::noArray(), kb, db);
  std::vector<Match> out;
  if (da.empty() || db.empty()) return out;
  cv::BFMatcher matcher(norm);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(da, db, knn, 2);
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < o.ratio * m[1].distance) {
      const cv::Point2f p = ka[m[0].queryIdx].pt, q = kb[m[0].trainIdx].pt;
      out.push_back({{p.x, p.y}, {q.x, q.y}});
    }
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> DetectCorners(const core::Image& frame, const MatchingOptions& options) {
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point2f& c : HarrisCorners(Grey(frame), options, CornerMask(frame, options))) out.emplace_back(c.x, c.y);
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> PyramidCorners(const core::Image& frame, const MatchingOptions& options, int layers) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  cv::Mat grey = Grey(frame), mask = CornerMask(frame, options);
  MatchingOptions o = options;
  for (int l = 0; l < layers; ++l) {
    std::vector<Eigen::Vector2d> corners;
    const double scale = std::ldexp(1.0, l);
    for (const cv::Point2f& c : HarrisCorners(grey, o, mask)) corners.emplace_back(c.x * scale, c.y * scale);
    out.push_back(std::move(corners));
    cv::Mat down_grey, down_mask;
    cv::pyrDown(grey, down_grey);
    if (!mask.empty()) cv::resize(mask, down_mask, down_grey.size(), 0, 0, cv::INTER_NEAREST);
    grey = down_grey, mask = down_mask;
    o.max_features = std::max(4, o.max_features / 4);
    o.harris_min_distance_px = std::max(2.0, o.harris_min_distance_px / 2);
  }
  return out;
}

core::Image SkyMask(const core::Image& frame) {
  if (frame.bit_depth != 8 || frame.channels != 3) throw core::RuntimeError("SkyMask: expected an RGB8 image");
  const cv::Mat sky = SkyMat(frame);
  core::Image out = core::Image::Make(frame.width, frame.height, 1);
  std::copy(sky.data, sky.data + sky.total(), out.data.begin());
  return out;
}

std::vector<std::optional<Eigen::Vector2d>> TrackPoints(const core::Image& frame1, const core::Image& frame2,
                                                        const std::vector<Eigen::Vector2d>& points, const MatchingOptions& o,
                                                        std::vector<double>* residuals) {
  std::vector<std::optional<Eigen::Vector2d>> out(points.size());
  if (residuals) residuals->assign(points.size(), std::nan(""));
  if (points.empty()) return out;
  std::vector<cv::Point2f> from, to;
  for (const Eigen::Vector2d& p : points) from.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(Grey(frame1), Grey(frame2), from, to, status, error, cv::Size(o.lk_window_px, o.lk_window_px), 3);
  for (size_t i = 0; i < points.size(); ++i) {
    if (!status[i]) continue;
    out[i] = Eigen::Vector2d(to[i].x, to[i].y);
    if (residuals) (*residuals)[i] = error[i];  // OpenCV's default: L1 over the window / its pixels
  }
  return out;
}

std::vector<Match> MatchFrames(const core::Image& frame1, const core::Image& frame2, const MatchingOptions& options) {
  const cv::Mat a = Grey(frame1), b = Grey(frame2);
  return options.features == Detector::kHarris ? TrackHarris(a, b, options, CornerMask(frame1, options))
                                               : MatchDescriptors(a, b, options);
}

void UnguidedMatchingOptions::Visit(core::FieldVisitor& v) {
  v.Integer("max_features", max_features, 8, 100000);
  v.Real("contrast_threshold", contrast_threshold, 1e-4, 1.0);
  v.Real("ratio", ratio, 0.1, 1.0);
  v.Real("fundamental_threshold_px", fundamental_threshold_px, 0.05, 100.0);
  v.Boolean("densify", densify);
  v.Integer("min_seed_matches", min_seed_matches, 8, 100000);
}

std::vector<Match> UnguidedMatches(const core::Image& frame1, const core::Image& frame2, const core::CameraModel& camera,
                                   const UnguidedMatchingOptions& o, RejectCounts* rejects,
                                   std::vector<Eigen::Vector2d>* keypoints1, Eigen::Matrix3d* essential) {
  if (essential) essential->setZero();
  RejectCounts local;
  RejectCounts& count = rejects ? *rejects : local;
  for (const char* key : {"ratio", "not_mutual", "fundamental"}) count[key] += 0;
  std::vector<Match> out;
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create(o.max_features, 3, o.contrast_threshold);
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  sift->detectAndCompute(Grey(frame1), cv::noArray(), ka, da);
  sift->detectAndCompute(Grey(frame2), cv::noArray(), kb, db);
  if (keypoints1) {
    keypoints1->clear();
    for (const cv::KeyPoint& k : ka) keypoints1->emplace_back(k.pt.x, k.pt.y);
  }
  if (da.rows < 2 || db.rows < 2) return out;
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> forward, backward;
  matcher.knnMatch(da, db, forward, 2);
  matcher.knnMatch(db, da, backward, 2);
  std::vector<Match> candidates;
  std::vector<cv::Point2f> u1, u2;  // undistorted pixels, for the fundamental matrix
  const auto ideal = [&](const cv::Point2f& p) -> std::optional<cv::Point2f> {
    const auto x = camera.Undistort(camera.PixelToNormalized({p.x, p.y}));
    if (!x) return std::nullopt;
    const Eigen::Vector2d q = camera.NormalizedToPixel(*x);
    return cv::Point2f(static_cast<float>(q.x()), static_cast<float>(q.y()));
  };
  for (const auto& m : forward) {
    if (m.size() < 2 || !(m[0].distance < o.ratio * m[1].distance)) {
      ++count["ratio"];
      continue;
    }
    const auto& b = backward[static_cast<size_t>(m[0].trainIdx)];
    if (b.empty() || b[0].trainIdx != m[0].queryIdx) {
      ++count["not_mutual"];
      continue;
    }
    const cv::Point2f p = ka[static_cast<size_t>(m[0].queryIdx)].pt, q = kb[static_cast<size_t>(m[0].trainIdx)].pt;
    const auto ip = ideal(p), iq = ideal(q);
    if (!ip || !iq) {
      ++count["fundamental"];
      continue;
    }
    candidates.push_back({{p.x, p.y}, {q.x, q.y}});
    u1.push_back(*ip), u2.push_back(*iq);
  }
  if (candidates.size() < 8) {
    count["fundamental"] += static_cast<int>(candidates.size());
    return out;
  }
  std::vector<unsigned char> inliers;
  const cv::Mat f = cv::findFundamentalMat(u1, u2, cv::USAC_MAGSAC, o.fundamental_threshold_px, 0.999, 10000, inliers);
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (!f.empty() && i < inliers.size() && inliers[i])
      out.push_back(candidates[i]);
    else
      ++count["fundamental"];
  }
  if (essential && f.rows == 3 && f.cols == 3) {
    Eigen::Matrix3d fundamental, k;  // k: NormalizedToPixel as a matrix
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) fundamental(r, c) = f.at<double>(r, c);
    }
    k << camera.fx, camera.skew, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
    *essential = k.transpose() * fundamental * k;
  }
  return out;
}

std::vector<char> DominantFlowInliers(const std::vector<Match>& matches, double k, double min_px) {
  std::vector<double> fx, fy;
  for (const Match& m : matches) fx.push_back(m.p2.x() - m.p1.x()), fy.push_back(m.p2.y() - m.p1.y());
  const Eigen::Vector2d dominant(Median(fx), Median(fy));
  std::vector<double> deviation;
  for (const Match& m : matches) deviation.push_back((m.p2 - m.p1 - dominant).norm());
  const double limit = std::max(min_px, k * Median(deviation));
  std::vector<char> keep(matches.size());
  for (size_t i = 0; i < matches.size(); ++i) keep[i] = deviation[i] <= limit;
  return keep;
}

}  // namespace grove::algos
