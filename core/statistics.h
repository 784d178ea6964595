// Order statistics of samples, shared by the algorithms and their scoring.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace grove::core {

// The sample at rank round(q · (n − 1)) (0 for no samples: scores use TryQuantile); q = 0.5 is
// the (upper) median.
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

inline double Median(std::vector<double> v) { return Quantile(std::move(v), 0.5); }

inline double Rms(const std::vector<double>& v) {
  double sum2 = 0.0;
  for (double e : v) sum2 += e * e;
  return v.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(v.size()));
}

// The same for scores, where no samples means "not measured": nullopt, never 0.
inline std::optional<double> TryQuantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::nullopt;
  return Quantile(v, q);
}
inline std::optional<double> TryRms(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return Rms(v);
}

// The least-squares slope dy/dx of a line through (x, y) with an intercept; nullopt with fewer
// than two distinct x.
inline std::optional<double> TrySlope(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  if (n < 2) return std::nullopt;
  double mx = 0.0, my = 0.0;
  for (size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n), my /= static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < n; ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  if (!(sxx > 0.0)) return std::nullopt;
  return sxy / sxx;
}

}  // namespace grove::core
