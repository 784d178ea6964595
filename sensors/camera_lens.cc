#include "sensors/camera_lens.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"

namespace grove::sensors {

std::vector<float> NormalQuantiles(int n) {
  std::vector<float> table(n);
  for (int k = 0; k < n; ++k) {
    const double p = (k + 0.5) / n;
    double z = 0.0;  // Newton on Φ(z) = p
    for (int iter = 0; iter < 60; ++iter) {
      const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
      const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
      const double step = (cdf - p) / pdf;
      z -= std::clamp(step, -1.0, 1.0);
      if (std::abs(step) < 1e-13) break;
    }
    table[k] = static_cast<float>(z);
  }
  return table;
}

Eigen::Matrix4d RenderTarget::ClipFromCamera(double n, double f) const {
  const int w = width, h = height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * fx / w;
  p(0, 1) = 2.0 * skew / w;
  p(0, 2) = (2.0 * cx + 1.0) / w - 1.0;
  p(1, 1) = 2.0 * fy / h;
  p(1, 2) = (2.0 * cy + 1.0) / h - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

LensStage::LensStage(const CameraOptions& options, int max_target_px, int threads)
    : options_(options), normal_table_(NormalQuantiles(1 << 16)), threads_(threads) {
  const core::CameraModel& m = options.intrinsics;
  const size_t pixels = static_cast<size_t>(m.width) * m.height;
  std::vector<Eigen::Vector2f> at(pixels);  // where each delivered pixel's ray falls in the target
  if (!m.HasDistortion()) {
    target_.width = std::max(m.width, 2);  // at least 2 × 2, for the bilinear taps
    target_.height = std::max(m.height, 2);
    target_.fx = m.fx, target_.fy = m.fy, target_.cx = m.cx, target_.cy = m.cy, target_.skew = m.skew;
    for (size_t i = 0; i < pixels; ++i) at[i] = Eigen::Vector2f(i % m.width, i / m.width);
  } else {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    std::vector<Eigen::Vector2d> undistorted(pixels);
    for (int v = 0; v < m.height; ++v) {
      for (int u = 0; u < m.width; ++u) {
        const std::optional<Eigen::Vector2d> x = m.Undistort(m.PixelToNormalized(Eigen::Vector2d(u, v)));
        if (!x)
          throw core::RuntimeError("camera: the lens model cannot be inverted at pixel (" + std::to_string(u) + ", " +
                                   std::to_string(v) + ")");
        undistorted[static_cast<size_t>(v) * m.width + u] = *x;
        x0 = std::min(x0, x->x()), x1 = std::max(x1, x->x());
        y0 = std::min(y0, x->y()), y1 = std::max(y1, x->y());
      }
    }
    double scale = options.oversample;
    const int max_size = std::min(max_target_px, 8192);
    const double need = std::max((x1 - x0) * m.fx, (y1 - y0) * m.fy) + 8.0;
    scale = std::min(scale, (max_size - 8.0) / need);  // the target must fit the GL size limit
    target_.fx = scale * m.fx;
    target_.fy = scale * m.fy;
    target_.skew = 0.0;
    target_.cx = -x0 * target_.fx + 2.0;
    target_.cy = -y0 * target_.fy + 2.0;
    target_.width = static_cast<int>(std::ceil((x1 - x0) * target_.fx)) + 5;
    target_.height = static_cast<int>(std::ceil((y1 - y0) * target_.fy)) + 5;
    for (size_t i = 0; i < pixels; ++i) {
      at[i] = Eigen::Vector2f(static_cast<float>(target_.fx * undistorted[i].x() + target_.cx),
                              static_cast<float>(target_.fy * undistorted[i].y() + target_.cy));
    }
  }
  taps_.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const float x = at[i].x(), y = at[i].y();
    const int nx = std::clamp(static_cast<int>(std::lround(x)), 0, target_.width - 1);
    const int ny = std::clamp(static_cast<int>(std::lround(y)), 0, target_.height - 1);
    const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, target_.width - 2);
    const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, target_.height - 2);
    taps_[i] = Tap{static_cast<std::uint32_t>(ny * target_.width + nx), static_cast<std::uint32_t>(y0 * target_.width + x0),
                   std::clamp(x - x0, 0.0f, 1.0f), std::clamp(y - y0, 0.0f, 1.0f)};
  }
}

