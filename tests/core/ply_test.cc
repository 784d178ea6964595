// The point cloud's PLY byte for byte: the header with its fixed types, then little-endian
// records; and the values a type cannot hold refused.
#include "core/ply.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "core/file_io.h"
#include "support/test_support.h"

namespace grove::core {
namespace {

template <typename T>
T At(const std::string& bytes, size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

TEST(PlyTest, PointsAreBinaryLittleEndianWithTheDeclaredTypes) {
  testing::ScratchDir dir;
  const std::vector<Eigen::Vector3d> points = {{1.5, -2.25, 3.0}, {100.0, 0.0, -0.125}};
  WritePlyPoints(dir.path() / "c.ply", points,
                 {{"scan", PlyType::kUint32, {7, 4000000000.0}},
                  {"t_s", PlyType::kFloat64, {0.1, 1e9 + 0.25}},
                  {"canopy", PlyType::kInt32, {-1, 3}}});
  const std::string bytes = ReadFile(dir.path() / "c.ply");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment Virtual Grove\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nproperty uint scan\nproperty double t_s\nproperty int canopy\nend_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  const size_t record = 3 * 4 + 4 + 8 + 4;
  ASSERT_EQ(bytes.size(), header.size() + 2 * record);
  const size_t a = header.size(), b = a + record;
  EXPECT_EQ(At<float>(bytes, a), 1.5f);
  EXPECT_EQ(At<float>(bytes, a + 4), -2.25f);
  EXPECT_EQ(At<std::uint32_t>(bytes, a + 12), 7u);
  EXPECT_EQ(At<double>(bytes, a + 16), 0.1);
  EXPECT_EQ(At<std::int32_t>(bytes, a + 24), -1);
  EXPECT_EQ(At<float>(bytes, b), 100.0f);
  EXPECT_EQ(At<float>(bytes, b + 8), -0.125f);
  EXPECT_EQ(At<std::uint32_t>(bytes, b + 12), 4000000000u);
  EXPECT_EQ(At<double>(bytes, b + 16), 1e9 + 0.25);  // a full clock, not a float's 7 digits
  EXPECT_EQ(At<std::int32_t>(bytes, b + 24), 3);
  // The same types when every value happens to be whole (t_s was written int or double by them).
  WritePlyPoints(dir.path() / "whole.ply", {{0, 0, 0}}, {{"t_s", PlyType::kFloat64, {2.0}}});
  EXPECT_NE(ReadFile(dir.path() / "whole.ply").find("property double t_s\n"), std::string::npos);
}

TEST(PlyTest, AValueItsTypeCannotHoldIsRefused) {
  testing::ScratchDir dir;
  const auto message = [&](const PlyProperty& p) {
    try {
      WritePlyPoints(dir.path() / "bad.ply", {{0, 0, 0}}, {p});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({"canopy", PlyType::kUint32, {-1}}), "PLY property canopy: -1.000000 is no uint");
  EXPECT_EQ(message({"scan", PlyType::kInt32, {0.5}}), "PLY property scan: 0.500000 is no int");
  EXPECT_EQ(message({"scan", PlyType::kInt32, {3e9}}), "PLY property scan: 3000000000.000000 is no int");
  EXPECT_EQ(message({"t_s", PlyType::kFloat64, {1, 2}}), "PLY property t_s: 2 values for 1 points");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.ply"));
}

}  // namespace
}  // namespace grove::core
