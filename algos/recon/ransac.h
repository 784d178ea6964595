// RANSAC over an estimator concept, after COLMAP: an estimator names its Datum and Model, its
// kMinNumSamples, Estimate(samples) → models and Residual(model, datum). Sampling draws from a
// seeded stream, so a report is the same on every run.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.h"

namespace grove::algos {

struct RansacOptions {
  double max_residual = 1e-3;  // inlier threshold, in the estimator's residual units
  double confidence = 0.999;
  int min_trials = 50;
  int max_trials = 5000;
  std::uint64_t seed = 1;
};

template <class Model>
struct RansacReport {
  bool success = false;
  Model model{};
  std::vector<char> inlier_mask;
  size_t num_inliers = 0;
  int trials = 0;
};

template <class Estimator>
RansacReport<typename Estimator::Model> Ransac(const Estimator& estimator, const std::vector<typename Estimator::Datum>& data,
                                               const RansacOptions& options) {
  using Model = typename Estimator::Model;
  RansacReport<Model> report;
  const size_t n = data.size(), k = Estimator::kMinNumSamples;
  if (n < k) return report;
  core::Rng rng = core::Rng::Stream(options.seed, "algos.ransac");
  auto score = [&](const Model& model, std::vector<char>* mask) {
    size_t count = 0;
    mask->assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
      if (estimator.Residual(model, data[i]) <= options.max_residual) (*mask)[i] = 1, ++count;
    }
    return count;
  };
  std::vector<typename Estimator::Datum> sample(k);
  std::vector<size_t> index(n);
  std::vector<char> mask;
  int needed = options.max_trials;
  for (report.trials = 0; report.trials < std::max(options.min_trials, std::min(needed, options.max_trials)); ++report.trials) {
    // A random k-subset (partial Fisher–Yates).
    for (size_t i = 0; i < n; ++i) index[i] = i;
    for (size_t i = 0; i < k; ++i)
      std::swap(index[i], index[i + static_cast<size_t>(rng.UniformInt(0, static_cast<int>(n - i - 1)))]);
    for (size_t i = 0; i < k; ++i) sample[i] = data[index[i]];
    for (const Model& model : estimator.Estimate(sample)) {
      const size_t count = score(model, &mask);
      if (count > report.num_inliers) {
        report.success = true;
        report.model = model;
        report.num_inliers = count;
        report.inlier_mask = mask;
        const double inlier_share = static_cast<double>(count) / n;
        const double miss = 1.0 - std::pow(inlier_share, static_cast<double>(k));
        // Trials for `confidence` of one all-inlier sample; a few inliers may need more than an int
        // holds (found by UBSan): capped at max_trials in floating point, before the cast.
        const double trials = miss <= 0.0 ? 0.0 : std::ceil(std::log(1.0 - options.confidence) / std::log(miss));
        needed = std::isfinite(trials) && trials >= 0.0 ? static_cast<int>(std::min<double>(trials, options.max_trials))
                                                        : options.max_trials;
      }
    }
  }
  // Refit on every inlier, and keep the refit when it holds at least as many.
  if (report.success && report.num_inliers > k) {
    std::vector<typename Estimator::Datum> inliers;
    for (size_t i = 0; i < n; ++i) {
      if (report.inlier_mask[i]) inliers.push_back(data[i]);
    }
    for (const Model& model : estimator.Estimate(inliers)) {
      const size_t count = score(model, &mask);
      if (count >= report.num_inliers) {
        report.model = model;
        report.num_inliers = count;
        report.inlier_mask = mask;
      }
    }
  }
  return report;
}

}  // namespace grove::algos
