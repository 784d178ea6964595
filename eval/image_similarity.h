// Image similarity of two registered images of one size (RGB8 or RGBA8, compared on luma):
// PSNR and SSIM (Wang et al. 2004, 7 × 7 box windows, K1 = 0.01, K2 = 0.03), both over the
// pixels where `mask` (width·height, non-zero = compared) holds; SSIM over the windows the mask
// covers whole. nullopt when nothing is compared.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/png.h"

namespace grove::eval {

std::optional<double> PsnrDb(const core::Image& a, const core::Image& b, const std::vector<std::uint8_t>& mask);
std::optional<double> Ssim(const core::Image& a, const core::Image& b, const std::vector<std::uint8_t>& mask);

}  // namespace grove::eval
