// The camera's CPU side, apart from OpenGL: the undistorted pinhole a frame is rendered through,
// where each delivered (distorted) pixel's ray falls in it, and the delivery itself — the lens
// remap, then exposure and grey-level noise. Unit-tested without a GL context.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/camera_model.h"
#include "sensors/camera.h"

namespace grove::sensors {

// The render target's pinhole: large enough that every delivered pixel's ray falls inside it.
struct RenderTarget {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0, skew = 0;
  // The OpenCV camera frame → clip space on this target, row 0 the image's top (readback needs no
  // flip), depth over [near_m, far_m].
  Eigen::Matrix4d ClipFromCamera(double near_m, double far_m) const;
};

class LensStage {
 public:
  // The target for `options.intrinsics` (without distortion: the delivered image itself; with it:
  // the undistorted rays at options.oversample, within `max_target_px` a side); `threads` remap
  // and add noise.
  LensStage(const CameraOptions& options, int max_target_px, int threads);

  const RenderTarget& target() const { return target_; }

  // The delivered frame from a target rendered through target(): colour `rgba` (4 a pixel, the
  // readback or the mean over a blurred exposure) bilinear through each pixel's taps, the truth
  // (2 a pixel: its id, then its depth's float bits) from the sample nearest its ray (never
  // blended); then the exposure gain (auto exposure:
  // towards target_mean_level) and grey-level noise, one random stream per row of frame
  // `frame_index`. T is std::uint8_t or float. `frame` has the delivered size.
  template <typename T>
  void Deliver(const T* rgba, const std::uint32_t* truth, std::uint64_t seed, std::uint64_t frame_index,
               CameraFrame& frame) const;

 private:
  // Where a delivered pixel's truth and colour come from in the target: depth and id at
  // `nearest`; colour bilinear in the 2 × 2 block at `corner`.
  struct Tap {
    std::uint32_t nearest, corner;
    float fx, fy;  // weights of the block's right column and lower row
  };
  CameraOptions options_;
  RenderTarget target_;
  std::vector<Tap> taps_;            // per delivered pixel, rows top to bottom
  std::vector<float> normal_table_;  // N(0, 1) quantiles at (k + ½) / 65536, for image noise
  int threads_ = 1;
};

// The standard normal's quantiles at (k + ½) / n: drawing an index uniformly gives a normal
// variate to within the table's resolution (σ 0.99998 and tails to 4.3σ for n = 65536), at a
// fraction of the cost of Box–Muller for the millions of values a frame's noise needs.
std::vector<float> NormalQuantiles(int n);

}  // namespace grove::sensors
