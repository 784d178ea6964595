// Procedural textures: a leaf atlas (alpha-tested shapes with midrib and veins) and soil.
#pragma once

#include <cstdint>

#include "core/png.h"

namespace grove::scenes {

inline constexpr int kLeafVariants = 4;  // stacked vertically in the atlas

struct LeafAtlas {
  core::Image rgba;             // kLeafVariants tiles, each twice as wide as high
  double blade_fraction = 0.0;  // share of a tile's area inside the leaf's outline
};

// Each variant has its own shade; the leaf's length runs along the tile's u axis.
LeafAtlas MakeLeafAtlas(std::uint64_t seed);

// Tileable soil with sparse grass, RGB.
core::Image MakeGroundTexture(std::uint64_t seed);

}  // namespace grove::scenes
