#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace grove::core {
namespace {

TEST(RngTest, StreamsAreReproducibleAndIndependent) {
  Rng a = Rng::Stream(7, "scenes.tree", 3), b = Rng::Stream(7, "scenes.tree", 3);
  Rng other_index = Rng::Stream(7, "scenes.tree", 4);
  Rng other_name = Rng::Stream(7, "scenes.leaves", 3);
  Rng other_seed = Rng::Stream(8, "scenes.tree", 3);
  Rng keyed = Rng::Stream(Rng::StreamKey(7, "scenes.tree"), 3);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    EXPECT_EQ(x, keyed.NextU64());
    EXPECT_NE(x, other_index.NextU64());
    EXPECT_NE(x, other_name.NextU64());
    EXPECT_NE(x, other_seed.NextU64());
  }
}

TEST(RngTest, KnownFirstValuesPinTheGenerator) {
  // Changing the generator changes every grove and every recorded run: this pins it.
  Rng rng(0);
  EXPECT_EQ(rng.NextU64(), 0x422ea740d0977210ULL);
  EXPECT_EQ(rng.NextU64(), 0xe062b061b42e2928ULL);
  EXPECT_EQ(Rng::Stream(7, "scenes.tree", 1).Uniform(), 0.027748666283165857);
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
}

TEST(RngTest, UniformAndNormalMomentsWithinConfidence) {
  Rng rng = Rng::Stream(1, "test");
  const int n = 200000;
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0, nsum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double z = rng.Normal();
    nsum += z;
    nsum2 += z * z;
    nsum4 += z * z * z * z;
  }
  // 5-sigma bounds on the sample moments.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sum2 / n - std::pow(sum / n, 2), 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));
  EXPECT_NEAR(nsum / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(nsum2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(nsum4 / n, 3.0, 5 * std::sqrt(96.0 / n));
}

TEST(RngTest, UniformIntCoversItsRangeEvenly) {
  Rng rng(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const int v = rng.UniformInt(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    ++counts[v + 3];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 7.0, 5 * std::sqrt(n / 7.0));
  EXPECT_EQ(rng.UniformInt(5, 5), 5);
}

}  // namespace
}  // namespace grove::core
