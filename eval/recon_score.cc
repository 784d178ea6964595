#include "eval/recon_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/file_io.h"
#include "core/png.h"
#include "core/recording.h"
#include "core/tum.h"

namespace grove::eval {
namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

}  // namespace

std::map<std::string, ReconScore> ScoreReconstruction(const std::map<std::string, core::MethodResult>& results,
                                                      const std::filesystem::path& run_dir) {
  const core::CameraModel camera = core::ReadIntrinsics(run_dir / "camera/intrinsics.yaml");
  const std::filesystem::path poses_file = run_dir / "truth/camera_poses.tum";
  const auto truth_poses = core::ParseTum(core::ReadFile(poses_file), poses_file.string());
  std::map<int, core::Image> depths;  // by frame, loaded once
  auto depth_of = [&](int frame) -> core::Image& {
    auto it = depths.find(frame);
    if (it == depths.end()) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06d.png", frame);
      it = depths.emplace(frame, core::DecodePng(core::ReadFile(run_dir / "truth/depth" / name))).first;
    }
    return it->second;
  };
  std::map<std::string, ReconScore> scores;
  for (const auto& [name, result] : results) {
    ReconScore s;
    s.attempted = result.attempted;
    s.failures = result.failures;
    std::vector<double> errors;
    for (const core::ReconstructedPoint& p : result.points) {
      core::Image& depth = depth_of(p.frame);
      const int u = std::clamp(static_cast<int>(std::lround(p.pixel.x())), 0, depth.width - 1);
      const int v = std::clamp(static_cast<int>(std::lround(p.pixel.y())), 0, depth.height - 1);
      const double z = *depth.Pixel16(u, v) / 1000.0;
      const auto ray = camera.BackProject(p.pixel);
      if (z <= 0.0 || !ray) {
        ++s.no_truth;
        continue;
      }
      const Eigen::Vector3d truth = truth_poses[static_cast<size_t>(p.frame)].pose * (*ray * (z / ray->z()));
      const double e = (p.world - truth).norm();
      errors.push_back(std::isfinite(e) ? e : 1e9);
    }
    s.points = static_cast<int>(errors.size());
    double sum2 = 0.0;
    for (double e : errors) sum2 += e * e;
    s.rms_error_m = errors.empty() ? 0.0 : std::sqrt(sum2 / errors.size());
    s.median_error_m = Quantile(errors, 0.5);
    s.p95_error_m = Quantile(errors, 0.95);
    s.reconstructed_fraction = s.attempted > 0 ? static_cast<double>(result.points.size()) / s.attempted : 0.0;
    scores[name] = s;
  }
  return scores;
}

}  // namespace grove::eval
