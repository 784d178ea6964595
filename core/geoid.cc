#include "core/geoid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/error.h"
#include "core/file_io.h"

namespace grove::core {
namespace {

template <typename T>
T BigEndian(const std::string& bytes, size_t at) {
  unsigned char b[sizeof(T)];
  for (size_t i = 0; i < sizeof(T); ++i) b[i] = static_cast<unsigned char>(bytes[at + sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

constexpr size_t kHeader = 40;

}  // namespace

GeoidGrid GeoidGrid::Parse(const std::string& bytes, const std::string& file) {
  const auto fail = [&](const std::string& why) { throw InputError(Problem{file, 0, 0, "", "not a .gtx geoid grid: " + why}); };
  if (bytes.size() < kHeader) fail("shorter than its 40-byte header");
  GeoidGrid g;
  g.south_ = BigEndian<double>(bytes, 0), g.west_ = BigEndian<double>(bytes, 8);
  g.dlat_ = BigEndian<double>(bytes, 16), g.dlon_ = BigEndian<double>(bytes, 24);
  g.rows_ = BigEndian<std::int32_t>(bytes, 32), g.cols_ = BigEndian<std::int32_t>(bytes, 36);
  if (!(std::abs(g.south_) <= 90 && std::abs(g.west_) <= 360 && g.dlat_ > 0 && g.dlon_ > 0 && g.rows_ >= 2 && g.cols_ >= 2 &&
        g.rows_ <= 100000 && g.cols_ <= 100000)) {
    fail("its header holds no grid");
  }
  const size_t nodes = static_cast<size_t>(g.rows_) * static_cast<size_t>(g.cols_);
  if (bytes.size() != kHeader + 4 * nodes) {
    fail(std::to_string(bytes.size()) + " bytes for " + std::to_string(g.rows_) + " × " + std::to_string(g.cols_) + " nodes");
  }
  g.heights_.resize(nodes);
  for (size_t i = 0; i < nodes; ++i) g.heights_[i] = BigEndian<float>(bytes, kHeader + 4 * i);
  g.wraps_ = std::abs(g.cols_ * g.dlon_ - 360.0) < 1e-9;
  return g;
}

GeoidGrid GeoidGrid::Load(const std::filesystem::path& file) {
  return Parse(ReadFile(file), file.string());
}

std::optional<double> GeoidGrid::SeparationAt(double lat_deg, double lon_deg) const {
  const double u = (lat_deg - south_) / dlat_;
  double v = (lon_deg - west_) / dlon_;
  if (wraps_) v = std::fmod(std::fmod(v, cols_) + cols_, cols_);
  if (!(u >= 0 && u <= rows_ - 1) || !(v >= 0 && (wraps_ || v <= cols_ - 1))) return std::nullopt;
  const int i = std::min(static_cast<int>(u), rows_ - 2), j = std::min(static_cast<int>(v), wraps_ ? cols_ - 1 : cols_ - 2);
  const int j1 = wraps_ ? (j + 1) % cols_ : j + 1;
  const double fu = u - i, fv = v - j;
  double sum = 0.0;
  const int rows[2] = {i, i + 1}, cols[2] = {j, j1};
  const double wu[2] = {1 - fu, fu}, wv[2] = {1 - fv, fv};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const float h = heights_[static_cast<size_t>(rows[a]) * static_cast<size_t>(cols_) + static_cast<size_t>(cols[b])];
      if (wu[a] * wv[b] > 0 && (!std::isfinite(h) || std::abs(h + 88.8888f) < 1e-3f)) return std::nullopt;
      sum += wu[a] * wv[b] * h;
    }
  }
  return sum;
}

std::optional<double> Egm96Separation(double lat_deg, double lon_deg) {
  static const std::optional<GeoidGrid> grid = []() -> std::optional<GeoidGrid> {
    if (!std::filesystem::exists(kEgm96Gtx)) return std::nullopt;
    return GeoidGrid::Load(kEgm96Gtx);
  }();
  if (!grid) return std::nullopt;
  return grid->SeparationAt(lat_deg, lon_deg);
}

}  // namespace grove::core
