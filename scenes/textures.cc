#include "scenes/textures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.h"

namespace grove::scenes {
namespace {

constexpr int kTileWidth = 128;
constexpr int kTileHeight = 64;

// Periodic value noise on a `cells`×`cells` lattice, smooth-step interpolated, in [0, 1).
class TiledNoise {
 public:
  TiledNoise(core::Rng& rng, int cells) : cells_(cells), values_(cells * cells) {
    for (double& v : values_) v = rng.Uniform();
  }
  double At(double u, double v) const {  // u, v in [0, 1)
    const double x = u * cells_, y = v * cells_;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = Smooth(x - x0), fy = Smooth(y - y0);
    const double a = Value(x0, y0), b = Value(x0 + 1, y0), c = Value(x0, y0 + 1), d = Value(x0 + 1, y0 + 1);
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
  }

 private:
  static double Smooth(double t) { return t * t * (3.0 - 2.0 * t); }
  double Value(int x, int y) const {
    x = ((x % cells_) + cells_) % cells_;
    y = ((y % cells_) + cells_) % cells_;
    return values_[y * cells_ + x];
  }
  int cells_;
  std::vector<double> values_;
};

std::uint8_t ToByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
}

// Half-width of the blade at s ∈ [0, 1] along its length, as a fraction of the tile height.
double HalfWidth(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  // Rounded base, pointed tip: widest about a third of the way along.
  return 0.46 * std::pow(std::sin(std::numbers::pi * std::pow(s, 0.8)), 0.9);
}

}  // namespace

LeafAtlas MakeLeafAtlas(std::uint64_t seed) {
  core::Rng rng = core::Rng::Stream(seed, "scenes.leaf_texture");
  LeafAtlas atlas;
  atlas.rgba = core::Image::Make(kTileWidth, kTileHeight * kLeafVariants, 4);
  const TiledNoise noise(rng, 16);
  const double shades[kLeafVariants][3] = {{0.16, 0.36, 0.10}, {0.20, 0.42, 0.12}, {0.13, 0.30, 0.09}, {0.24, 0.44, 0.16}};
  long inside = 0;
  for (int variant = 0; variant < kLeafVariants; ++variant) {
    const double* base = shades[variant];
    for (int y = 0; y < kTileHeight; ++y) {
      for (int x = 0; x < kTileWidth; ++x) {
        const double s = (x + 0.5) / kTileWidth;         // along the blade
        const double t = (y + 0.5) / kTileHeight - 0.5;  // across it, −0.5…0.5
        const double half = HalfWidth(s);
        const bool in_blade = std::abs(t) < half;
        double shade = 0.85 + 0.3 * noise.At(s, (variant * kTileHeight + y) / double(kTileHeight * kLeafVariants));
        if (in_blade) {
          const double across = std::abs(t) / std::max(half, 1e-6);  // 0 at the midrib, 1 at the edge
          if (std::abs(t) < 0.025) shade *= 1.45;                    // midrib
          // Veins leave the midrib towards the tip at about 40°, every 0.11 of the length.
          const double vein_phase = std::fmod(s - 0.9 * std::abs(t) + 1.0, 0.11) / 0.11;
          if (s > 0.08 && s < 0.92 && (vein_phase < 0.09 || vein_phase > 0.96)) shade *= 1.22;
          shade *= 1.0 - 0.25 * across * across * across;  // darker rim
          ++inside;
        }
        std::uint8_t* p = atlas.rgba.Pixel8(x, variant * kTileHeight + y);
        p[0] = ToByte(base[0] * shade);
        p[1] = ToByte(base[1] * shade);
        p[2] = ToByte(base[2] * shade);
        p[3] = in_blade ? 255 : 0;
      }
    }
  }
  atlas.blade_fraction = static_cast<double>(inside) / (kTileWidth * kTileHeight * kLeafVariants);
  return atlas;
}

core::Image MakeGroundTexture(std::uint64_t seed) {
  core::Rng rng = core::Rng::Stream(seed, "scenes.ground_texture");
  constexpr int kSize = 256;
  core::Image image = core::Image::Make(kSize, kSize, 3);
  const TiledNoise coarse(rng, 8), fine(rng, 64), grass(rng, 32);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double u = (x + 0.5) / kSize, v = (y + 0.5) / kSize;
      const double soil = 0.75 + 0.35 * coarse.At(u, v) + 0.2 * fine.At(u, v);
      double r = 0.42 * soil, g = 0.33 * soil, b = 0.22 * soil;
      const double g_amount = std::clamp((grass.At(u, v) - 0.62) * 4.0, 0.0, 1.0);
      r = r * (1 - g_amount) + 0.22 * g_amount;
      g = g * (1 - g_amount) + 0.40 * g_amount;
      b = b * (1 - g_amount) + 0.12 * g_amount;
      std::uint8_t* p = image.Pixel8(x, y);
      p[0] = ToByte(r);
      p[1] = ToByte(g);
      p[2] = ToByte(b);
    }
  }
  return image;
}

}  // namespace grove::scenes
