// Image enhancement before feature detection (dissertation ch. 5): histogram equalisation, the
// HSV value channel, sharpening and the embossing filter, each turning an RGB8 frame into the grey
// image a detector runs on; and the measure the dissertation judged them by — how many corners
// they yield and how evenly those spread (backlit scenes starve the shadowed side).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/png.h"

namespace grove::algos {

inline constexpr std::array<std::string_view, 5> kEnhancements = {"none", "equalize", "hsv_value", "sharpen", "emboss"};

// Grey 8-bit: none (luma), equalize (histogram-equalised luma), hsv_value (V of HSV),
// sharpen (unsharp mask), emboss (the 3 × 3 emboss kernel: the grey plus its relief). Throws for
// another name.
core::Image Enhance(const core::Image& rgb, std::string_view method);

// The share of a cells × cells grid over the frame holding at least one of `points`.
double GridCoverage(const std::vector<Eigen::Vector2d>& points, int width, int height, int cells = 4);

}  // namespace grove::algos
