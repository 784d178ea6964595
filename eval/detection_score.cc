#include "eval/detection_score.h"

#include <cmath>

#include "core/ids.h"
#include "eval/camera_truth.h"

namespace grove::eval {

FruitDetectionScore ScoreFruitDetections(const std::vector<FrameFruit>& frames, CameraTruth& truth,
                                         double min_visible_fraction) {
  FruitDetectionScore s;
  const core::CameraModel& camera = truth.camera();
  for (const FrameFruit& f : frames) {
    const core::Rigid3d camera_from_world = truth.WorldFromCamera(f.frame).Inverse();
    for (const Eigen::Vector2d& d : f.detections) {
      ++s.detections;
      s.on_fruit += core::ClassOfId(truth.IdAt(f.frame, d)) == core::IdClass::kFruit;
    }
    for (const auto& [id, fruit] : truth.Fruits()) {
      const Eigen::Vector3d c = camera_from_world * fruit.center;
      const auto centre = camera.Project(c);
      if (!centre || c.z() <= fruit.radius_m) continue;
      const double r = camera.fx * fruit.radius_m / c.z();
      const int reach = static_cast<int>(std::ceil(r));
      int disk = 0, showing = 0;
      for (int dv = -reach; dv <= reach; ++dv) {
        for (int du = -reach; du <= reach; ++du) {
          if (du * du + dv * dv > r * r) continue;
          ++disk;
          showing += truth.IdAt(f.frame, *centre + Eigen::Vector2d(du, dv)) == id;
        }
      }
      if (disk == 0 || showing < min_visible_fraction * disk) continue;
      bool found = false;
      for (const Eigen::Vector2d& d : f.detections) found = found || (d - *centre).norm() <= r;
      (fruit.ripe ? s.visible_ripe : s.visible_unripe) += 1;
      (fruit.ripe ? s.found_ripe : s.found_unripe) += found;
    }
  }
  s.recall_ripe = s.visible_ripe ? static_cast<double>(s.found_ripe) / s.visible_ripe : 0.0;
  s.recall_unripe = s.visible_unripe ? static_cast<double>(s.found_unripe) / s.visible_unripe : 0.0;
  s.precision = s.detections ? static_cast<double>(s.on_fruit) / s.detections : 0.0;
  return s;
}

}  // namespace grove::eval