template <typename T>
void LensStage::Deliver(const T* rgba, const std::uint32_t* truth, std::uint64_t seed, std::uint64_t frame_index,
                        CameraFrame& frame) const {
  const int w = options_.intrinsics.width, h = options_.intrinsics.height;
  const size_t down = 4 * static_cast<size_t>(target_.width);
  const auto clean = [&](const Tap& t, int c) {
    const size_t a = 4 * static_cast<size_t>(t.corner) + c, b = a + down;
    return (static_cast<float>(rgba[a]) * (1 - t.fx) + static_cast<float>(rgba[a + 4]) * t.fx) * (1 - t.fy) +
           (static_cast<float>(rgba[b]) * (1 - t.fx) + static_cast<float>(rgba[b + 4]) * t.fx) * t.fy;
  };
  double gain = options_.exposure_gain;
  if (options_.auto_exposure) {  // row sums, added in row order: the same mean for any thread count
    std::vector<double> row_sum(h, 0.0);
    core::ParallelFor(static_cast<size_t>(h), 16, threads_, [&](size_t row_begin, size_t row_end) {
      for (size_t v = row_begin; v < row_end; ++v) {
        for (size_t i = v * w; i < (v + 1) * w; ++i) {
          for (int c = 0; c < 3; ++c) row_sum[v] += clean(taps_[i], c);
        }
      }
    });
    double mean = 0.0;
    for (double s : row_sum) mean += s;
    mean /= 3.0 * w * h;
    gain *= std::clamp(options_.target_mean_level / std::max(mean, 1.0), 0.25, 4.0);
  }
  // One random stream per image row, so any thread count gives the same bytes.
  const double sigma = options_.image_noise_sigma;
  const std::uint64_t key = core::Rng::StreamKey(seed, "sensors.camera");
  const float* normals = normal_table_.data();
  core::ParallelFor(static_cast<size_t>(h), 16, threads_, [&](size_t row_begin, size_t row_end) {
    // Locals, not the captures: a byte store may alias anything the compiler cannot see is local.
    const Tap* taps = taps_.data();
    std::uint8_t* rgb = frame.rgb.data.data();
    float* depth_m = frame.depth_m.data();
    std::uint32_t* ids = frame.ids.data();
    const double g = gain, s = sigma;
    for (size_t v = row_begin; v < row_end; ++v) {
      core::Rng rng = core::Rng::Stream(key, frame_index * static_cast<std::uint64_t>(h) + v);
      for (size_t i = v * w; i < (v + 1) * w; ++i) {
        const Tap t = taps[i];
        ids[i] = truth[2 * static_cast<size_t>(t.nearest)];
        depth_m[i] = std::bit_cast<float>(truth[2 * static_cast<size_t>(t.nearest) + 1]);
        const std::uint64_t bits = s > 0.0 ? rng.NextU64() : 0;
        std::uint8_t out[3];
        for (int c = 0; c < 3; ++c) {
          const double z = s > 0.0 ? normals[(bits >> (16 * c)) & 0xffff] : 0.0;
          // Rounded half away from zero as std::lround, without its library call.
          const double level = std::clamp(g * clean(t, c) + s * z, 0.0, 255.0);
          out[c] = static_cast<std::uint8_t>(level + 0.5);
        }
        rgb[3 * i] = out[0], rgb[3 * i + 1] = out[1], rgb[3 * i + 2] = out[2];
      }
    }
  });
}

template void LensStage::Deliver<std::uint8_t>(const std::uint8_t*, const std::uint32_t*, std::uint64_t, std::uint64_t,
                                               CameraFrame&) const;
template void LensStage::Deliver<float>(const float*, const std::uint32_t*, std::uint64_t, std::uint64_t, CameraFrame&) const;

}  // namespace grove::sensors
