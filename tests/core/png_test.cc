#include "core/png.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace grove::core {
namespace {

TEST(PngTest, RoundTrips8BitRgbaAnd16BitGrey) {
  Image rgba = Image::Make(5, 3, 4);
  for (size_t i = 0; i < rgba.data.size(); ++i) rgba.data[i] = static_cast<std::uint8_t>(i * 37);
  const std::vector<std::uint8_t> png = EncodePng(rgba);
  const Image back = DecodePng(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.data, rgba.data);

  Image depth = Image::Make(4, 2, 1, 16);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) *depth.Pixel16(x, y) = static_cast<std::uint16_t>(1000 * x + 60000 * y + 7);
  const std::vector<std::uint8_t> png16 = EncodePng(depth);
  Image back16 = DecodePng(std::string_view(reinterpret_cast<const char*>(png16.data()), png16.size()));
  EXPECT_EQ(back16.bit_depth, 16);
  EXPECT_EQ(*back16.Pixel16(3, 1), 63007);
  EXPECT_EQ(back16.data, depth.data);
  EXPECT_EQ(EncodePng(depth), png16);  // deterministic bytes
}

TEST(PngTest, RejectsBytesThatAreNotPng) {
  try {
    DecodePng("hello, world");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "not a PNG file");
  }
  Image bad = Image::Make(2, 2, 3);
  bad.data.pop_back();
  EXPECT_THROW(EncodePng(bad), RuntimeError);
}

}  // namespace
}  // namespace grove::core
