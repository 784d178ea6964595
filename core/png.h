// PNG encoding and decoding (libpng) for frames, truth images and textures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace grove::core {

// 8- or 16-bit samples, 1 (grey), 3 (RGB) or 4 (RGBA) channels, rows top to bottom.
// 16-bit samples are given in host order and stored big-endian as PNG requires.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 8;
  std::vector<std::uint8_t> data;  // 8-bit: one byte a sample; 16-bit: uint16 host order

  static Image Make(int width, int height, int channels, int bit_depth = 8);
  std::uint8_t* Pixel8(int x, int y) { return &data[(static_cast<size_t>(y) * width + x) * channels]; }
  const std::uint8_t* Pixel8(int x, int y) const { return &data[(static_cast<size_t>(y) * width + x) * channels]; }
  std::uint16_t* Pixel16(int x, int y);
  const std::uint16_t* Pixel16(int x, int y) const;
};

// Throws RuntimeError on an invalid image.
std::vector<std::uint8_t> EncodePng(const Image& image);
// Throws InputError naming `file` and libpng's complaint on bytes that are not a whole PNG, or
// one larger than kMaxPngSide pixels a side.
inline constexpr int kMaxPngSide = 32768;
Image DecodePng(std::string_view bytes, const std::string& file = "");
// DecodePng of a file's bytes.
Image ReadPng(const std::filesystem::path& file);

}  // namespace grove::core
