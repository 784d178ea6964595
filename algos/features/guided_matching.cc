#include "algos/features/guided_matching.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/pose.h"
#include "algos/features/opencv_image.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/statistics.h"

namespace grove::algos {
namespace {

// One candidate position of the search and its correlation.
struct Peak {
  double ncc = -2.0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  double depth_m = 0.0;
};

// Normalized cross-correlation of a zero-mean, unit-norm template with frame 2's window centred on
// integer pixel (u, v), the window's mean and energy from the integral images.
class Correlator {
 public:
  Correlator(const cv::Mat& grey2, int patch) : r_(patch / 2), n_(patch * patch) {
    grey2.convertTo(image_, CV_32F);
    cv::integral(grey2, sum_, squares_, CV_64F, CV_64F);
  }
  const cv::Mat& image() const { return image_; }  // frame 2 as float
  bool Inside(int u, int v) const { return u - r_ >= 0 && v - r_ >= 0 && u + r_ < image_.cols && v + r_ < image_.rows; }
  double At(const std::vector<float>& t, int u, int v) const {
    const int x0 = u - r_, y0 = v - r_, x1 = u + r_ + 1, y1 = v + r_ + 1;
    const double s = sum_.at<double>(y1, x1) - sum_.at<double>(y0, x1) - sum_.at<double>(y1, x0) + sum_.at<double>(y0, x0);
    const double q =
        squares_.at<double>(y1, x1) - squares_.at<double>(y0, x1) - squares_.at<double>(y1, x0) + squares_.at<double>(y0, x0);
    const double energy = q - s * s / n_;
    if (energy < 1e-6 * n_) return -1.0;  // a flat window correlates with nothing
    double dot = 0.0;
    const int side = 2 * r_ + 1;
    for (int j = 0; j < side; ++j) {
      const float* row = image_.ptr<float>(y0 + j) + x0;
      const float* tr = t.data() + j * side;
      for (int i = 0; i < side; ++i) dot += tr[i] * row[i];
    }
    return dot / std::sqrt(energy);
  }

