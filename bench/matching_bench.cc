// The reconstruction front ends on one stop-and-shoot pair at 640×480 (the harvest arm's: the
// dissertation's camera 0.38 m from a canopy, 9 cm to the side): pairs/s of guided matching (the
// reported motion's epipolar curves), of unguided matching (SIFT, ratio + mutual, MAGSAC++, then
// densified) and of OpenCV's own pipelines (ORB or SIFT + BFMatcher cross-check +
// findFundamentalMat RANSAC) on the same frames, each with the ratio to the guided one measured in
// the same run and the matches it keeps.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <numbers>

#include "algos/features/guided_matching.h"
#include "algos/features/matching.h"
#include "scenes/grove.h"
#include "sensors/camera.h"

namespace grove::algos {
namespace {

using Clock = std::chrono::steady_clock;

struct Pair {
  core::CameraModel camera;
  core::Rigid3d world_from_1, world_from_2;
  core::Image a, b;
};

const Pair& Frames() {
  static const Pair pair = [] {
    scenes::GroveOptions g;
    g.rows = 1, g.trees_per_row = 1;
    g.canopy.height_m = {2.4, 2.4}, g.canopy.radius_m = {1.35, 1.35};
    const scenes::Grove grove = scenes::BuildGrove(g, 3);
    sensors::CameraOptions c;
    c.preset = sensors::CameraPreset::kTable8_1;
    c.ApplyPreset();
    c.image_noise_sigma = 2.0;
    sensors::CameraRenderer renderer(grove, c);
    Pair p;
    p.camera = renderer.model();
    const double pi = std::numbers::pi;  // looking north at the crown's south face from 0.38 m
    p.world_from_1 = core::WorldFromCameraLooking(Eigen::Vector3d(0.0, -1.73, 1.6), 0.0, 0.0, pi / 2);
    p.world_from_2 = core::WorldFromCameraLooking(Eigen::Vector3d(0.09, -1.73, 1.6), 0.0, 0.0, pi / 2);
    p.a = renderer.Render(p.world_from_1, 1, 0).rgb;
    p.b = renderer.Render(p.world_from_2, 1, 1).rgb;
    return p;
  }();
  return pair;
}

cv::Mat Grey(const core::Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data())), grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

// OpenCV's textbook pipeline: detector + descriptor, brute force with cross-check, RANSAC F.
size_t OpenCvPipeline(const cv::Ptr<cv::Feature2D>& detector, int norm, const Pair& p) {
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  detector->detectAndCompute(Grey(p.a), cv::noArray(), ka, da);
  detector->detectAndCompute(Grey(p.b), cv::noArray(), kb, db);
  std::vector<cv::DMatch> matches;
  cv::BFMatcher(norm, /*crossCheck=*/true).match(da, db, matches);
  std::vector<cv::Point2f> x1, x2;
  for (const cv::DMatch& m : matches) x1.push_back(ka[m.queryIdx].pt), x2.push_back(kb[m.trainIdx].pt);
  if (x1.size() < 8) return 0;
  std::vector<unsigned char> inliers;
  cv::findFundamentalMat(x1, x2, cv::FM_RANSAC, 1.0, 0.999, inliers);
  return static_cast<size_t>(cv::countNonZero(inliers));
}

// Each front end's time for one pair, in the same loop so that the ratios share the machine's state.
void BM_FrontEnds(benchmark::State& state) {
  const Pair& p = Frames();
  cv::setNumThreads(1);
  GuidedMatchingOptions guided;
  UnguidedMatchingOptions unguided;
  MatchingOptions sky;
  sky.mask_sky = true;
  const cv::Ptr<cv::Feature2D> orb = cv::ORB::create(4000), sift = cv::SIFT::create(4000);
  double guided_s = 0, unguided_s = 0, orb_s = 0, sift_s = 0;
  size_t guided_n = 0, unguided_n = 0, orb_n = 0, sift_n = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    const auto corners = GuidedCorners(p.a, guided, sky);
    guided_n = GuidedMatches(p.a, p.b, p.camera, p.world_from_1, p.world_from_2, {}, corners, guided).size();
    auto t1 = Clock::now();
    guided_s += std::chrono::duration<double>(t1 - t0).count();
    t0 = Clock::now();
    unguided_n = UnguidedMatches(p.a, p.b, p.camera, unguided).size();  // before densifying
    t1 = Clock::now();
    unguided_s += std::chrono::duration<double>(t1 - t0).count();
    t0 = Clock::now();
    orb_n = OpenCvPipeline(orb, cv::NORM_HAMMING, p);
    t1 = Clock::now();
    orb_s += std::chrono::duration<double>(t1 - t0).count();
    t0 = Clock::now();
    sift_n = OpenCvPipeline(sift, cv::NORM_L2, p);
    t1 = Clock::now();
    sift_s += std::chrono::duration<double>(t1 - t0).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["guided_pairs_per_s"] = n / guided_s;
  state.counters["unguided_pairs_per_s"] = n / unguided_s;
  state.counters["opencv_orb_pairs_per_s"] = n / orb_s;
  state.counters["opencv_sift_pairs_per_s"] = n / sift_s;
  state.counters["unguided_vs_guided"] = guided_s / unguided_s;  // > 1: faster than guided
  state.counters["opencv_orb_vs_guided"] = guided_s / orb_s;
  state.counters["opencv_sift_vs_guided"] = guided_s / sift_s;
  state.counters["guided_matches"] = static_cast<double>(guided_n);
  state.counters["unguided_matches"] = static_cast<double>(unguided_n);
  state.counters["opencv_orb_matches"] = static_cast<double>(orb_n);
  state.counters["opencv_sift_matches"] = static_cast<double>(sift_n);
}
BENCHMARK(BM_FrontEnds)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace grove::algos

BENCHMARK_MAIN();
