#include "eval/image_similarity.h"

#include <cmath>

#include "core/error.h"

namespace grove::eval {
namespace {

constexpr int kWindow = 7;

std::vector<double> Luma(const core::Image& image) {
  std::vector<double> y(static_cast<size_t>(image.width) * image.height);
  for (size_t i = 0; i < y.size(); ++i) {
    const std::uint8_t* p = &image.data[i * image.channels];
    y[i] = image.channels >= 3 ? 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] : p[0];
  }
  return y;
}

void CheckSizes(const core::Image& a, const core::Image& b, const std::vector<std::uint8_t>& mask) {
  if (a.width != b.width || a.height != b.height || mask.size() != static_cast<size_t>(a.width) * a.height) {
    throw core::RuntimeError("image similarity: the images and the mask must have one size");
  }
}

}  // namespace

std::optional<double> PsnrDb(const core::Image& a, const core::Image& b, const std::vector<std::uint8_t>& mask) {
  CheckSizes(a, b, mask);
  const std::vector<double> ya = Luma(a), yb = Luma(b);
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < ya.size(); ++i) {
    if (!mask[i]) continue;
    sum += (ya[i] - yb[i]) * (ya[i] - yb[i]);
    ++n;
  }
  if (n == 0) return std::nullopt;
  const double mse = sum / static_cast<double>(n);
  return mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;  // identical: capped at 99 dB
}

std::optional<double> Ssim(const core::Image& a, const core::Image& b, const std::vector<std::uint8_t>& mask) {
  CheckSizes(a, b, mask);
  const int w = a.width, h = a.height;
  const std::vector<double> ya = Luma(a), yb = Luma(b);
  // Integral images of x, y, x², y², xy and the mask, one row and column of zeros first.
  const size_t stride = static_cast<size_t>(w) + 1;
  std::vector<double> sa(stride * (h + 1)), sb(sa.size()), saa(sa.size()), sbb(sa.size()), sab(sa.size()), sm(sa.size());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u, o = (v + 1) * stride + u + 1;
      const double x = ya[i], y = yb[i];
      const auto acc = [&](std::vector<double>& s, double value) { s[o] = value + s[o - 1] + s[o - stride] - s[o - stride - 1]; };
      acc(sa, x), acc(sb, y), acc(saa, x * x), acc(sbb, y * y), acc(sab, x * y), acc(sm, mask[i] ? 1.0 : 0.0);
    }
  }
  const auto box = [&](const std::vector<double>& s, int u, int v) {
    return s[(v + kWindow) * stride + u + kWindow] - s[v * stride + u + kWindow] - s[(v + kWindow) * stride + u] +
           s[v * stride + u];
  };
  const double c1 = std::pow(0.01 * 255.0, 2), c2 = std::pow(0.03 * 255.0, 2), n = kWindow * kWindow;
  double total = 0.0;
  size_t windows = 0;
  for (int v = 0; v + kWindow <= h; ++v) {
    for (int u = 0; u + kWindow <= w; ++u) {
      if (box(sm, u, v) < n) continue;
      const double ma = box(sa, u, v) / n, mb = box(sb, u, v) / n;
      const double va = box(saa, u, v) / n - ma * ma, vb = box(sbb, u, v) / n - mb * mb;
      const double cov = box(sab, u, v) / n - ma * mb;
      total += (2 * ma * mb + c1) * (2 * cov + c2) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  if (windows == 0) return std::nullopt;
  return total / static_cast<double>(windows);
}

}  // namespace grove::eval