 private:
  int r_, n_;
  cv::Mat image_, sum_, squares_;
};

}  // namespace

void GuidedMatchingOptions::Visit(core::FieldVisitor& v) {
  v.Integer("max_corners", max_corners, 1, 100000);
  v.Real("corner_quality", corner_quality, 1e-5, 1.0);
  v.Real("corner_min_distance_px", corner_min_distance_px, 1.0, 1000.0);
  v.Boolean("harris", harris);
  v.Real("near_m", near_m, 0.01, 100.0);
  v.Real("far_m", far_m, 0.02, 1000.0);
  v.Require(far_m > near_m, "far_m", "must exceed near_m");
  v.Integer("patch_px", patch_px, 3, 41);
  v.Require(patch_px % 2 == 1, "patch_px", "must be odd");
  v.Real("min_ncc", min_ncc, -1.0, 1.0);
  v.Real("uniqueness", uniqueness, 0.0, 2.0);
  v.Real("peak_separation_px", peak_separation_px, 0.5, 100.0);
  v.Integer("lk_window_px", lk_window_px, 5, 101);
  v.Real("max_refinement_px", max_refinement_px, 0.1, 100.0);
  v.Real("max_forward_backward_px", max_forward_backward_px, 0.01, 100.0);
  v.Real("max_quadrant_residual", max_quadrant_residual, 1.0, 1000.0);
  v.Real("match_sigma_px", match_sigma_px, 0.01, 100.0);
  v.Real("gate_sigmas", gate_sigmas, 0.5, 100.0);
  v.Real("max_band_px", max_band_px, 0.0, 200.0);
  v.Integer("threads", threads, 0, 256);
}

std::vector<Eigen::Vector2d> GuidedCorners(const core::Image& frame, const GuidedMatchingOptions& o, const MatchingOptions& sky) {
  MatchingOptions m = sky;
  m.max_features = o.max_corners;
  m.harris_quality = o.corner_quality;
  m.harris_min_distance_px = o.corner_min_distance_px;
  m.use_harris = o.harris;
  return DetectCorners(frame, m);
}

double EpipolarGatePx(const GuidedMatchingOptions& o, const core::PoseUncertainty& sigma, double fx, double depth_m) {
  const double position = fx * std::numbers::sqrt2 * sigma.position_m / std::max(depth_m, 1e-6);
  const double rotation = core::Radians(fx * std::numbers::sqrt2 * sigma.rotation_deg);
  return o.gate_sigmas * std::sqrt(o.match_sigma_px * o.match_sigma_px + position * position + rotation * rotation);
}

std::vector<core::PixelMatch> GuidedMatches(const core::Image& frame1, const core::Image& frame2, const core::CameraModel& camera,
                                            const core::Rigid3d& world_from_1, const core::Rigid3d& world_from_2,
                                            const core::PoseUncertainty& sigma, const std::vector<Eigen::Vector2d>& corners,
                                            const GuidedMatchingOptions& o, RejectCounts* rejects,
                                            std::vector<size_t>* corner_of_match) {
  RejectCounts local;
  RejectCounts& count = rejects ? *rejects : local;
  for (const char* key : {"outside_segment", "low_ncc", "ambiguous", "lost_by_lk", "refinement_jump", "forward_backward",
                          "depth_edge", "epipolar_gate"}) {
    count[key] += 0;
  }
  std::vector<core::PixelMatch> out;
  if (corner_of_match) corner_of_match->clear();
  if (corners.empty()) return out;
  const cv::Mat g1 = GreyMat(frame1, "GuidedMatches"), g2 = GreyMat(frame2, "GuidedMatches");
  if (g1.size() != g2.size()) throw core::RuntimeError("GuidedMatches: the frames differ in size");
  cv::Mat f1;
  g1.convertTo(f1, CV_32F);
  const Correlator correlate(g2, o.patch_px);
  const core::Rigid3d c2_from_c1 = world_from_2.Inverse() * world_from_1;
  const Eigen::Matrix3d rotation = c2_from_c1.rotation.toRotationMatrix();
  const Eigen::Vector3d& tr = c2_from_c1.translation;
  Eigen::Matrix3d skew;
  skew << 0, -tr.z(), tr.y(), tr.z(), 0, -tr.x(), -tr.y(), tr.x(), 0;
  const Eigen::Matrix3d essential = skew * rotation;  // x2ᵀ E x1 = 0
  const double band = std::min(o.max_band_px, EpipolarGatePx(o, sigma, camera.fx, o.near_m));
  const double band_step = band <= 3.0 ? 1.0 : 2.0;
  const int side = o.patch_px;
  const double inv_near = 1.0 / o.near_m, inv_far = 1.0 / o.far_m;

  // Each corner's search is independent: blocks of corners on `threads` threads, each corner's
  // outcome in its own slot, collected in corner order (the same bytes whatever the count).
  struct Outcome {
    const char* reject = nullptr;  // the cause, or null with `best` found
    Peak best;
  };
  std::vector<Outcome> outcomes(corners.size());
  core::ParallelFor(corners.size(), 64, core::ResolveThreads(o.threads), [&](size_t begin, size_t end) {
    std::vector<float> t(static_cast<size_t>(side * side));
    std::vector<Peak> samples;
    std::vector<Eigen::Vector2d> curve;
    std::vector<double> curve_depth;
    for (size_t c = begin; c < end; ++c)
      outcomes[c] = [&]() -> Outcome {
        const Eigen::Vector2d& p = corners[c];
        const auto ray = camera.BackProject(p);
        if (!ray || ray->z() <= 0) return {"outside_segment", {}};
        // The template: frame 1's patch at the corner, zero mean and unit norm.
        cv::Mat patch;
        cv::getRectSubPix(f1, cv::Size(side, side), cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y())), patch,
                          CV_32F);
        const double mean = cv::mean(patch)[0];
        double norm = 0.0;
        for (int j = 0; j < side; ++j) {
          for (int i = 0; i < side; ++i) {
            const double d = patch.at<float>(j, i) - mean;
            t[static_cast<size_t>(j * side + i)] = static_cast<float>(d);
            norm += d * d;
          }
        }
        if (norm < 1e-6) return {"low_ncc", {}};
        for (float& x : t) x = static_cast<float>(x / std::sqrt(norm));
        // The segment, sampled uniformly in inverse depth about a pixel apart.
        const auto sample_curve = [&](int steps) {
          curve.clear(), curve_depth.clear();
          for (int i = 0; i <= steps; ++i) {
            const double inverse = inv_far + (inv_near - inv_far) * i / steps;
            if (const auto q = camera.Project(c2_from_c1 * (*ray * (1.0 / inverse / ray->z())))) {
              curve.push_back(*q), curve_depth.push_back(1.0 / inverse);
            }
          }
        };
        sample_curve(32);
        double length = 0.0;
        for (size_t i = 1; i < curve.size(); ++i) length += (curve[i] - curve[i - 1]).norm();
        // (clamped as a double: a point grazing camera 2's plane projects arbitrarily far)
        sample_curve(std::isfinite(length) ? static_cast<int>(std::clamp(std::ceil(length), 2.0, 4000.0)) : 4000);
        samples.clear();
        for (size_t i = 0; i < curve.size(); ++i) {
          Eigen::Vector2d along = curve[std::min(i + 1, curve.size() - 1)] - curve[i > 0 ? i - 1 : 0];
          if (along.norm() < 1e-9) along = Eigen::Vector2d(1, 0);
          const Eigen::Vector2d across = Eigen::Vector2d(-along.y(), along.x()).normalized();
          for (double off = -std::floor(band / band_step) * band_step; off <= band + 1e-9; off += band_step) {
            const Eigen::Vector2d q = curve[i] + off * across;
            if (!(std::abs(q.x()) < 1e6 && std::abs(q.y()) < 1e6)) continue;
            const int u = static_cast<int>(std::lround(q.x())), v = static_cast<int>(std::lround(q.y()));
            if (!correlate.Inside(u, v)) continue;
            samples.push_back({correlate.At(t, u, v), Eigen::Vector2d(u, v), curve_depth[i]});
          }
        }
        if (samples.empty()) return {"outside_segment", {}};
        const Peak best =
            *std::max_element(samples.begin(), samples.end(), [](const Peak& a, const Peak& b) { return a.ncc < b.ncc; });
        double second = -2.0;
        for (const Peak& x : samples) {
          if ((x.at - best.at).norm() > o.peak_separation_px) second = std::max(second, x.ncc);
        }
        if (best.ncc < o.min_ncc) return {"low_ncc", {}};
        if (second > best.ncc - o.uniqueness) return {"ambiguous", {}};
        return {nullptr, best};
      }();
  });
  std::vector<cv::Point2f> from, guess;
  std::vector<double> guess_depth;
  std::vector<size_t> source;  // the corner of each search that found a peak
  for (size_t c = 0; c < corners.size(); ++c) {
    const Outcome& r = outcomes[c];
    if (r.reject) {
      ++count[r.reject];
      continue;
    }
    from.emplace_back(static_cast<float>(corners[c].x()), static_cast<float>(corners[c].y()));
    guess.emplace_back(static_cast<float>(r.best.at.x()), static_cast<float>(r.best.at.y()));
    guess_depth.push_back(r.best.depth_m);
    source.push_back(c);
  }
  if (from.empty()) return out;
  // Sub-pixel refinement from the peak, and the way back.
  const cv::Size window(o.lk_window_px, o.lk_window_px);
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 40, 0.001);
  std::vector<cv::Point2f> to = guess, back = from;
  std::vector<unsigned char> status, status_back;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(g1, g2, from, to, status, error, window, 1, stop, cv::OPTFLOW_USE_INITIAL_FLOW);
  cv::calcOpticalFlowPyrLK(g2, g1, to, back, status_back, error, window, 1, stop, cv::OPTFLOW_USE_INITIAL_FLOW);
  struct Candidate {
    Eigen::Vector2d p1, p2;
    double patch_rms = 0.0, worst_quadrant_rms = 0.0;
    size_t corner = 0;
  };
  std::vector<Candidate> refined;
  const int q = side / 2 + 1;  // quadrant side: the quadrants share the centre row and column
  for (size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector2d p1(from[i].x, from[i].y), p2(to[i].x, to[i].y), g(guess[i].x, guess[i].y), b(back[i].x, back[i].y);
    if (!status[i] || !status_back[i] || !p2.allFinite()) {
      ++count["lost_by_lk"];
      continue;
    }
    if ((p2 - g).norm() > o.max_refinement_px) {
      ++count["refinement_jump"];
      continue;
    }
    if ((b - p1).norm() > o.max_forward_backward_px) {
      ++count["forward_backward"];
      continue;
    }
    const auto x1 = camera.Undistort(camera.PixelToNormalized(p1)), x2 = camera.Undistort(camera.PixelToNormalized(p2));
    if (!x1 || !x2) {
      ++count["epipolar_gate"];
      continue;
    }
    const Eigen::Vector3d line = essential * x1->homogeneous();
    const double distance_px = camera.fx * std::abs(x2->homogeneous().dot(line)) / std::max(line.head<2>().norm(), 1e-12);
    if (distance_px > EpipolarGatePx(o, sigma, camera.fx, guess_depth[i])) {
      ++count["epipolar_gate"];
      continue;
    }
    // The residual of the two patches, gain and offset matched, over the patch and per quadrant.
    cv::Mat a, c;
    cv::getRectSubPix(f1, cv::Size(side, side), from[i], a, CV_32F);
    cv::getRectSubPix(correlate.image(), cv::Size(side, side), to[i], c, CV_32F);
    cv::Scalar ma, sa, mc, sc;
    cv::meanStdDev(a, ma, sa);
    cv::meanStdDev(c, mc, sc);
    const double gain = sc[0] > 1e-6 ? sa[0] / sc[0] : 1.0;
    cv::Mat r = a - ((c - mc[0]) * gain + ma[0]);
    Candidate k{p1, p2, std::sqrt(cv::mean(r.mul(r))[0]), 0.0, source[i]};
    for (int qy = 0; qy < 2; ++qy) {
      for (int qx = 0; qx < 2; ++qx) {
        const cv::Mat part = r(cv::Rect(qx * (side - q), qy * (side - q), q, q));
        k.worst_quadrant_rms = std::max(k.worst_quadrant_rms, std::sqrt(cv::mean(part.mul(part))[0]));
      }
    }
    refined.push_back(k);
  }
  std::vector<double> patch_rms;
  for (const Candidate& k : refined) patch_rms.push_back(k.patch_rms);
  const double typical = core::Median(patch_rms);
  for (const Candidate& k : refined) {
    if (k.worst_quadrant_rms > o.max_quadrant_residual * std::max(typical, 1e-3)) {
      ++count["depth_edge"];
      continue;
    }
    out.push_back({k.p1, k.p2});
    if (corner_of_match) corner_of_match->push_back(k.corner);
  }
  return out;
}

}  // namespace grove::algos
