#include "algos/recon/opencv_baselines.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace grove::algos {
namespace {

cv::Mat Points(const std::vector<Eigen::Vector2d>& x) {
  cv::Mat m(static_cast<int>(x.size()), 2, CV_64F);
  for (size_t i = 0; i < x.size(); ++i) {
    m.at<double>(static_cast<int>(i), 0) = x[i].x();
    m.at<double>(static_cast<int>(i), 1) = x[i].y();
  }
  return m;
}

// The 3×4 projection camera_from_world for normalized coordinates.
cv::Mat Projection(const core::Rigid3d& world_from_camera) {
  const core::Rigid3d camera_from_world = world_from_camera.Inverse();
  const Eigen::Matrix3d r = camera_from_world.rotation.toRotationMatrix();
  cv::Mat p(3, 4, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.at<double>(i, j) = r(i, j);
    p.at<double>(i, 3) = camera_from_world.translation[i];
  }
  return p;
}

}  // namespace

FivePointResult FivePointOpenCv(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2, double threshold,
                                std::optional<double> baseline_m, int seed) {
  FivePointResult out;
  if (x1.size() < 5 || x1.size() != x2.size()) return out;
  cv::theRNG().state = static_cast<std::uint64_t>(seed);
  const cv::Mat p1 = Points(x1), p2 = Points(x2);
  const cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat mask;
  const cv::Mat e = cv::findEssentialMat(p1, p2, k, cv::RANSAC, 0.999, threshold, mask);
  if (e.rows != 3 || e.cols != 3) return out;  // several solutions stacked or none: no unique answer
  cv::Mat r, t, points4;
  const int good = cv::recoverPose(e, p1, p2, k, r, t, 1e6, mask, points4);
  if (good < 5) return out;
  const double scale = baseline_m.value_or(1.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.rotation(i, j) = r.at<double>(i, j);
    out.translation[i] = scale * t.at<double>(i);
  }
  out.inlier_mask.resize(x1.size());
  out.points_in_camera1.assign(x1.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < x1.size(); ++i) {
    out.inlier_mask[i] = mask.at<unsigned char>(static_cast<int>(i)) != 0;
    const double w = points4.at<double>(3, static_cast<int>(i));
    if (out.inlier_mask[i] && std::abs(w) > 1e-12) {
      out.points_in_camera1[i] =
          scale *
          Eigen::Vector3d(points4.at<double>(0, static_cast<int>(i)), points4.at<double>(1, static_cast<int>(i)),
                          points4.at<double>(2, static_cast<int>(i))) /
          w;
    }
  }
  out.ok = true;
  return out;
}

std::vector<std::optional<Eigen::Vector3d>> TriangulateDlt(const core::Rigid3d& world_from_camera1,
                                                           const std::vector<Eigen::Vector2d>& xn1,
                                                           const core::Rigid3d& world_from_camera2,
                                                           const std::vector<Eigen::Vector2d>& xn2) {
  std::vector<std::optional<Eigen::Vector3d>> out(xn1.size());
  if (xn1.empty() || xn1.size() != xn2.size()) return out;
  cv::Mat a(2, static_cast<int>(xn1.size()), CV_64F), b(2, static_cast<int>(xn2.size()), CV_64F);
  for (size_t i = 0; i < xn1.size(); ++i) {
    a.at<double>(0, static_cast<int>(i)) = xn1[i].x();
    a.at<double>(1, static_cast<int>(i)) = xn1[i].y();
    b.at<double>(0, static_cast<int>(i)) = xn2[i].x();
    b.at<double>(1, static_cast<int>(i)) = xn2[i].y();
  }
  cv::Mat points4;
  cv::triangulatePoints(Projection(world_from_camera1), Projection(world_from_camera2), a, b, points4);
  for (size_t i = 0; i < xn1.size(); ++i) {
    const double w = points4.at<double>(3, static_cast<int>(i));
    if (std::abs(w) > 1e-12) {
      out[i] = Eigen::Vector3d(points4.at<double>(0, static_cast<int>(i)), points4.at<double>(1, static_cast<int>(i)),
                               points4.at<double>(2, static_cast<int>(i))) /
               w;
    }
  }
  return out;
}

}  // namespace grove::algos
