// The .gtx geoid grid on a synthetic grid with a known answer, its bad inputs, and EGM96 from
// Debian's proj-data at a place whose separation is known.
#include "core/geoid.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace grove::core {
namespace {

template <typename T>
void PutBigEndian(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>(b[sizeof(T) - 1 - i]));
}

// A grid whose height is the plane N = 2·lat − 0.5·lon + 10, from (south, west) in `step` steps.
std::string Gtx(double south, double west, double step, int rows, int cols, float hole_at_00 = 0.0f) {
  std::string out;
  for (double v : {south, west, step, step}) PutBigEndian(out, v);
  PutBigEndian<std::int32_t>(out, rows);
  PutBigEndian<std::int32_t>(out, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const float h = (i == 0 && j == 0 && hole_at_00 != 0.0f)
                          ? hole_at_00
                          : static_cast<float>(2.0 * (south + i * step) - 0.5 * (west + j * step) + 10.0);
      PutBigEndian(out, h);
    }
  }
  return out;
}

TEST(GeoidTest, BilinearOnAPlaneIsExactAndOutsideTheGridIsNone) {
  const GeoidGrid g = GeoidGrid::Parse(Gtx(10.0, 20.0, 0.5, 5, 6), "g.gtx");
  EXPECT_NEAR(*g.SeparationAt(10.0, 20.0), 2 * 10.0 - 0.5 * 20.0 + 10, 1e-5);
  EXPECT_NEAR(*g.SeparationAt(11.3, 21.7), 2 * 11.3 - 0.5 * 21.7 + 10, 1e-5);
  EXPECT_NEAR(*g.SeparationAt(12.0, 22.5), 2 * 12.0 - 0.5 * 22.5 + 10, 1e-5);  // the far corner
  EXPECT_FALSE(g.SeparationAt(9.99, 21.0));
  EXPECT_FALSE(g.SeparationAt(11.0, 22.51));  // no wrap: the grid spans 2.5° of longitude
  // A node without a value (−88.8888) gives none where it weighs, a value elsewhere.
  const GeoidGrid hole = GeoidGrid::Parse(Gtx(10.0, 20.0, 0.5, 5, 6, -88.8888f), "h.gtx");
  EXPECT_FALSE(hole.SeparationAt(10.2, 20.2));
  EXPECT_TRUE(hole.SeparationAt(10.5, 20.5));
}

TEST(GeoidTest, AGridRoundTheWorldWrapsInLongitude) {
  // 90° steps from −180°: columns at −180, −90, 0, 90; between 90° and 180° (= −180°) it wraps.
  std::string bytes;
  for (double v : {-90.0, -180.0, 90.0, 90.0}) PutBigEndian(bytes, v);
  PutBigEndian<std::int32_t>(bytes, 3);
  PutBigEndian<std::int32_t>(bytes, 4);
  for (int i = 0; i < 3; ++i) {
    for (float h : {0.0f, 1.0f, 2.0f, 3.0f}) PutBigEndian(bytes, h);
  }
  const GeoidGrid g = GeoidGrid::Parse(bytes, "w.gtx");
  EXPECT_NEAR(*g.SeparationAt(0.0, 135.0), 1.5, 1e-9);  // halfway from 3 (90°) back to 0 (180°)
  EXPECT_NEAR(*g.SeparationAt(0.0, -135.0), 0.5, 1e-9);
  EXPECT_NEAR(*g.SeparationAt(0.0, 315.0), 1.5, 1e-9);  // 315° is −45°: halfway from 1 (−90°) to 2 (0°)
}

TEST(GeoidTest, ABadGridIsNamed) {
  const auto message = [](const std::string& bytes) {
    try {
      GeoidGrid::Parse(bytes, "g.gtx");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("short"), "g.gtx: not a .gtx geoid grid: shorter than its 40-byte header");
  EXPECT_EQ(message(Gtx(10.0, 20.0, 0.5, 5, 6).substr(0, 100)), "g.gtx: not a .gtx geoid grid: 100 bytes for 5 × 6 nodes");
  EXPECT_EQ(message(Gtx(10.0, 20.0, -0.5, 5, 6)), "g.gtx: not a .gtx geoid grid: its header holds no grid");
}

// EGM96 (Debian's proj-data, which scripts/install-deps.sh installs): −29.22 m at Gainesville,
// Florida (bilinear by hand in numpy; gdallocationinfo's nearest node reads −29.24), 17.16 m at
// 0° N 0° E (a node).
TEST(GeoidTest, Egm96FromProjDataHasTheKnownSeparations) {
  ASSERT_TRUE(std::filesystem::exists(kEgm96Gtx)) << "scripts/install-deps.sh installs proj-data";
  EXPECT_NEAR(*Egm96Separation(29.64, -82.35), -29.220, 0.001);
  EXPECT_NEAR(*Egm96Separation(0.0, 0.0), 17.1616, 0.0001);
}

}  // namespace
}  // namespace grove::core
