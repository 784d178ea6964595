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

inline double Median(std::vector<double> v) {
  return Quantile(std::move(v), 0.5);
}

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

// A mean with the half-width of its two-sided 95 % Student-t interval (none below 2 samples).
struct MeanInterval {
  double mean = 0.0;
  std::optional<double> ci95;
  size_t n = 0;
};

// Two-sided 95 % quantile of Student's t with `df` degrees of freedom (a table to 30; 1.96 beyond).
inline double StudentT95(size_t df) {
  static constexpr double kT95[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                    2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                    2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return df >= 1 && df <= 30 ? kT95[df - 1] : 1.96;
}

// nullopt for no samples.
inline std::optional<MeanInterval> TryMeanInterval(const std::vector<double>& x) {
  if (x.empty()) return std::nullopt;
  MeanInterval m;
  m.n = x.size();
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  if (x.size() >= 2) {
    const size_t df = x.size() - 1;
    m.ci95 = StudentT95(df) * std::sqrt(ss / static_cast<double>(df) / static_cast<double>(x.size()));
  }
  return m;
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
